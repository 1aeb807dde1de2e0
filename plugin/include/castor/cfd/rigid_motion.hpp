#pragma once
// The rigid motion OpenFOAM's `solidBody` mesh motion applies with `tabulated6DoFMotion`, and the
// table it reads. At time t the table gives a translation x(t) and angles (a, b, c) in degrees; a
// point p0 of the mesh moves to
//   p(t) = R(t) (p0 - CofG) + CofG + x(t),   R = Rx(a) Ry(b) Rz(c)
// (rotations about the fixed axes through CofG, z first, then y, then x: OpenFOAM's
// quaternion(XYZ, angles)). tests/cfd/test_cfd_command.cpp checks this against OpenFOAM itself
// (moveDynamicMesh on a table written here). OpenFOAM interpolates the table with a spline, so
// the table carries one entry past the end of the run.

#include <string>
#include <vector>

#include "castor/core/types.hpp"

namespace castor::cfd {

/// One row of the table: time, translation (m) and angles (degrees) of R = Rx(a) Ry(b) Rz(c).
struct MotionSample {
  double t_s = 0.0;
  Vec3 translation_m = Vec3::Zero();
  Vec3 angles_xyz_deg = Vec3::Zero();
};

/// R = Rx(a) Ry(b) Rz(c) for angles in degrees.
Mat3 rotationXyz(const Vec3& angles_xyz_deg);

/// The angles (degrees) with rotationXyz(angles) = R, b in [-90, 90] degrees; at b = +-90 (gimbal
/// lock) c is taken as 0. R must be a rotation.
Vec3 anglesXyz_deg(const Mat3& R);

/// The table row that carries a rigid body from its pose at the start (origin p0, axes R0, in the
/// mesh's coordinates) to its pose (p, R) at t, with CofG = p0: R_rel = R R0^T, x = p - p0.
/// The angles are unwrapped against `previous` (the last row's), so a turn through 180 degrees
/// does not jump by 360 in the table the spline interpolates.
MotionSample motionBetween(double t_s, const Vec3& p0, const Mat3& R0, const Vec3& p, const Mat3& R,
                           const Vec3& previous_angles_xyz_deg = Vec3::Zero());

/// The table's text (OpenFOAM's list of (t ((x y z) (a b c))) entries).
std::string tabulated6DoFText(const std::vector<MotionSample>& rows);

}  // namespace castor::cfd
