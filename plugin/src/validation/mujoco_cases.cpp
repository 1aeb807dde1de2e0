// Validation against another engine nobody here wrote (docs/physics.md §8): MuJoCo's built-in
// inertia-box fluid model (its `density` and `viscosity` options, MuJoCo's
// src/engine/engine_passive.c and doc/computation/fluid.rst). For a body of mass M and principal
// inertia I, MuJoCo takes the equivalent box b_i = sqrt(6 (I_j + I_k - I_i) / M) and applies, in
// body axes at the centre of mass,
//   F_i = -3 pi mu d v_i - 1/2 rho b_j b_k |v_i| v_i,
//   T_i = -pi mu d^3 w_i - rho b_i (b_j^4 + b_k^4) / 64 |w_i| w_i,     d = (b_x + b_y + b_z) / 3.
// That is castor's hull damping law (linear plus quadratic per axis) with the coefficients below,
// so the same hull towed, released, and tilted on an offset centre of buoyancy must move alike in
// both engines. MuJoCo's side is its own model, not castor code; castor's buoyancy is mirrored
// into MuJoCo as an applied force at the centre of buoyancy.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "cases.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "hull_scene.hpp"

#if CASTOR_HAS_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace castor::validation {

#if CASTOR_HAS_MUJOCO
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1000.0;  // kg/m^3
constexpr double kMu = 0.5;      // Pa s: viscous enough that MuJoCo's linear terms matter

struct Fluid {
  Vec3 box = Vec3::Zero();
  Vec6 linear = Vec6::Zero(), quadratic = Vec6::Zero();
};

/// MuJoCo's inertia-box coefficients for a body, as castor hull damping coefficients.
Fluid inertiaBox(double M, const Vec3& I) {
  Fluid f;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    f.box[i] = std::sqrt(6.0 * (I[j] + I[k] - I[i]) / M);
  }
  const double d = f.box.sum() / 3.0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    f.linear[i] = 3.0 * kPi * kMu * d;
    f.linear[3 + i] = kPi * kMu * d * d * d;
    f.quadratic[i] = 0.5 * kRho * f.box[j] * f.box[k];
    f.quadratic[3 + i] = kRho * f.box[i] * (std::pow(f.box[j], 4) + std::pow(f.box[k], 4)) / 64.0;
  }
  return f;
}

struct MjHull {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  MjHull(const HullSpec& h, const std::string& dir) {
    std::filesystem::create_directories(dir);
    const std::string path = (std::filesystem::path(dir) / "hull_mujoco.xml").string();
    std::ostringstream x;
    x << std::setprecision(17) << "<mujoco model=\"hull\">\n  <option timestep=\"" << h.dt_s << "\" gravity=\"" << h.gravity_W.x()
      << " " << h.gravity_W.y() << " " << h.gravity_W.z() << "\" density=\"" << kRho << "\" viscosity=\"" << kMu
      << "\" integrator=\"Euler\">\n    <flag contact=\"disable\"/>\n  </option>\n"
      << "  <worldbody>\n    <body name=\"hull\">\n      <freejoint/>\n      <inertial pos=\"0 0 0\" mass=\"" << h.mass_kg
      << "\" diaginertia=\"" << h.inertia_kgm2.x() << " " << h.inertia_kgm2.y() << " " << h.inertia_kgm2.z()
      << "\"/>\n    </body>\n  </worldbody>\n</mujoco>\n";
    std::ofstream(path) << x.str();
    char error[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
    if (!m) throw std::runtime_error("MuJoCo could not load " + path + ": " + error);
    d = mj_makeData(m);
    // Start attitude: Z-Y-X Euler to MuJoCo's quaternion (w, x, y, z).
    const Vec3 a = h.initial_rpy_deg * (kPi / 180.0);
    const Quat q = Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
                   Eigen::AngleAxisd(a.x(), Vec3::UnitX());
    d->qpos[3] = q.w(), d->qpos[4] = q.x(), d->qpos[5] = q.y(), d->qpos[6] = q.z();
    for (int i = 0; i < 3; ++i) d->qvel[i] = h.initial_velocity_W[i];
    mj_forward(m, d);
  }
  ~MjHull() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  MjHull(const MjHull&) = delete;
  MjHull& operator=(const MjHull&) = delete;
  Mat3 R() const {
    Mat3 r;
    for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = d->xmat[9 + i];  // body 1, row-major
    return r;
  }
  /// One step with a world-frame force at the centre of mass, and buoyancy mirrored from castor's
  /// law (rho V g upward at the centre of buoyancy) if volume > 0.
  void step(const Vec3& force_W, double volume_m3, const Vec3& cob_B, const Vec3& g_W) {
    Vec3 F = force_W, T = Vec3::Zero();
    if (volume_m3 > 0.0) {
      const Vec3 Fb = -kRho * volume_m3 * g_W;
      F += Fb;
      T += (R() * cob_B).cross(Fb);
    }
    for (int i = 0; i < 3; ++i) d->xfrc_applied[6 + i] = F[i], d->xfrc_applied[9 + i] = T[i];
    mj_step(m, d);
  }
  Vec3 velocity_W() const { return Vec3(d->qvel[0], d->qvel[1], d->qvel[2]); }
  double roll() const { return std::atan2(d->xmat[9 + 7], d->xmat[9 + 8]); }
  double pitch() const { return -std::asin(d->xmat[9 + 6]); }
};

HullSpec mujocoHull(const CaseContext& ctx) {
  HullSpec h;
  h.added_mass = false;  // the inertia-box model has no added mass
  h.body_forces = true;
  const Fluid f = inertiaBox(h.mass_kg, h.inertia_kgm2);
  h.damping_linear = f.linear;
  h.damping_quadratic = f.quadratic;
  if (ctx.corrupt) h.damping_quadratic *= 2.0;
  return h;
}

Vec3 castorVelocity(reference::ReferenceSimulation& sim) {
  const io::PostureSample s = sim.posture(nullptr);
  return rotationFromEuler(s.euler) * s.v_B;
}

std::vector<Row> mujocoTow(const CaseContext& ctx) {
  HullSpec h = mujocoHull(ctx);
  h.gravity_W = Vec3::Zero();
  h.buoyancy = false;
  const Vec3 F(1.5, 1.0, 0.5);
  h.tow_force_B = F;  // the hull does not turn: body and world axes stay aligned
  h.duration_s = 10.0;
  const std::size_t n = static_cast<std::size_t>(std::llround(h.duration_s / h.dt_s));
  Vec3 v_castor, v_mujoco;
  {
    const scene::Scene sc = hullScene(h, ctx.work_dir + "/tow");
    reference::ReferenceSimulation sim(sc);
    for (std::size_t i = 0; i < n; ++i) sim.step();
    v_castor = castorVelocity(sim);
    MjHull mj(h, ctx.work_dir + "/tow");
    for (std::size_t i = 0; i < n; ++i) mj.step(F, 0.0, Vec3::Zero(), h.gravity_W);
    v_mujoco = mj.velocity_W();
  }
  // Released from the towed speed: the velocity 1 s later.
  h.tow_force_B = Vec3::Zero();
  h.initial_velocity_W = v_mujoco;
  h.duration_s = 1.0;
  const std::size_t n_release = static_cast<std::size_t>(std::llround(h.duration_s / h.dt_s));
  const scene::Scene sc = hullScene(h, ctx.work_dir + "/release");
  reference::ReferenceSimulation sim(sc);
  for (std::size_t i = 0; i < n_release; ++i) sim.step();
  MjHull mj(h, ctx.work_dir + "/release");
  for (std::size_t i = 0; i < n_release; ++i) mj.step(Vec3::Zero(), 0.0, Vec3::Zero(), h.gravity_W);
  const double released_castor = castorVelocity(sim).norm(), released_mujoco = mj.velocity_W().norm();
  const std::string src = "MuJoCo 2.2 inertia-box fluid model (density 1000, viscosity 0.5), tow force (1.5, 1, 0.5) N";
  const double tol = 0.005 * v_mujoco.norm();
  return {{"", "towed u, m/s", v_castor.x(), v_mujoco.x(), tol, src},
          {"", "towed v, m/s", v_castor.y(), v_mujoco.y(), tol, src},
          {"", "towed w, m/s", v_castor.z(), v_mujoco.z(), tol, src},
          {"", "speed 1 s after release, m/s", released_castor, released_mujoco, 0.01 * released_mujoco, src}};
}

std::vector<Row> mujocoBuoyancy(const CaseContext& ctx) {
  HullSpec h = mujocoHull(ctx);
  h.centre_of_buoyancy_B = Vec3(-0.006, 0.01, 0.03);
  h.initial_rpy_deg = Vec3(-10.0, 8.0, 0.0);
  const double t_check = 1.0;
  h.duration_s = 30.0;
  const std::size_t n = static_cast<std::size_t>(std::llround(h.duration_s / h.dt_s));
  const std::size_t n_check = static_cast<std::size_t>(std::llround(t_check / h.dt_s));
  const scene::Scene sc = hullScene(h, ctx.work_dir);
  reference::ReferenceSimulation sim(sc);
  MjHull mj(h, ctx.work_dir);
  double roll_castor_1 = 0, roll_mujoco_1 = 0;
  const Vec3 cob_mujoco = ctx.corrupt ? Vec3(-0.006, -0.01, 0.03) : h.centre_of_buoyancy_B;
  for (std::size_t i = 0; i < n; ++i) {
    sim.step();
    mj.step(Vec3::Zero(), h.volume_m3, cob_mujoco, h.gravity_W);
    if (i + 1 == n_check) roll_castor_1 = sim.posture(nullptr).euler.roll_rad, roll_mujoco_1 = mj.roll();
  }
  const io::PostureSample s = sim.posture(nullptr);
  const double deg = 180.0 / kPi;
  const std::string src =
      "MuJoCo 2.2 free body, inertia-box fluid model, castor's buoyancy mirrored as a force at the "
      "centre of buoyancy (-6, 10, 30) mm; released from roll -10, pitch 8 deg";
  return {{"", "roll at t = 1 s, deg", roll_castor_1 * deg, roll_mujoco_1 * deg, 0.1, src},
          {"", "rest roll, deg", s.euler.roll_rad * deg, mj.roll() * deg, 0.05, src},
          {"", "rest pitch, deg", s.euler.pitch_rad * deg, mj.pitch() * deg, 0.05, src}};
}

}  // namespace

std::vector<Case> mujocoCases() {
  return {{"mujoco_tow", "MuJoCo's inertia-box fluid model vs castor's hull damping: towed and released", true, mujocoTow},
          {"mujoco_buoyancy", "MuJoCo free body with castor's buoyancy mirrored: decay and rest attitude", true, mujocoBuoyancy}};
}

#else

std::vector<Case> mujocoCases() {
  auto missing = [](const CaseContext&) -> std::vector<Row> {
    throw std::runtime_error("castor was built without MuJoCo (libmujoco-dev); this case cannot run");
  };
  return {{"mujoco_tow", "MuJoCo's inertia-box fluid model (not built)", true, missing},
          {"mujoco_buoyancy", "MuJoCo with castor's buoyancy mirrored (not built)", true, missing}};
}

#endif

}  // namespace castor::validation
