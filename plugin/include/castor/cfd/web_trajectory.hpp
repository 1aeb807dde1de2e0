#pragma once
// The web of one foot carried along the scene's gait relative to the body, for a CFD case that
// holds the body still and moves the web: castor's own forward kinematics (robot/kinematics.hpp)
// of the gait's joint angles (gait/gait.hpp), the body frame B the root link's (x forward, y left,
// z up, docs/physics.md §3). The web frame F has its origin at the web centre, x along the web's
// normal and z along the foot's length (the scene's [feet.<link>] normal and axis; y = z x x).
// Velocities and accelerations come from the gait's analytic joint rates through the outward
// Newton-Euler pass (dynamics/newton_euler.hpp) with the body at rest, as the theory's legs do.
// The table OpenFOAM moves the mesh by is the motion from the first pose (rigid_motion.hpp), so
// the web's surface is written once in its first pose and the whole mesh goes with it.

#include <cstddef>
#include <vector>

#include "castor/cfd/rigid_motion.hpp"
#include "castor/core/types.hpp"
#include "castor/scene/scene.hpp"

namespace castor::cfd {

/// The web at one instant, everything relative to the body and in body axes (B is held still, so
/// these are also the motions through a water at rest in B, or streaming uniformly past it).
struct WebPose {
  double t_s = 0.0;
  Vec3 p_BFo_m = Vec3::Zero();      // the web centre in B
  Mat3 R_BF = Mat3::Identity();     // the web frame's axes in B (columns: normal, y, length)
  Vec3 v_BFo_mps = Vec3::Zero();    // the web centre's velocity
  Vec3 a_BFo_mps2 = Vec3::Zero();   // its acceleration
  Vec3 omega_radps = Vec3::Zero();  // the foot's angular velocity
  RigidState foot_link;             // the foot link frame's pose and motion (its geometry's frame)
  Vec3 p_BHo_m = Vec3::Zero();      // the hip: origin of the leg's first joint
  double area_m2 = 0.0;             // on the gait's web schedule
  double area_rate_m2ps = 0.0;      // its analytic rate
};

/// The web of `foot` (an index into scene.feet) at t0_s + k dt, k = 0 ... n, dt = 1 / (f
/// steps_per_cycle), n = round(duration_s / dt) + 1 (one sample past the end, for the table's
/// spline). std::invalid_argument for a foot index out of range, a non-positive step count, a
/// negative duration, or a gait that does not move every joint of the robot.
std::vector<WebPose> webTrajectory(const scene::Scene& sc, std::size_t foot, double t0_s, double duration_s, int steps_per_cycle);

/// The web's pose in B at one instant.
WebPose webPoseAt(const scene::Scene& sc, std::size_t foot, double t_s);

/// The motion table that carries the mesh from the trajectory's first pose along it: times from 0
/// (t - t0), CofG the first web centre.
std::vector<MotionSample> webMotionTable(const std::vector<WebPose>& trajectory);

}  // namespace castor::cfd
