// Validation cases of the webs' whole added-mass law (docs/physics.md §4.6, §8), each with its
// reference value written out here from the fluid momentum P = m_a n (n . v) of a flat plate
// (Lamb 1932, ch. VI: the disk's m_a = (8/3) rho a^3), never from castor's hydro/ code:
//   web_opening   a plate that opens (its area on the web schedule, written out below): moving at
//                 a prescribed constant velocity along its normal it feels F = -m_a' v; released
//                 free, body and entrained water keep their momentum, so
//                 (m + m_a(t)) v(t) = (m + m_a(0)) v0;
//   web_turning   a plate turning at a constant rate about an axis in its plane while its centre
//                 moves at constant velocity: F = -m_a ((n.v) n' + (n'.v) n), M = -m_a (n.v)(v x n);
//   web_cycle     the shipped alternate gait with the body held still in still water: over a
//                 whole cycle the added-mass force on each web has zero mean.
// castor's side is the reference simulator's Bullet water on a multibody. With
// `corrupt` the plugin applies only the acceleration part -M_A a_r (the earlier half law), and
// every case must fail.

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cases.hpp"
#include "castor/reference/bullet_robot.hpp"
#include "castor/reference/lagged_web_added_mass.hpp"
#include "castor/reference/water.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/scene/scene_loader.hpp"
#include "castor/scene/water_loads.hpp"

namespace castor::validation {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The disk of equal area (Lamb 1932, sec. 108), as castor's web: m_a = (8/3) rho (A/pi)^(3/2).
double diskAddedMass(double rho, double area) { return 8.0 / 3.0 * rho * std::pow(area / kPi, 1.5); }

// A lone plate: one rigid link of the given mass with the web at its centre of mass, normal n_L.
robot::RobotModel plateModel(double mass_kg) {
  robot::RobotModel m;
  m.name = "plate";
  robot::Link l;
  l.name = "plate";
  l.inertial.mass_kg = mass_kg;
  // A 80 x 60 x 4 mm aluminium-like slab's inertia, scaled to the mass.
  l.inertial.inertia_com_L = Vec3(mass_kg / 12 * (0.06 * 0.06 + 0.004 * 0.004), mass_kg / 12 * (0.08 * 0.08 + 0.004 * 0.004),
                                  mass_kg / 12 * (0.08 * 0.08 + 0.06 * 0.06))
                                 .asDiagonal();
  m.links.push_back(l);
  return m;
}

// The web's schedule of these cases (docs/physics.md §1), written out: a gait at f_hz whose web
// opens over the window w/f centred on t = 1/f, as s(y) = y^3 (10 - 15 y + 6 y^2),
// y = (t - 1/f) f / w + 1/2, from area_c to area_e (and contracts, centred on t = 1/(2f)).
struct Schedule {
  double f_hz = 1.0, window = 0.4, area_c = 0.0016, area_e = 0.0048;
  double y(double t) const { return (t - 1.0 / f_hz) * f_hz / window + 0.5; }
  double area(double t) const {
    const double u = std::clamp(y(t), 0.0, 1.0);
    return area_c + (area_e - area_c) * u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
  }
  double areaRate(double t) const {
    const double u = y(t);
    if (u <= 0.0 || u >= 1.0) return 0.0;
    return (area_e - area_c) * 30.0 * u * u * (1.0 - u) * (1.0 - u) * f_hz / window;
  }
  gait::Gait gait() const {
    gait::GaitParams p;
    p.type = gait::GaitType::alternate;  // leg 0 at phase 0: its web opens around t = 1/f
    p.frequency_hz = f_hz;
    p.power_stroke_fraction = 0.5;
    p.ramp_cycles = 0.0;
    p.web_switch_fraction = window;
    return gait::Gait(p, {});
  }
};

struct PlateWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  robot::RobotModel model;
  gait::Gait gait;
  std::unique_ptr<reference::BulletRobot> robot;
  std::unique_ptr<Water> water;

  // A plate of mass_kg whose web (normal n_L, at its centre of mass) follows `gait`'s leg 0, or is
  // extended throughout with gait.type = none.
  PlateWorld(double mass_kg, const Vec3& n_L, const gait::Gait& g, const Schedule& sch, double rho, bool whole_law)
      : model(plateModel(mass_kg)), gait(g) {
    world.setGravity(btVector3(0, 0, 0));
    robot = std::make_unique<reference::BulletRobot>(model, false, robot::Pose::Identity());
    world.addMultiBody(robot->multiBody());
    hydro::WaterLoads loads;
    loads.density_kgm3 = rho;
    loads.gravity_W = Vec3::Zero();
    hydro::WaterLoads::Foot web;
    web.link = 0;
    web.geometry_L.centre_L = Vec3::Zero();
    web.geometry_L.normal_L = n_L;
    web.geometry_L.axis_L = n_L.unitOrthogonal();
    web.web = {0, sch.area_c, sch.area_e};
    loads.webs.push_back(web);
    loads.web_added_mass_whole_law = whole_law;
    water = std::make_unique<Water>(world, *robot, loads, gait, Vec3::Zero());
  }
  ~PlateWorld() {
    water.reset();
    world.removeMultiBody(robot->multiBody());
  }
  void setMotion(const Mat3& R_WL, const Vec3& v_W, const Vec3& omega_W) {
    btMultiBody* mb = robot->multiBody();
    const Eigen::Quaterniond q(Mat3(R_WL * robot->T_LP(0).linear()));  // Bullet's base is the principal frame
    // Bullet's base rotation is world-to-base.
    mb->setWorldToBaseRot(btQuaternion(q.x(), q.y(), q.z(), q.w()).inverse());
    mb->setBaseVel(btVector3(v_W.x(), v_W.y(), v_W.z()));
    mb->setBaseOmega(btVector3(omega_W.x(), omega_W.y(), omega_W.z()));
  }
  /// One internal step of dt from t_s with the water's loads applied first.
  void step(double t_s, double dt) {
    water->apply(t_s, dt);
    world.stepSimulation(dt, 1, dt);
  }
  Vec3 velocity_W() const {
    const btVector3 v = robot->multiBody()->getBaseVel();
    return Vec3(v.x(), v.y(), v.z());
  }
};

std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

// ---- web_opening -----------------------------------------------------------------------------------
std::vector<Row> webOpening(const CaseContext& ctx) {
  const double rho = 1000.0, V = 0.37;
  const Vec3 n = Vec3(0.0, 0.6, 0.8);
  const Schedule sch;  // opens from 0.0016 to 0.0048 m^2 between t = 0.8 s and 1.2 s
  const bool whole = !ctx.corrupt;

  // Prescribed: the plate held at constant velocity V n through the opening; the water's force
  // against -m_a' V n, m_a' = (3/2) m_a A'/A.
  double worst = 0.0, scale = 0.0;
  {
    PlateWorld pw(0.5, n, sch.gait(), sch, rho, whole);
    const double dt = 1e-3;
    for (int k = 0; k <= 400; ++k) {
      const double t = 0.8 + k * dt;
      pw.setMotion(Mat3::Identity(), V * n, Vec3::Zero());
      pw.water->compute(t, dt);
      const Vec3 F = pw.water->webAddedMass_W()[0].force_N();
      const double m_dot = 1.5 * diskAddedMass(rho, sch.area(t)) * sch.areaRate(t) / sch.area(t);
      const Vec3 F_ref = -m_dot * V * n;
      worst = std::max(worst, (F - F_ref).norm());
      scale = std::max(scale, F_ref.norm());
    }
  }
  // Free: released at V along its normal at t = 0.75 s, nothing else acting; the momentum of the
  // plate and its water is kept through the opening.
  const double m = 0.5, t0 = 0.75, t1 = 1.25, dt = 1e-3;
  double v_end = 0.0;
  {
    PlateWorld pw(m, n, sch.gait(), sch, rho, whole);
    pw.setMotion(Mat3::Identity(), V * n, Vec3::Zero());
    const auto steps = static_cast<int>(std::llround((t1 - t0) / dt));
    for (int k = 0; k < steps; ++k) pw.step(t0 + k * dt, dt);
    v_end = pw.velocity_W().dot(n);
  }
  const double v_ref = (m + diskAddedMass(rho, sch.area(t0))) * V / (m + diskAddedMass(rho, sch.area(t1)));
  const std::string src_p =
      "F = -m_a' v, m_a = (8/3) rho (A/pi)^1.5, m_a' = (3/2) m_a A'/A; A from 0.0016 to 0.0048 m^2 by the quintic "
      "smootherstep over 0.8 ... 1.2 s, v = 0.37 m/s along n";
  const std::string src_f = "(m + m_a(t)) v(t) = (m + m_a(0)) v0: m = 0.5 kg, v0 = 0.37 m/s, A from 0.0016 to 0.0048 m^2";
  return {{"", "prescribed: max |F - F_ref| / max |F_ref|", scale > 0 ? worst / scale : worst, 0.0, 1e-9, src_p},
          {"", "free: normal speed after the opening, m/s", v_end, v_ref, 2e-3 * v_ref, src_f}};
}

// ---- web_turning -----------------------------------------------------------------------------------
std::vector<Row> webTurning(const CaseContext& ctx) {
  const double rho = 1000.0, A = 0.0048, Omega = 4.1;  // rad/s about e, in the plate's plane at t = 0
  const Vec3 n0 = Vec3(1.0, 0.0, 0.0), e = Vec3(0.0, 0.6, 0.8), V = Vec3(0.21, -0.13, 0.34);
  const double m_a = diskAddedMass(rho, A);
  Schedule sch;
  sch.area_c = sch.area_e = A;  // the web held at one area
  PlateWorld pw(0.3, Vec3::UnitX(), sch.gait(), sch, rho, !ctx.corrupt);
  double worst_F = 0.0, scale_F = 0.0, worst_M = 0.0, scale_M = 0.0;
  const double dt = 1e-3;
  for (int k = 0; k <= 1500; ++k) {
    const double t = k * dt;
    // The plate frame turned by Omega t about e (e is in the plate, so it stays there).
    const Mat3 R = Eigen::AngleAxisd(Omega * t, e).toRotationMatrix();
    pw.setMotion(R, V, Omega * e);
    pw.water->compute(t, dt);
    const Vec3 n = std::cos(Omega * t) * n0 + std::sin(Omega * t) * e.cross(n0);
    const Vec3 n_dot = Omega * e.cross(n);
    const Vec3 F_ref = -m_a * (n.dot(V) * n_dot + n_dot.dot(V) * n);
    const Vec3 M_ref = -m_a * n.dot(V) * V.cross(n);
    const hydro::WebAddedMassLoad& load = pw.water->webAddedMass_W()[0];
    worst_F = std::max(worst_F, (load.force_N() - F_ref).norm());
    scale_F = std::max(scale_F, F_ref.norm());
    worst_M = std::max(worst_M, (load.moment_Nm - M_ref).norm());
    scale_M = std::max(scale_M, M_ref.norm());
  }
  const std::string src =
      "F = -m_a ((n.v) n' + (n'.v) n), n' = Omega e x n, M = -m_a (n.v) (v x n); m_a = (8/3) rho (A/pi)^1.5, "
      "A = 0.0048 m^2, Omega = 4.1 rad/s, v = (0.21, -0.13, 0.34) m/s, 1.5 s";
  return {{"", "force: max |F - F_ref| / max |F_ref|", worst_F / scale_F, 0.0, 1e-9, src},
          {"", "moment: max |M - M_ref| / max |M_ref|", worst_M / scale_M, 0.0, 1e-9, src}};
}

// ---- web_cycle -------------------------------------------------------------------------------------
// The reference steps Bullet's semi-implicit Euler, whose velocities stand half a step behind its
// positions: the mean of a derivative it samples is zero only to first order in dt. The case
// reads it at the shipped step and at a tenth of it.
struct CycleMean {
  std::vector<Vec3> mean_N;  // per web
  double peak_N = 0.0;
};

CycleMean cycleMean(const CaseContext& ctx, double dt_s) {
  std::vector<scene::Override> o;
  for (const char* s : {"robot.fixed_base=true", "simulation.duration=4", "analysis.settle_time=1"})
    o.push_back(scene::parseOverride(s));
  o.push_back(scene::parseOverride("simulation.dt=" + num(dt_s)));
  if (ctx.corrupt) o.push_back(scene::parseOverride("hydro.foot_added_mass_law=\"acceleration_only\""));
  const scene::Scene sc = scene::loadScene(ctx.source_dir + "/scenes/alternate.toml", o);
  reference::ReferenceSimulation sim(sc);
  const double T = 1.0 / sc.gait.frequency_hz;
  const auto per_cycle = static_cast<std::size_t>(std::llround(T / sc.dt_s));
  // Skip the start-up ramp and the drive's transient: two cycles, then average over one.
  for (std::size_t i = 0; i < 2 * per_cycle; ++i) sim.step();
  CycleMean out;
  out.mean_N.assign(sim.water().webAddedMass_W().size(), Vec3::Zero());
  for (std::size_t i = 0; i < per_cycle; ++i) {
    sim.step();
    for (std::size_t k = 0; k < out.mean_N.size(); ++k) {
      const Vec3 F = sim.water().webAddedMass_W()[k].force_N();
      out.mean_N[k] += F / static_cast<double>(per_cycle);
      out.peak_N = std::max(out.peak_N, F.norm());
    }
  }
  return out;
}

std::vector<Row> webCycle(const CaseContext& ctx) {
  std::vector<Row> rows;
  const std::string src =
      "F = -d/dt(M_A v_r) of a periodic motion has zero mean over a whole cycle (the shipped alternate gait, body held, "
      "still water); Bullet's Euler step samples it to first order in dt";
  for (const double dt : {1e-3, 1e-4}) {
    const CycleMean m = cycleMean(ctx, dt);
    for (std::size_t k = 0; k < m.mean_N.size(); ++k)
      rows.push_back({"",
                      "web " + std::to_string(k) + ", dt = " + num(dt * 1000.0) + " ms: |mean force| over a cycle, N (peak " +
                          num(m.peak_N) + " N)",
                      m.mean_N[k].norm(), 0.0, dt >= 1e-3 ? 1e-3 : 1e-4, src});
  }
  return rows;
}

}  // namespace

std::vector<Case> webAddedMassCases() {
  return {
      {"web_opening", "plate opening at a constant rate: prescribed motion F = -m_a' v, free motion keeps momentum", true,
       webOpening},
      {"web_turning", "plate turning about an axis in its plane, centre at constant velocity: force and moment", true,
       webTurning},
      {"web_cycle", "shipped alternate gait, body held in still water: zero mean added-mass force per web", true, webCycle},
  };
}

}  // namespace castor::validation
