#include "castor/cfd/web_trajectory.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "castor/robot/kinematics.hpp"

namespace castor::cfd {

namespace {

// The web frame's axes in the foot's link frame: x the normal made orthogonal to the length axis z.
Mat3 webAxes_L(const hydro::FootGeometry& g) {
  const Vec3 z = g.axis_L.normalized();
  const Vec3 x = (g.normal_L - g.normal_L.dot(z) * z).normalized();
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

void checkFoot(const scene::Scene& sc, std::size_t foot) {
  if (foot >= sc.feet.size())
    throw std::invalid_argument("foot " + std::to_string(foot) + ": the scene has " + std::to_string(sc.feet.size()) + " feet");
}

WebPose poseAt(const scene::Scene& sc, const gait::Gait& gait, std::size_t foot, double t_s) {
  const scene::FootSpec& f = sc.feet[foot];
  Eigen::VectorXd q(static_cast<Eigen::Index>(sc.robot.joints.size()));
  for (std::size_t j = 0; j < sc.robot.joints.size(); ++j) q[static_cast<Eigen::Index>(j)] = gait.joint(j, t_s).q_rad;
  const std::vector<robot::Pose> T_B = robot::linkPoses(sc.robot, robot::Pose::Identity(), q);
  const robot::Pose& T_BL = T_B[static_cast<std::size_t>(f.link)];
  WebPose w;
  w.t_s = t_s;
  w.p_BFo_m = T_BL * f.geometry.centre_L;
  w.R_BF = T_BL.linear() * webAxes_L(f.geometry);
  w.area_m2 = gait::webArea(f.area_contracted_m2, f.area_extended_m2, gait.webExtension(f.leg, t_s));
  return w;
}

}  // namespace

WebPose webPoseAt(const scene::Scene& sc, std::size_t foot, double t_s) { return webTrajectory(sc, foot, t_s, 0.0, 1).front(); }

std::vector<WebPose> webTrajectory(const scene::Scene& sc, std::size_t foot, double t0_s, double duration_s,
                                   int steps_per_cycle) {
  if (steps_per_cycle <= 0 || !(duration_s >= 0.0))
    throw std::invalid_argument("a web trajectory needs a positive duration and steps per cycle");
  checkFoot(sc, foot);
  const gait::Gait gait = sc.makeGait();
  if (gait.numJoints() != sc.robot.joints.size())
    throw std::invalid_argument("the gait moves " + std::to_string(gait.numJoints()) + " joints, the robot has " +
                                std::to_string(sc.robot.joints.size()));
  const double dt = 1.0 / (sc.gait.frequency_hz * steps_per_cycle);
  const long n = std::lround(duration_s / dt) + 1;
  std::vector<WebPose> out;
  out.reserve(static_cast<std::size_t>(n + 1));
  for (long k = 0; k <= n; ++k) out.push_back(poseAt(sc, gait, foot, t0_s + static_cast<double>(k) * dt));
  return out;
}

std::vector<MotionSample> webMotionTable(const std::vector<WebPose>& trajectory) {
  std::vector<MotionSample> rows;
  if (trajectory.empty()) return rows;
  const WebPose& first = trajectory.front();
  Vec3 previous = Vec3::Zero();
  for (const WebPose& w : trajectory) {
    rows.push_back(motionBetween(w.t_s - first.t_s, first.p_BFo_m, first.R_BF, w.p_BFo_m, w.R_BF, previous));
    previous = rows.back().angles_xyz_deg;
  }
  return rows;
}

}  // namespace castor::cfd
