#include "castor/reference/web_counter_inertia.hpp"

#include "castor/hydro/foot_added_mass.hpp"
#include "castor/robot/kinematics.hpp"

namespace castor::reference {

Vec3 webCounterInertia_L(const robot::RobotModel& model, const gait::Gait& gait, const std::vector<WebSpec>& webs,
                         double rho_kgm3, int samples) {
  Vec3 c = Vec3::Zero();
  if (webs.empty() || samples < 1) return c;
  const double period_s = 1.0 / gait.params().frequency_hz;
  const double t0_s = gait.params().ramp_cycles * period_s;  // full amplitude from here on
  const Vec3 com_body_L = model.links[0].inertial.com_L;
  Eigen::VectorXd q(static_cast<Eigen::Index>(model.numJoints()));
  for (int k = 0; k < samples; ++k) {
    const double t_s = t0_s + period_s * k / samples;
    for (Eigen::Index j = 0; j < q.size(); ++j) q[j] = gait.joint(static_cast<std::size_t>(j), t_s).q_rad;
    const std::vector<robot::Pose> T_root = robot::linkPoses(model, robot::Pose::Identity(), q);
    Mat3 I = Mat3::Zero();
    for (const WebSpec& w : webs) {
      const robot::Pose& T = T_root[static_cast<std::size_t>(w.link)];
      const Vec3 r = T * w.geometry_L.centre_L - com_body_L;
      const Vec3 n = T.linear() * w.geometry_L.normal_L;
      const double area = w.web.area_m2(gait, t_s);
      I += hydro::plateAddedInertiaAbout(hydro::plateAddedMass_kg(rho_kgm3, area), r, n);
    }
    c = c.cwiseMax(I.diagonal());
  }
  // The webs' inertia is nearly rank one (each web resists rotation about one axis), so its
  // diagonal can break the triangle inequality a rigid body's principal inertias keep, which an
  // engine may check (MuJoCo does). Raise the two smaller moments until the largest is their sum:
  // a larger C stays stable (C - M(t) only grows) at a slightly larger lag error.
  Eigen::Index k_max = 0;
  c.maxCoeff(&k_max);
  const Eigen::Index a = (k_max + 1) % 3, b = (k_max + 2) % 3;
  const double deficit = c[k_max] - c[a] - c[b];
  if (deficit > 0.0) {
    c[a] += 0.5 * deficit;
    c[b] += 0.5 * deficit;
  }
  return c;
}

}  // namespace castor::reference
