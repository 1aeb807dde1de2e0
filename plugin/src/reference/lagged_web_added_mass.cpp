#include "castor/reference/lagged_web_added_mass.hpp"

#include <stdexcept>

#include "castor/hydro/foot_added_mass.hpp"

namespace castor::reference {

LaggedWebAddedMass::LaggedWebAddedMass(const BulletRobot& robot, const std::vector<hydro::WaterLoads::Foot>& webs,
                                       const gait::Gait& gait, double rho_kgm3, const hydro::Current& current,
                                       const Vec3& counter_inertia_kgm2, bool whole_law)
    : robot_(robot),
      gait_(gait),
      rho_kgm3_(rho_kgm3),
      current_(current),
      steady_current_(current.isSteady()),
      counter_inertia_kgm2_(counter_inertia_kgm2),
      has_counter_inertia_(!counter_inertia_kgm2.isZero(0.0)),
      whole_law_(whole_law),
      accel_pass_(robot.model()) {
  for (const hydro::WaterLoads::Foot& f : webs) {
    const robot::Pose T_PL = robot_.T_LP(f.link).inverse();
    webs_.push_back({f.link, T_PL * f.geometry_L.centre_L, T_PL.linear() * f.geometry_L.normal_L, f.web});
  }
  if (has_counter_inertia_ && webs_.empty())
    throw std::invalid_argument("LaggedWebAddedMass: a web counter-inertia without webs with added mass");
  loads_W_.resize(webs_.size());
  const std::size_t n = robot_.model().links.size();
  motion_.resize(n);
  for (std::size_t i = 0; i < n; ++i) R_PL_.push_back(robot_.T_LP(static_cast<int>(i)).linear().transpose());
  qd_.setZero(static_cast<Eigen::Index>(robot_.model().numJoints()));
  qdd_.setZero(qd_.size());
  // Link i + 1's parent joint is joint i (robot_model.hpp).
  std::vector<bool> on_chain(robot_.model().joints.size(), false);
  for (const Web& w : webs_)
    for (int link = w.link; link > 0; link = robot_.model().joints[static_cast<std::size_t>(link - 1)].parent_link)
      on_chain[static_cast<std::size_t>(link - 1)] = true;
  for (std::size_t j = 0; j < on_chain.size(); ++j)
    if (on_chain[j]) web_chain_joints_.push_back(static_cast<int>(j));
}

void LaggedWebAddedMass::addLoads(double t_s, const std::vector<LinkState>& states, const Vec3& a_com_W, const Vec3& alpha_W,
                                  std::vector<Wrench>& wrench_W) {
  if (webs_.empty()) return;
  const LinkState& b = states[0];
  for (std::size_t i = 0; i < motion_.size(); ++i) {
    const LinkState& s = states[i];
    dynamics::LinkMotion& m = motion_[i];
    m.R_WL = s.R_WP * R_PL_[i];
    m.p_com_W = s.p_WPo;
    m.v_com_W = s.v_W;
    m.omega_W = s.omega_W;
  }
  for (Eigen::Index j = 0; j < qd_.size(); ++j) qd_[j] = robot_.jointVelocity(static_cast<int>(j));
  for (const int j : web_chain_joints_) qdd_[j] = gait_.joint(static_cast<std::size_t>(j), t_s).qdd_radps2;
  // The pass starts from the root frame's origin: c = origin -> centre of mass.
  const Vec3 c = motion_[0].R_WL * robot_.model().links[0].inertial.com_L;
  const Vec3 a_root_W = a_com_W - alpha_W.cross(c) - b.omega_W.cross(b.omega_W.cross(c));
  accel_pass_.accelerations(motion_, qd_, qdd_, a_root_W, alpha_W);
  const Vec3 a_c_W = steady_current_ ? Vec3::Zero() : Vec3(current_.acceleration_W(t_s));
  const Vec3 v_c_W = steady_current_ ? current_.mean_W : Vec3(current_.velocity_W(t_s));
  for (std::size_t k = 0; k < webs_.size(); ++k) {
    const Web& w = webs_[k];
    const std::size_t li = static_cast<std::size_t>(w.link);
    const LinkState& s = states[li];
    const dynamics::LinkKinematics& lk = accel_pass_.links()[li];
    const Vec3 r = s.R_WP * w.centre_P;  // centre of mass -> web centre
    const Vec3 a_p = lk.a_com_W + lk.alpha_W.cross(r) + s.omega_W.cross(s.omega_W.cross(r));
    const double area_m2 = w.area.area_m2(gait_, t_s);
    hydro::WebMotion m;
    m.added_mass_kg = hydro::plateAddedMass_kg(rho_kgm3_, area_m2);
    m.n = s.R_WP * w.normal_P;
    hydro::WebAddedMassLoad& load = loads_W_[k];
    load = hydro::WebAddedMassLoad{};
    if (whole_law_) {
      m.added_mass_rate_kgps = hydro::plateAddedMassRate_kgps(rho_kgm3_, area_m2, w.area.areaRate_m2ps(gait_, t_s));
      m.omega_radps = s.omega_W;
      m.v_rel_mps = s.v_W + s.omega_W.cross(r) - v_c_W;
      load = hydro::webAddedMassVelocityLoad(m);
    }
    load.inertial_N = hydro::plateAddedMassForce(m.added_mass_kg, m.n, a_p - a_c_W);
    const Vec3 F = load.force_N();
    wrench_W[li].force_N += F;
    wrench_W[li].moment_Nm += r.cross(F) + load.moment_Nm;
  }
  // The counter-inertia C folded into the body (reference/web_counter_inertia.hpp) taken out
  // again with the same lagged angular acceleration: Bullet's (I + C) alpha + omega x (I + C) omega
  // then stands for I alpha + omega x I omega, up to C (alpha_k - alpha_k-1).
  if (has_counter_inertia_) {
    const Mat3 R_WB = b.R_WP * R_PL_[0];
    const Mat3 C_W = R_WB * counter_inertia_kgm2_.asDiagonal() * R_WB.transpose();
    wrench_W[0].moment_Nm += C_W * alpha_W + b.omega_W.cross(C_W * b.omega_W);
  }
}

}  // namespace castor::reference
