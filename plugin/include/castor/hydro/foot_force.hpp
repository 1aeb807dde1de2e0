#pragma once
// Quasi-steady lift and drag on the webbed foot: the textbook form of the paper's (3-20).
//   drag  F_D = 1/2 rho C_D(alpha) A |v_rel|^2, opposite v_rel
//   lift  F_L = 1/2 rho C_L(alpha) A |v_rel|^2, perpendicular to v_rel, in the plane of v_rel and
//         the foot normal, on the side away from the normal's downstream face
// with v_rel = v_foot - v_current and alpha the angle between the foot plane and v_rel.
// For the flat plate the sum is normal to the plate: -rho A |v_rel| (n.v_rel) n (C_N = 2 sin alpha).

#include <cmath>

#include "castor/core/types.hpp"
#include "castor/hydro/foot_coefficients.hpp"

namespace castor::hydro {

struct PlateForce {
  Vec3 drag_N = Vec3::Zero();  // world frame
  Vec3 lift_N = Vec3::Zero();  // world frame
  double sin_alpha = 0.0;      // sine of the angle of attack, [0, 1]
  /// Angle of attack, [0, pi/2]; computed on request, the force itself needs only its sine.
  double alpha_rad() const { return std::asin(sin_alpha); }
};

/// Force on one flat element of area `area_m2` with unit normal `n_W`, moving at `v_rel_W`
/// through water of density `rho_kgm3`. Zero at zero relative speed.
PlateForce plateForce(const Vec3& v_rel_W, const Vec3& n_W, double area_m2, double rho_kgm3,
                      const CoefficientLaw& law);

/// Geometry of a webbed foot in the frame L of the RigidState passed to footLoad (origin at that
/// state's reference point). The web is a plate of `length_m` along `axis_L` centred at `centre_L`,
/// split into `blade_elements` strips of equal area along the axis (N = 1: the paper's force at
/// the centre only).
struct FootGeometry {
  Vec3 centre_L = Vec3::Zero();  // m
  Vec3 axis_L = -Vec3::UnitZ();  // unit, along the foot's length
  Vec3 normal_L = Vec3::UnitX(); // unit, normal to the web
  double length_m = 0.08;
  int blade_elements = 1;
};

struct FootLoad {
  Wrench wrench_W;               // force and moment about the state's reference point, world frame
  Vec3 drag_N = Vec3::Zero();    // summed over elements, world frame
  Vec3 lift_N = Vec3::Zero();
  double sin_alpha_centre = 0.0; // sine of the angle of attack at the foot centre, [0, 1]
  double alpha_centre_rad() const { return std::asin(sin_alpha_centre); }
};

/// Sums plateForce over the blade elements, each with its own point velocity and area A/N.
FootLoad footLoad(const FootGeometry& foot, const RigidState& state, const Vec3& v_current_W,
                  double area_m2, double rho_kgm3, const CoefficientLaw& law);

}  // namespace castor::hydro
