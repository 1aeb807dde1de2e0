#pragma once
// Added mass of the webbed foot (docs/physics.md §4.6): a flat plate accelerating normal to itself
// carries water with it. The web is taken as the circular disk of equal area, whose added mass
// normal to its face is m_a = (8/3) rho a^3 (Lamb 1932, Hydrodynamics, sec. 108; Brennen 1982,
// A review of added mass and fluid inertial forces, the circular disk), a = sqrt(A/pi). For the
// 80 x 60 mm extended web that is 0.159 kg, against 0.06 kg of foot. The rule is applied to the web
// area of the moment, so m_a scales with A^(3/2) as the web opens and closes. The plate has no
// added mass in its own plane (zero thickness): M_A = m_a n n^T.
// This file holds the added mass itself, its rate and the acceleration part of the law,
// -M_A (a_p - a_c), which both simulators treat as inertia; the whole law, with the parts that
// follow the web's velocity, is hydro/web_added_mass.hpp.

#include <cmath>

#include "castor/core/types.hpp"

namespace castor::hydro {

/// Added mass of a plate of area `area_m2` normal to itself, kg (the disk of equal area).
inline double plateAddedMass_kg(double rho_kgm3, double area_m2) {
  const double a = std::sqrt(area_m2 / 3.141592653589793);
  return (8.0 / 3.0) * rho_kgm3 * a * a * a;
}

/// Its rate of change as the web's area changes at area_rate_m2ps (m^2/s):
/// dm_a/dt = (3/2) m_a A'/A = (4 rho / pi) sqrt(A/pi) A', kg/s (finite at A = 0).
inline double plateAddedMassRate_kgps(double rho_kgm3, double area_m2, double area_rate_m2ps) {
  return 4.0 * rho_kgm3 / 3.141592653589793 * std::sqrt(area_m2 / 3.141592653589793) * area_rate_m2ps;
}

/// Force on the plate of added mass m_a (kg) and unit normal n whose centre accelerates at a_rel
/// relative to the current's acceleration: -m_a n (n . a_rel).
inline Vec3 plateAddedMassForce(double added_mass_kg, const Vec3& n, const Vec3& a_rel) {
  return (-added_mass_kg * n.dot(a_rel)) * n;
}

/// Rotational inertia about a point O that the plate of added mass m_a (kg), centre at r from O
/// and unit normal n, adds to a body rotating about O: rotation at alpha moves the centre at
/// alpha x r, whose normal part m_a resists, giving the moment r x F = -m_a (r x n)(r x n)^T alpha.
/// So the inertia is m_a u u^T with u = r x n (kg m^2; rank one, positive semidefinite).
inline Mat3 plateAddedInertiaAbout(double added_mass_kg, const Vec3& r, const Vec3& n) {
  const Vec3 u = r.cross(n);
  return added_mass_kg * u * u.transpose();
}

}  // namespace castor::hydro
