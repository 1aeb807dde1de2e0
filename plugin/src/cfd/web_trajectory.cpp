#include "castor/cfd/web_trajectory.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "castor/dynamics/newton_euler.hpp"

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

// The joint that moves `link`, and the first joint of its chain (the hip, on the body).
int parentJoint(const robot::RobotModel& m, int link) {
  for (std::size_t j = 0; j < m.joints.size(); ++j)
    if (m.joints[j].child_link == link) return static_cast<int>(j);
  return -1;
}

Vec3 hipOrigin_B(const robot::RobotModel& m, const std::vector<dynamics::LinkKinematics>& links, int link) {
  int j = parentJoint(m, link);
  while (j >= 0 && m.joints[static_cast<std::size_t>(j)].parent_link != 0)
    j = parentJoint(m, m.joints[static_cast<std::size_t>(j)].parent_link);
  if (j < 0) return Vec3::Zero();
  return links[static_cast<std::size_t>(m.joints[static_cast<std::size_t>(j)].child_link)].T_WL.translation();
}

WebPose poseAt(const scene::Scene& sc, const gait::Gait& gait, dynamics::NewtonEuler& ne, std::size_t foot, double t_s) {
  const scene::FootSpec& f = sc.feet[foot];
  const auto n = static_cast<Eigen::Index>(sc.robot.joints.size());
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const gait::JointTarget g = gait.joint(static_cast<std::size_t>(j), t_s);
    q[j] = g.q_rad, qd[j] = g.qd_radps, qdd[j] = g.qdd_radps2;
  }
  ne.kinematics(dynamics::BaseMotion{}, q, qd, qdd);  // the body at rest at B
  const dynamics::LinkKinematics& k = ne.links()[static_cast<std::size_t>(f.link)];
  const Vec3 r = k.T_WL * f.geometry.centre_L - k.p_com_W;  // web centre from the foot's centre of mass
  WebPose w;
  w.t_s = t_s;
  w.p_BFo_m = k.p_com_W + r;
  w.R_BF = k.T_WL.linear() * webAxes_L(f.geometry);
  w.v_BFo_mps = k.v_com_W + k.omega_W.cross(r);
  w.a_BFo_mps2 = k.a_com_W + k.alpha_W.cross(r) + k.omega_W.cross(k.omega_W.cross(r));
  w.omega_radps = k.omega_W;
  const Vec3 r_Lo = k.T_WL.translation() - k.p_com_W;
  w.foot_link = RigidState{k.T_WL.translation(), k.T_WL.linear(), k.v_com_W + k.omega_W.cross(r_Lo), k.omega_W};
  w.p_BHo_m = hipOrigin_B(sc.robot, ne.links(), f.link);
  const gait::WebExtension e = gait.web(f.leg, t_s);
  w.area_m2 = gait::webArea(f.area_contracted_m2, f.area_extended_m2, e.value);
  w.area_rate_m2ps = gait::webAreaRate(f.area_contracted_m2, f.area_extended_m2, e.rate_ps);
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
  dynamics::NewtonEuler ne(sc.robot);
  if (gait.numJoints() != sc.robot.joints.size())
    throw std::invalid_argument("the gait moves " + std::to_string(gait.numJoints()) + " joints, the robot has " +
                                std::to_string(sc.robot.joints.size()));
  const double dt = 1.0 / (sc.gait.frequency_hz * steps_per_cycle);
  const long n = std::lround(duration_s / dt) + 1;
  std::vector<WebPose> out;
  out.reserve(static_cast<std::size_t>(n + 1));
  for (long k = 0; k <= n; ++k) out.push_back(poseAt(sc, gait, ne, foot, t0_s + static_cast<double>(k) * dt));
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
