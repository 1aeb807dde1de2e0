#pragma once
// The shapes on a link that the water acts on, in the link's frame L: a webbed foot's plate
// (hydro/foot_force.hpp's law) and a slender limb segment (hydro/limb_drag.hpp's law). A scene's
// [feet] and [limb_drag] tables give them in URDF link frames.

#include "castor/core/types.hpp"

namespace castor::hydro {

/// Geometry of a webbed foot in a link frame L (footLoad_L, footLoad). The web is a plate of `length_m` along `axis_L` centred at
/// `centre_L`, split into `blade_elements` strips of equal area along the axis (N = 1: the paper's force at the centre only).
struct FootGeometry {
  Vec3 centre_L = Vec3::Zero();   // m
  Vec3 axis_L = -Vec3::UnitZ();   // unit, along the foot's length
  Vec3 normal_L = Vec3::UnitX();  // unit, normal to the web
  double length_m = 0.08;
  int blade_elements = 1;
};

/// A limb segment in a link frame L (limbDrag_L, limbDrag): a cylinder from start_L along axis_L.
struct LimbSegment {
  Vec3 start_L = Vec3::Zero();   // m
  Vec3 axis_L = -Vec3::UnitZ();  // unit
  double length_m = 0.1;
  double diameter_m = 0.024;
  double drag_coefficient = 1.1;  // C_D in cross flow
};

}  // namespace castor::hydro
