#include "castor/reference/hydro_plugin.hpp"

#include <stdexcept>

#include "castor/hydro/buoyancy.hpp"
#include "castor/hydro/foot_added_mass.hpp"

namespace castor::reference {

HydroPlugin::HydroPlugin(BulletRobot& robot, HydroConfig config)
    : robot_(robot), cfg_(std::move(config)), accel_pass_(robot.model()) {
  checkHydroConfig(robot_, cfg_);
  const std::size_t n = robot_.model().links.size();
  wrench_W_.resize(n);
  foot_report_.resize(cfg_.feet.size());
  // The feet and limbs in their links' principal frames (Bullet's, where the link states are),
  // once, so the per-step work is one rotation per link and the force laws (hydro/link_loads.hpp).
  std::vector<hydro::LinkLoads::Foot> feet_P;
  for (const HydroConfig::Foot& f : cfg_.feet) {
    const robot::Pose T_PL = robot_.T_LP(f.link).inverse();
    hydro::FootGeometry g = f.geometry_L;
    g.centre_L = T_PL * f.geometry_L.centre_L;
    g.axis_L = T_PL.linear() * f.geometry_L.axis_L;
    g.normal_L = T_PL.linear() * f.geometry_L.normal_L;
    feet_P.push_back({f.link, g, f.law});
  }
  std::vector<hydro::LinkLoads::Limb> limbs_P;
  for (const HydroConfig::Limb& l : cfg_.limbs) {
    const robot::Pose T_PL = robot_.T_LP(l.link).inverse();
    hydro::LimbSegment g = l.segment_L;
    g.start_L = T_PL * l.segment_L.start_L;
    g.axis_L = T_PL.linear() * l.segment_L.axis_L;
    limbs_P.push_back({l.link, g});
  }
  limb_loads_ = hydro::LinkLoads(std::move(feet_P), std::move(limbs_P), cfg_.density_kgm3);
  foot_area_m2_.resize(cfg_.feet.size());
  foot_loads_.resize(cfg_.feet.size());
  for (const HydroConfig::Foot& f : cfg_.foot_masses) {
    const robot::Pose T_PL = robot_.T_LP(f.link).inverse();
    hydro::FootGeometry g = f.geometry_L;
    g.centre_L = T_PL * f.geometry_L.centre_L;
    g.normal_L = T_PL.linear() * f.geometry_L.normal_L;
    foot_mass_geometry_P_.push_back(g);
  }
  if (!cfg_.foot_masses.empty()) {
    if (!cfg_.gait) throw std::invalid_argument("HydroPlugin: foot added mass needs the gait (HydroConfig::gait)");
    motion_.resize(n);
    for (std::size_t i = 0; i < n; ++i) R_PL_.push_back(robot_.T_LP(static_cast<int>(i)).linear().transpose());
    qd_.setZero(static_cast<Eigen::Index>(robot_.model().numJoints()));
    qdd_.setZero(qd_.size());
  }
  double body_volume_m3 = 0.0;  // the root link's displaced volume (the current's push)
  for (const HydroConfig::Buoyancy& b : cfg_.buoyancy) {
    BuoyancyTerm term;
    term.link = static_cast<std::size_t>(b.link);
    term.r_P = robot_.T_LP(b.link).inverse() * b.centre_L;
    term.F_W = hydro::buoyancyForce_W(cfg_.density_kgm3, b.volume_m3, cfg_.gravity_W);
    buoyancy_.push_back(term);
    if (b.link == 0) body_volume_m3 += b.volume_m3;
  }
  has_counter_inertia_ = !cfg_.web_counter_inertia_kgm2.isZero(0.0);
  if (has_counter_inertia_ && cfg_.foot_masses.empty())
    throw std::invalid_argument("HydroPlugin: a web counter-inertia without webs with added mass (foot_masses)");
  steady_current_ = cfg_.current.isSteady();
  added_mass_active_ = cfg_.added_mass.folded_mass_kg > 0.0 || !cfg_.added_mass.residual_mass_kg.isZero(0.0) || !steady_current_;
  folded_weight_cancel_W_ = -cfg_.added_mass.folded_mass_kg * cfg_.gravity_W;
  vertical_buoyancy_ = cfg_.gravity_W.x() == 0.0 && cfg_.gravity_W.y() == 0.0;
  R_PB_ = robot_.T_LP(0).linear().transpose();
  body_axes_principal_ = R_PB_ == Mat3::Identity();
  hull_.cfd_and_damping = cfg_.body_enabled;
  hull_.body.cfd = cfg_.cfd;
  hull_.body.damping = cfg_.damping;
  // Centre of pressure relative to the centre of mass, body axes.
  hull_.body.r_cop_B = cfg_.centre_of_pressure_L - robot_.model().links[0].inertial.com_L;
  hull_.munk_moment = cfg_.munk_moment;
  hull_.added_mass_trans_kg = cfg_.added_mass_trans_kg;
  hull_.tow_force_B = cfg_.tow_force_B;
  hull_.accelerating_current = !steady_current_;
  hull_.rho_kgm3 = cfg_.density_kgm3;
  hull_.volume_m3 = body_volume_m3;
}

void HydroPlugin::compute(double t_s, double dt_s) {
  // Shared with the joint drive's feed-forward, which needs every link's state: one pass a step.
  const std::vector<LinkState>& states = robot_.currentLinkStates();
  for (Wrench& w : wrench_W_) w = Wrench{};
  const Vec3 v_c_W = steady_current_ ? cfg_.current.mean_W : cfg_.current.velocity_W(t_s);

  // Webbed feet (3-20) and the limb segments' cross-flow drag (docs/physics.md §4.6), each link in
  // its principal frame.
  if (!limb_loads_.empty()) {
    for (std::size_t k = 0; k < cfg_.feet.size(); ++k) foot_area_m2_[k] = cfg_.feet[k].area_m2(t_s);
    const auto principal_frame = [&states](std::size_t i) {
      const LinkState& s = states[i];
      RigidState rs;
      rs.p_W = s.p_W;
      rs.R_WL = s.R_WP;
      rs.v_W = s.v_W;
      rs.omega_W = s.omega_W;
      return rs;
    };
    limb_loads_.addWrenches_W(principal_frame, v_c_W, foot_area_m2_, wrench_W_, &foot_loads_);
    for (std::size_t k = 0; k < cfg_.feet.size(); ++k) {
      const hydro::FootLoad& l = foot_loads_[k];
      foot_report_[k] = {l.drag_N, l.lift_N, l.sin_alpha_centre, foot_area_m2_[k]};
    }
  }

  // The body's acceleration over the last step: its velocities' change since the last call, over
  // that step's length (steps may differ in length when the user's world takes variable steps).
  const bool lagged = has_previous_ && previous_dt_s_ > 0.0;

  // The webs' added mass: the body's acceleration over the last step carried out to each web
  // centre by the gait's joint accelerations and the links' present velocities.
  if (!cfg_.foot_masses.empty()) {
    const LinkState& b = states[0];
    Vec3 a_com_W = Vec3::Zero(), alpha_W = Vec3::Zero();
    if (lagged) {
      a_com_W = (b.v_W - previous_v_com_W_) * (1.0 / previous_dt_s_);
      alpha_W = (b.omega_W - previous_omega_W_) * (1.0 / previous_dt_s_);
    }
    for (std::size_t i = 0; i < motion_.size(); ++i) {
      const LinkState& s = states[i];
      dynamics::LinkMotion& m = motion_[i];
      m.R_WL = s.R_WP * R_PL_[i];
      m.p_com_W = s.p_W;
      m.v_com_W = s.v_W;
      m.omega_W = s.omega_W;
    }
    for (Eigen::Index j = 0; j < qd_.size(); ++j) {
      qd_[j] = robot_.jointVelocity(static_cast<int>(j));
      qdd_[j] = cfg_.gait->joint(static_cast<std::size_t>(j), t_s).qdd_radps2;
    }
    // The pass starts from the root frame's origin: c = origin -> centre of mass.
    const Vec3 c = motion_[0].R_WL * robot_.model().links[0].inertial.com_L;
    const Vec3 a_root_W = a_com_W - alpha_W.cross(c) - b.omega_W.cross(b.omega_W.cross(c));
    accel_pass_.accelerations(motion_, qd_, qdd_, a_root_W, alpha_W);
    const Vec3 a_c_W = steady_current_ ? Vec3::Zero() : Vec3(cfg_.current.acceleration_W(t_s));
    for (std::size_t k = 0; k < cfg_.foot_masses.size(); ++k) {
      const HydroConfig::Foot& f = cfg_.foot_masses[k];
      const std::size_t li = static_cast<std::size_t>(f.link);
      const LinkState& s = states[li];
      const dynamics::LinkKinematics& lk = accel_pass_.links()[li];
      const Vec3 r = s.R_WP * foot_mass_geometry_P_[k].centre_L;
      const Vec3 a_p = lk.a_com_W + lk.alpha_W.cross(r) + s.omega_W.cross(s.omega_W.cross(r));
      const Vec3 F = hydro::plateAddedMassForce(hydro::plateAddedMass_kg(cfg_.density_kgm3, f.area_m2(t_s)),
                                                s.R_WP * foot_mass_geometry_P_[k].normal_L, a_p - a_c_W);
      wrench_W_[li].force_N += F;
      wrench_W_[li].moment_Nm += r.cross(F);
    }
    // The counter-inertia C folded into the body (hydro/web_counter_inertia.hpp) taken out
    // again with the same lagged angular acceleration: Bullet's (I + C) alpha + omega x (I + C) omega
    // then stands for I alpha + omega x I omega, up to C (alpha_k - alpha_k-1).
    if (has_counter_inertia_) {
      const Mat3 R_WB = b.R_WP * R_PL_[0];
      const Mat3 C_W = R_WB * cfg_.web_counter_inertia_kgm2.asDiagonal() * R_WB.transpose();
      wrench_W_[0].moment_Nm += C_W * alpha_W + b.omega_W.cross(C_W * b.omega_W);
    }
  }

  // Body: CFD fit, hull damping, Munk wrench, tow force, the current's push (hydro::hullLoad_B),
  // added mass.
  {
    const LinkState& s = states[0];
    // Multiplying by an identity changes nothing, so it is skipped when the axes coincide.
    Mat3 R_WB_rotated;  // only when the body axes are not the principal axes
    const Mat3& R_WB = body_axes_principal_ ? s.R_WP : (R_WB_rotated = s.R_WP * R_PB_);
    const Vec3 a_c_B = steady_current_ ? Vec3::Zero() : Vec3(R_WB.transpose() * cfg_.current.acceleration_W(t_s));
    const hydro::BodyHydroLoad hull_load =
        hydro::hullLoad_B(hull_, R_WB.transpose() * (s.v_W - v_c_W), R_WB.transpose() * s.omega_W, a_c_B);
    cfd_extrapolated_ = cfd_extrapolated_ || hull_load.extrapolated;
    Wrench body_B = hull_load.wrench_B;
    // Added mass: the folded part is in Bullet's inertia; its weight is cancelled here, and the
    // anisotropic remainder uses the last step's acceleration (an accelerating current's push,
    // (rho V + M_A) a_c, is in hull_load).
    if (added_mass_active_) {
      const Vec3 a_W = lagged ? Vec3((s.v_W - previous_v_com_W_) * (1.0 / previous_dt_s_)) : Vec3::Zero();
      body_B.force_N += hydro::residualAddedMassForce_B(cfg_.added_mass, R_WB.transpose() * a_W);
      wrench_W_[0].force_N += folded_weight_cancel_W_;
    }
    previous_v_com_W_ = s.v_W;
    previous_omega_W_ = s.omega_W;
    previous_dt_s_ = dt_s;
    has_previous_ = true;
    wrench_W_[0].force_N += R_WB * body_B.force_N;
    wrench_W_[0].moment_Nm += R_WB * body_B.moment_Nm;
  }

  // Buoyancy at each link's centre of buoyancy.
  for (const BuoyancyTerm& b : buoyancy_) {
    const LinkState& s = states[b.link];
    Wrench& w = wrench_W_[b.link];
    w.force_N += b.F_W;
    if (vertical_buoyancy_) {
      // F = (0, 0, F_z): r x F = (r_y F_z, -r_x F_z, 0), so only two rows of R r are needed
      // (the full cross product with F_x = F_y = 0).
      const double F_z = b.F_W.z();
      w.moment_Nm.x() += s.R_WP.row(1).dot(b.r_P) * F_z;
      w.moment_Nm.y() -= s.R_WP.row(0).dot(b.r_P) * F_z;
    } else {
      w.moment_Nm += (s.R_WP * b.r_P).cross(b.F_W);
    }
  }
}

void HydroPlugin::apply(double t_s, double dt_s) {
  compute(t_s, dt_s);
  robot_.addLinkWrenches(wrench_W_);
}

}  // namespace castor::reference
