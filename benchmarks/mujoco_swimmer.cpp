#include "mujoco_swimmer.hpp"

#include "castor/hydro/foot_added_mass.hpp"
#include "castor/hydro/web_added_mass.hpp"
#include "castor/hydro/munk_moment.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "castor/hydro/buoyancy.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/water_loads.hpp"

namespace castor::bench {

namespace {

MuJoCoSwimmer* g_active = nullptr;  // the swimmer MuJoCo's global callbacks serve

std::string numbers(std::initializer_list<double> v) {
  std::ostringstream s;
  s << std::setprecision(17);
  bool first = true;
  for (double x : v) {
    s << (first ? "" : " ") << x;
    first = false;
  }
  return s.str();
}

void emitBody(std::ostringstream& xml, const robot::RobotModel& model, int link, const robot::Inertial& inertial, int depth) {
  const robot::Link& l = model.links[static_cast<std::size_t>(link)];
  const std::string pad(static_cast<std::size_t>(2 * depth), ' ');
  const Mat3& I = inertial.inertia_com_L;
  xml << pad << "  <inertial pos=\"" << numbers({inertial.com_L.x(), inertial.com_L.y(), inertial.com_L.z()}) << "\" mass=\""
      << numbers({inertial.mass_kg}) << "\" fullinertia=\"" << numbers({I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)})
      << "\"/>\n";
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const robot::Joint& joint = model.joints[j];
    if (joint.parent_link != link) continue;
    const Vec3 p = joint.T_LpJ.translation();
    const Quat q(joint.T_LpJ.linear());
    const robot::Link& child = model.links[static_cast<std::size_t>(joint.child_link)];
    xml << pad << "  <body name=\"" << child.name << "\" pos=\"" << numbers({p.x(), p.y(), p.z()}) << "\" quat=\""
        << numbers({q.w(), q.x(), q.y(), q.z()}) << "\">\n";
    xml << pad << "    <joint name=\"" << joint.name << "\" type=\"hinge\" pos=\"0 0 0\" axis=\""
        << numbers({joint.axis_J.x(), joint.axis_J.y(), joint.axis_J.z()}) << "\" limited=\"false\"/>\n";
    emitBody(xml, model, joint.child_link, child.inertial, depth + 1);
    xml << pad << "  </body>\n";
  }
  (void)l;
}

Mat3 rowMajor(const double* m) {
  Mat3 R;
  R << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return R;
}

}  // namespace

std::string robotMjcf(const scene::Scene& sc, double extra_root_mass_kg, const Vec3& extra_root_inertia_L) {
  const robot::RobotModel& model = sc.robot;
  std::ostringstream xml;
  xml << "<mujoco model=\"" << model.name << "\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "  <option timestep=\"" << numbers({sc.dt_s}) << "\" gravity=\""
      << numbers({sc.gravity_W.x(), sc.gravity_W.y(), sc.gravity_W.z()})
      << "\" integrator=\"Euler\" density=\"0\" viscosity=\"0\">\n"
      << "    <flag contact=\"disable\"/>\n"
      << "  </option>\n"
      << "  <worldbody>\n"
      << "    <body name=\"" << model.links[0].name << "\">\n"
      << "      <freejoint name=\"root\"/>\n";
  robot::Inertial root = model.links[0].inertial;
  root.mass_kg += extra_root_mass_kg;
  root.inertia_com_L += Mat3(extra_root_inertia_L.asDiagonal());
  emitBody(xml, model, 0, root, 2);
  xml << "    </body>\n  </worldbody>\n  <actuator>\n";
  for (const robot::Joint& j : model.joints)
    xml << "    <motor name=\"" << j.name << "\" joint=\"" << j.name << "\" gear=\"1\" ctrllimited=\"false\"/>\n";
  xml << "  </actuator>\n</mujoco>\n";
  return xml.str();
}

MuJoCoSwimmer::MuJoCoSwimmer(const scene::Scene& sc)
    : scene_(sc), gait_(sc.makeGait()), model_(sc.robot), rnea_(model_), accel_pass_(model_) {
  if (g_active) throw std::logic_error("MuJoCoSwimmer: MuJoCo's callbacks are global; one swimmer at a time");
  if (sc.fixed_base) throw std::invalid_argument("MuJoCoSwimmer: floating-base scenes only");
  if (!sc.drive.enabled || !sc.drive.feedforward)
    throw std::invalid_argument("MuJoCoSwimmer: the paper scenes' drive (enabled, with feed-forward) only");
  const hydro::WaterLoads loads = scene::waterLoads(sc);
  added_mass_ = hydro::splitAddedMass(loads.hull.added_mass);
  added_mass_trans_kg_ = loads.hull.added_mass.head<3>();

  // Model from MJCF text through MuJoCo's virtual file system.
  // The webs' counter-inertia, as the reference folds it (reference/web_counter_inertia.hpp): the
  // lagged web added mass needs it here as much as in Bullet.
  web_counter_inertia_L_ = reference::webCounterInertia_L(sc);
  const std::string xml = robotMjcf(sc, added_mass_.folded_mass_kg, added_mass_.folded_inertia_kgm2 + web_counter_inertia_L_);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "castor_robot.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCoSwimmer: cannot create the MJCF file in MuJoCo's VFS");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  m_ = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m_) throw std::runtime_error(std::string("MuJoCoSwimmer: MuJoCo rejected the generated MJCF: ") + error);
  d_ = mj_makeData(m_);

  const std::size_t nl = model_.links.size(), nj = model_.numJoints();
  for (const robot::Link& l : model_.links) body_.push_back(mj_name2id(m_, mjOBJ_BODY, l.name.c_str()));
  for (const robot::Joint& j : model_.joints) {
    const int id = mj_name2id(m_, mjOBJ_JOINT, j.name.c_str());
    qpos_adr_.push_back(m_->jnt_qposadr[id]);
    dof_adr_.push_back(m_->jnt_dofadr[id]);
    actuator_.push_back(mj_name2id(m_, mjOBJ_ACTUATOR, j.name.c_str()));
  }

  // Fluid parameters, relative to each link's centre of mass (MuJoCo gives the state there).
  for (const hydro::WaterLoads::Foot& f : loads.feet) {
    Foot foot{f.link, f.geometry_L, f.law, f.web};
    foot.geometry_C.centre_L -= model_.links[static_cast<std::size_t>(f.link)].inertial.com_L;
    feet_.push_back(foot);
  }
  for (const hydro::WaterLoads::Limb& l : loads.limbs) {
    Limb limb{l.link, l.segment_L};
    limb.segment_C.start_L -= model_.links[static_cast<std::size_t>(l.link)].inertial.com_L;
    limbs_.push_back(limb);
  }
  for (const hydro::WaterLoads::Foot& f : loads.webs) {
    Foot foot{f.link, f.geometry_L, f.law, f.web};
    foot.geometry_C.centre_L -= model_.links[static_cast<std::size_t>(f.link)].inertial.com_L;
    foot_masses_.push_back(foot);
  }
  munk_moment_ = loads.hull.munk_moment;
  body_params_.cfd = loads.hull.cfd;
  body_params_.damping = loads.hull.damping;
  body_params_.r_cop_B = loads.hull.centre_of_pressure_L - model_.links[0].inertial.com_L;
  for (const hydro::WaterLoads::Buoyancy& b : loads.buoyancy) {
    buoyancy_.push_back({b.link, b.volume_m3, b.centre_L - model_.links[static_cast<std::size_t>(b.link)].inertial.com_L});
    if (b.link == 0) body_volume_m3_ += b.volume_m3;
  }
  body_enabled_ = sc.body_forces;

  // Initial state: the scene's pose, joints on the gait at t = 0.
  const Quat q_WB(rotationFromEuler(sc.initial_attitude));
  const Vec3 p = sc.initial_position_W;
  const double root_qpos[7] = {p.x(), p.y(), p.z(), q_WB.w(), q_WB.x(), q_WB.y(), q_WB.z()};
  std::copy(root_qpos, root_qpos + 7, d_->qpos);
  for (int k = 0; k < 3; ++k) d_->qvel[k] = sc.initial_velocity_W[k];  // the free joint's: body frame origin, world axes
  for (std::size_t j = 0; j < nj; ++j) {
    const gait::JointTarget t = gait_.joint(j, 0.0);
    d_->qpos[qpos_adr_[j]] = t.q_rad;
    d_->qvel[dof_adr_[j]] = t.qd_radps;
  }
  links_.resize(nl);
  wrench_W_.resize(nl);
  q_.setZero(static_cast<Eigen::Index>(nj));
  qd_.setZero(static_cast<Eigen::Index>(nj));
  qdd_cmd_.setZero(static_cast<Eigen::Index>(nj));
  motion_.resize(nl);
  qd_fluid_.setZero(static_cast<Eigen::Index>(nj));
  qdd_gait_.setZero(static_cast<Eigen::Index>(nj));
  std::vector<bool> on_chain(nj, false);
  for (const Foot& f : foot_masses_)
    for (int link = f.link; link > 0; link = model_.joints[static_cast<std::size_t>(link - 1)].parent_link)
      on_chain[static_cast<std::size_t>(link - 1)] = true;
  for (std::size_t j = 0; j < nj; ++j)
    if (on_chain[j]) web_chain_joints_.push_back(static_cast<int>(j));

  g_active = this;
  mjcb_passive = &MuJoCoSwimmer::passiveCallback;
  mjcb_control = &MuJoCoSwimmer::controlCallback;
}

MuJoCoSwimmer::~MuJoCoSwimmer() {
  mjcb_passive = nullptr;
  mjcb_control = nullptr;
  g_active = nullptr;
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void MuJoCoSwimmer::step() { mj_step(m_, d_); }
double MuJoCoSwimmer::time() const { return d_->time; }
double MuJoCoSwimmer::jointPosition(int j) const { return d_->qpos[qpos_adr_[static_cast<std::size_t>(j)]]; }
Vec3 MuJoCoSwimmer::rootPosition_W() const {
  return Vec3(d_->xpos[3 * body_[0]], d_->xpos[3 * body_[0] + 1], d_->xpos[3 * body_[0] + 2]);
}
int MuJoCoSwimmer::numDof() const { return m_->nv; }

void MuJoCoSwimmer::passiveCallback(const mjModel_*, mjData_*) { g_active->fluidForces(); }
void MuJoCoSwimmer::controlCallback(const mjModel_*, mjData_*) { g_active->driveTorques(); }

// Centre-of-mass state of every link. cvel is [omega, v] of each body at its tree's subtree
// centre of mass, world axes; a point p of the body moves at v + omega x (p - c).
void MuJoCoSwimmer::gatherLinks() {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const int b = body_[i];
    LinkFrame& f = links_[i];
    const double* cvel = d_->cvel + 6 * b;
    const double* c = d_->subtree_com + 3 * m_->body_rootid[b];
    f.p_com_W = Vec3(d_->xipos[3 * b], d_->xipos[3 * b + 1], d_->xipos[3 * b + 2]);
    f.R_WL = rowMajor(d_->xmat + 9 * b);
    f.omega_W = Vec3(cvel[0], cvel[1], cvel[2]);
    f.v_com_W = Vec3(cvel[3], cvel[4], cvel[5]) + f.omega_W.cross(f.p_com_W - Vec3(c[0], c[1], c[2]));
  }
}

// The fluid's wrench on every link, as reference::Water::compute composes the force laws, at each
// link's centre of mass; then added to qfrc_passive.
void MuJoCoSwimmer::fluidForces() {
  gatherLinks();
  const double t = d_->time, rho = scene_.density_kgm3;
  for (Wrench& w : wrench_W_) w = Wrench{};
  const Vec3 v_c_W = scene_.current.velocity_W(t);

  for (const Foot& f : feet_) {
    const LinkFrame& s = links_[static_cast<std::size_t>(f.link)];
    RigidState rs;
    rs.p_WLo = s.p_com_W;
    rs.R_WL = s.R_WL;
    rs.v_W = s.v_com_W;
    rs.omega_W = s.omega_W;
    const double area = f.web.area_m2(gait_, t);
    wrench_W_[static_cast<std::size_t>(f.link)] += hydro::footLoad(f.geometry_C, rs, v_c_W, area, rho, f.law).wrench_W;
  }
  for (const Limb& l : limbs_) {
    const LinkFrame& s = links_[static_cast<std::size_t>(l.link)];
    RigidState rs;
    rs.p_WLo = s.p_com_W;
    rs.R_WL = s.R_WL;
    rs.v_W = s.v_com_W;
    rs.omega_W = s.omega_W;
    wrench_W_[static_cast<std::size_t>(l.link)] += hydro::limbDrag(l.segment_C, rs, v_c_W, rho);
  }
  if (!foot_masses_.empty()) {
    const LinkFrame& b = links_[0];
    const double dt = m_->opt.timestep;
    const Vec3 a_com_W = has_previous_ ? Vec3((b.v_com_W - previous_v_com_W_) / dt) : Vec3::Zero();
    const Vec3 alpha_W = has_previous_ ? Vec3((b.omega_W - previous_omega_W_) / dt) : Vec3::Zero();
    for (std::size_t i = 0; i < links_.size(); ++i)
      motion_[i] = {links_[i].R_WL, links_[i].p_com_W, links_[i].v_com_W, links_[i].omega_W};
    for (Eigen::Index j = 0; j < qd_fluid_.size(); ++j) qd_fluid_[j] = d_->qvel[dof_adr_[static_cast<std::size_t>(j)]];
    for (const int j : web_chain_joints_) qdd_gait_[j] = gait_.joint(static_cast<std::size_t>(j), t).qdd_radps2;
    const Vec3 c = b.R_WL * model_.links[0].inertial.com_L;
    accel_pass_.accelerations(motion_, qd_fluid_, qdd_gait_, a_com_W - alpha_W.cross(c) - b.omega_W.cross(b.omega_W.cross(c)),
                              alpha_W);
    const Vec3 a_c_W = scene_.current.acceleration_W(t);
    for (const Foot& f : foot_masses_) {
      const auto li = static_cast<std::size_t>(f.link);
      const LinkFrame& s = links_[li];
      const dynamics::LinkKinematics& k = accel_pass_.links()[li];
      const Vec3 r = s.R_WL * f.geometry_C.centre_L;
      const Vec3 a_p = k.a_com_W + k.alpha_W.cross(r) + s.omega_W.cross(s.omega_W.cross(r));
      // The whole law (hydro/web_added_mass.hpp), as castor's Bullet water applies it.
      const double area = f.web.area_m2(gait_, t);
      hydro::WebMotion m;
      m.added_mass_kg = hydro::plateAddedMass_kg(rho, area);
      m.n = s.R_WL * f.geometry_C.normal_L;
      hydro::WebAddedMassLoad load;
      if (scene_.foot_added_mass_whole_law) {
        m.added_mass_rate_kgps = hydro::plateAddedMassRate_kgps(rho, area, f.web.areaRate_m2ps(gait_, t));
        m.omega_radps = s.omega_W;
        m.v_rel_mps = s.v_com_W + s.omega_W.cross(r) - v_c_W;
        load = hydro::webAddedMassVelocityLoad(m);
      }
      load.inertial_N = hydro::plateAddedMassForce(m.added_mass_kg, m.n, a_p - a_c_W);
      const Vec3 F = load.force_N();
      wrench_W_[li].force_N += F;
      wrench_W_[li].moment_Nm += r.cross(F) + load.moment_Nm;
    }
    const Mat3 C_W = b.R_WL * web_counter_inertia_L_.asDiagonal() * b.R_WL.transpose();
    wrench_W_[0].moment_Nm += C_W * alpha_W + b.omega_W.cross(C_W * b.omega_W);
  }
  {
    const LinkFrame& s = links_[0];
    const Mat3& R_WB = s.R_WL;
    Wrench body_B;
    if (munk_moment_)
      body_B += hydro::munkWrench_B(added_mass_trans_kg_, R_WB.transpose() * (s.v_com_W - v_c_W), R_WB.transpose() * s.omega_W);
    if (body_enabled_) {
      Vec6 nu_rel;
      nu_rel << R_WB.transpose() * (s.v_com_W - v_c_W), R_WB.transpose() * s.omega_W;
      body_B += hydro::bodyHydroLoad(body_params_, nu_rel).wrench_B;
    }
    body_B.force_N += scene_.body.tow_force_B;
    if (added_mass_.folded_mass_kg > 0.0 || !added_mass_.residual_mass_kg.isZero(0.0) || !scene_.current.isSteady()) {
      const double dt = m_->opt.timestep;
      const Vec3 a_W = has_previous_ ? Vec3((s.v_com_W - previous_v_com_W_) / dt) : Vec3::Zero();
      body_B.force_N += hydro::residualAddedMassForce_B(added_mass_, R_WB.transpose() * a_W);
      body_B.force_N += hydro::fluidAccelerationForce_B(rho, body_volume_m3_, added_mass_trans_kg_,
                                                        R_WB.transpose() * scene_.current.acceleration_W(t));
      wrench_W_[0].force_N += -added_mass_.folded_mass_kg * scene_.gravity_W;
    }
    previous_v_com_W_ = s.v_com_W;
    previous_omega_W_ = s.omega_W;
    has_previous_ = true;
    wrench_W_[0].force_N += R_WB * body_B.force_N;
    wrench_W_[0].moment_Nm += R_WB * body_B.moment_Nm;
  }
  for (const Buoyancy& b : buoyancy_) {
    const LinkFrame& s = links_[static_cast<std::size_t>(b.link)];
    const Vec3 F = hydro::buoyancyForce_W(rho, b.volume_m3, scene_.gravity_W);
    Wrench& w = wrench_W_[static_cast<std::size_t>(b.link)];
    w.force_N += F;
    w.moment_Nm += (s.R_WL * b.r_C_L).cross(F);
  }
  for (std::size_t i = 0; i < wrench_W_.size(); ++i) {
    const Wrench& w = wrench_W_[i];
    if (w.force_N.isZero(0.0) && w.moment_Nm.isZero(0.0)) continue;
    mj_applyFT(m_, d_, w.force_N.data(), w.moment_Nm.data(), links_[i].p_com_W.data(), body_[i], d_->qfrc_passive);
  }
}

// The reference drive (joint_drive.hpp): computed torque with the fluid wrenches just computed,
// the base's pose and velocity and no base acceleration.
void MuJoCoSwimmer::driveTorques() {
  const double t = d_->time;
  const double w = 2.0 * M_PI * scene_.drive.bandwidth_hz, z = scene_.drive.damping_ratio;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    const auto ju = static_cast<std::size_t>(j);
    q_[j] = d_->qpos[qpos_adr_[ju]];
    qd_[j] = d_->qvel[dof_adr_[ju]];
    const gait::JointTarget target = gait_.joint(ju, t);
    const double e = target.q_rad - q_[j], ed = target.qd_radps - qd_[j];
    max_error_ = std::max(max_error_, std::abs(e));
    qdd_cmd_[j] = target.qdd_radps2 + w * w * e + 2.0 * z * w * ed;
  }
  const LinkFrame& root = links_[0];
  dynamics::BaseMotion base;
  base.T_W_root.linear() = root.R_WL;
  base.T_W_root.translation() = Vec3(d_->xpos[3 * body_[0]], d_->xpos[3 * body_[0] + 1], d_->xpos[3 * body_[0] + 2]);
  base.omega_W = root.omega_W;
  base.v_W = root.v_com_W + root.omega_W.cross(Vec3(base.T_W_root.translation()) - root.p_com_W);
  rnea_.inverseDynamics(base, q_, qd_, qdd_cmd_, wrench_W_, scene_.gravity_W);
  for (std::size_t j = 0; j < actuator_.size(); ++j) d_->ctrl[actuator_[j]] = rnea_.joints()[j].torque_Nm;
}

}  // namespace castor::bench
