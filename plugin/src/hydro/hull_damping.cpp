#include "castor/hydro/hull_damping.hpp"

namespace castor::hydro {

Vec6 hullDampingWrench(const HullDamping& d, const Vec6& nu_rel_B) {
  return -(d.linear.array() + d.quadratic.array() * nu_rel_B.array().abs()) * nu_rel_B.array();
}

}  // namespace castor::hydro
