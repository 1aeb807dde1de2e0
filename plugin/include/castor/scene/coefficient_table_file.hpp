#pragma once
// A foot's coefficient table read from its file (a scene's coefficients.model = "table"): the
// force laws in hydro/ take the table as values and read no files.

#include <string>

#include "castor/hydro/foot_coefficients.hpp"

namespace castor::scene {

/// Reads a CSV with header `alpha_deg,cd,cl` (comment lines start with '#'). Throws InputError
/// naming the file and line for a malformed, unsorted, too short or non-covering table.
hydro::CoefficientTable readCoefficientTable(const std::string& path);

}  // namespace castor::scene
