#pragma once
// The text of OpenFOAM dictionaries as castor writes them: the FoamFile header, numbers in their
// shortest round-trip form (so a case's text, and its hash, depend only on its inputs) and vectors
// as "(x y z)". OpenFOAM reads any of these; nothing here runs OpenFOAM.

#include <string>

#include "castor/core/types.hpp"

namespace castor::cfd {

/// The FoamFile header of a dictionary: `foam_class` is "dictionary", "volVectorField", ...;
/// `object` the file's name as OpenFOAM knows it ("controlDict", "U").
std::string foamHeader(const std::string& foam_class, const std::string& object);

/// A finite double in its shortest round-trip form ("0.1", "1e-06", "2800"). std::invalid_argument
/// for NaN or infinity: a case with one cannot be written.
std::string foamNumber(double v);

/// "(x y z)".
std::string foamVector(const Vec3& v);

}  // namespace castor::cfd
