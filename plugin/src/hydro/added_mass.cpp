#include "castor/hydro/added_mass.hpp"

namespace castor::hydro {

AddedMassSplit splitAddedMass(const Vec6& added_mass) {
  AddedMassSplit s;
  const Vec3 trans = added_mass.head<3>();
  s.folded_mass_kg = trans.minCoeff();
  s.residual_mass_kg = trans.array() - s.folded_mass_kg;
  s.folded_inertia_kgm2 = added_mass.tail<3>();
  return s;
}

Vec3 residualAddedMassForce_B(const AddedMassSplit& split, const Vec3& a_body_B) {
  return -(split.residual_mass_kg.array() * a_body_B.array()).matrix();
}

Vec3 fluidAccelerationForce_B(double rho_kgm3, double volume_m3, const Vec3& added_mass_trans_kg, const Vec3& a_current_B) {
  return ((rho_kgm3 * volume_m3 + added_mass_trans_kg.array()) * a_current_B.array()).matrix();
}

}  // namespace castor::hydro
