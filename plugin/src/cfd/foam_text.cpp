#include "castor/cfd/foam_text.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace castor::cfd {

std::string foamHeader(const std::string& foam_class, const std::string& object) {
  return "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " + foam_class + ";\n    object      " +
         object + ";\n}\n// Written by castor cfd.\n\n";
}

std::string foamNumber(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("a number of an OpenFOAM case is not finite");
  if (v == 0.0) return "0";  // also -0
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string foamVector(const Vec3& v) {
  return "(" + foamNumber(v.x()) + " " + foamNumber(v.y()) + " " + foamNumber(v.z()) + ")";
}

}  // namespace castor::cfd
