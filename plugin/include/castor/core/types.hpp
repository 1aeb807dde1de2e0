#pragma once
// Small value types shared by the force laws, the gait and both simulators.
//
// Frames are named in the variable, Drake's monogram style, one letter per frame:
//   W  the world (z up);                 B  the body (the hull's link frame, REP-103 axes);
//   L  a link's own frame (URDF);        Lp the parent link's frame, Lc a child's;
//   J  a joint's frame;                  P  a link's principal frame (centre of mass, principal
//   S  a sensor's frame;                    axes), which Bullet keeps; Pp, Pc as for L.
// A suffix names the frame a vector is expressed in: v_B, F_L. Two letters name a relative
// quantity: R_WB rotates B-frame coordinates into W (so v_W = R_WB v_B), T_LpJ is the pose of J in
// Lp, R_PL rotates L into P. A position names its point too: p_WBo, from W's origin to B's origin
// Bo, in W (docs/physics.md §3). "P" is never "parent".

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace castor {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// A force and a moment acting on one rigid body, both expressed in the same frame and the moment
/// taken about a stated reference point (documented where the wrench is produced).
struct Wrench {
  Vec3 force_N = Vec3::Zero();
  Vec3 moment_Nm = Vec3::Zero();

  Wrench& operator+=(const Wrench& o) {
    force_N += o.force_N;
    moment_Nm += o.moment_Nm;
    return *this;
  }
};

/// Pose and velocity of a rigid body's reference point, everything in world coordinates.
/// The reference point is the origin of the frame in which the body's geometry is given.
struct RigidState {
  Vec3 p_WLo = Vec3::Zero();     // position of the reference point, the origin Lo of L, m
  Mat3 R_WL = Mat3::Identity();  // orientation of the body frame L in world
  Vec3 v_W = Vec3::Zero();       // velocity of the reference point, m/s
  Vec3 omega_W = Vec3::Zero();   // angular velocity, rad/s
};

}  // namespace castor
