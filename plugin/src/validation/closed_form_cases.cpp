// Validation cases whose reference value is a closed form written out here (docs/physics.md §8):
// free decay of a limbless hull (period, no growth, logarithmic decrement), the tilt at which a
// hull with an offset centre of buoyancy rests, a towed hull's terminal velocity, free drift in a
// uniform and in an oscillating current, and conservation without fluid or gravity. Nothing here
// calls castor's hydro/, gait/, dynamics/ or theory/ code; the castor side is the reference
// simulator, run on a scene the case writes.

#include <cmath>
#include <memory>
#include <sstream>

#include "cases.hpp"
#include "castor/reference/bullet_robot.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene_loader.hpp"
#include "hull_scene.hpp"
#include "signals.hpp"

namespace castor::validation {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// ---- free decay, damping off ---------------------------------------------------------------------
// A neutrally buoyant hull with its centre of buoyancy h above its centre of mass, tilted by a0
// and released: K = -m g h sin(phi), so T = 2 pi sqrt((I + A) / (m g h)) (amplitude-corrected).
std::vector<Row> freeDecay(const CaseContext& ctx, int axis) {
  HullSpec h;
  h.added_mass = true;
  h.added << 0.89, 1.59, 3.77, 0.0017, 0.0067, 0.0011;  // Lamb about the ellipsoid's centre; the closed form takes any
  const double a0_deg = 5.0, hcb = 0.03;
  h.centre_of_buoyancy_B = Vec3(0, 0, ctx.corrupt ? -hcb : hcb);
  if (axis == 0)
    h.initial_rpy_deg = Vec3(a0_deg, 0, 0);
  else
    h.initial_rpy_deg = Vec3(0, a0_deg, 0);
  const double I = h.inertia_kgm2[axis] + h.added[3 + axis];
  const double k = h.mass_kg * 9.81 * hcb;
  const double T = 2.0 * kPi * std::sqrt(I / k) * amplitudeFactor(a0_deg * kDeg);
  h.duration_s = 5.0 * T;
  const Recording rec = record(hullScene(h, ctx.work_dir));
  const std::vector<double> x = axis == 0 ? rec.roll() : rec.pitch();
  const double period = meanPeriod(rec.t, x);
  const std::vector<double> p = peaks(x);
  const double growth = p.empty() ? std::nan("") : p.back() / (a0_deg * kDeg);
  const std::string ax = axis == 0 ? "roll" : "pitch";
  std::ostringstream src;
  src << "T = 2 pi sqrt((I + A)/(m g h)) (1 + a^2/16 + 11 a^4/3072), I + A = " << I << " kg m^2, m g h = " << k
      << " N m, a = 5 deg; amplitude after " << p.size() << " periods equals the initial one (no damping)";
  return {
      {"", ax + " period, s", period, T, 0.001 * T, src.str()},
      {"", ax + " last peak / initial amplitude", growth, 1.0, 0.01, src.str()},
  };
}

// ---- free decay, linear damping on: logarithmic decrement -----------------------------------------
// (I + A) phi'' + d phi' + m g h phi = 0: zeta = d / (2 sqrt(k (I + A))), delta = 2 pi zeta / sqrt(1 - zeta^2).
std::vector<Row> logDecrement(const CaseContext& ctx, int axis) {
  HullSpec h;
  h.added_mass = true;
  h.added << 0.89, 1.59, 3.77, 0.0017, 0.0067, 0.0011;
  h.body_forces = true;
  const double d = axis == 0 ? 0.03 : 0.05;  // N m s/rad: a few periods of decay
  h.damping_linear[3 + axis] = ctx.corrupt ? 2.0 * d : d;
  const double a0_deg = 3.0, hcb = 0.03;
  h.centre_of_buoyancy_B = Vec3(0, 0, hcb);
  if (axis == 0)
    h.initial_rpy_deg = Vec3(a0_deg, 0, 0);
  else
    h.initial_rpy_deg = Vec3(0, a0_deg, 0);
  const double I = h.inertia_kgm2[axis] + h.added[3 + axis];
  const double k = h.mass_kg * 9.81 * hcb;
  const double zeta = d / (2.0 * std::sqrt(k * I));
  const double delta = 2.0 * kPi * zeta / std::sqrt(1.0 - zeta * zeta);
  const double Td = 2.0 * kPi / (std::sqrt(k / I) * std::sqrt(1.0 - zeta * zeta));
  h.duration_s = 3.2 * Td;
  const Recording rec = record(hullScene(h, ctx.work_dir));
  const std::vector<double> x = axis == 0 ? rec.roll() : rec.pitch();
  std::vector<double> p = peaks(x);
  p.insert(p.begin(), x.front());  // released at rest: t = 0 is a peak
  const double measured = p.size() >= 3 ? std::log(p[0] / p[2]) / 2.0 : std::nan("");
  std::ostringstream src;
  src << "delta = 2 pi zeta / sqrt(1 - zeta^2), zeta = d / (2 sqrt(m g h (I + A))) = " << zeta << ", d = " << d
      << " N m s/rad (over the first two periods)";
  const std::string ax = axis == 0 ? "roll" : "pitch";
  return {{"", ax + " logarithmic decrement", measured, delta, 0.01 * delta, src.str()}};
}

// ---- buoyancy equilibrium ---------------------------------------------------------------------------
// The hull rests where the centre of buoyancy is straight above the centre of mass: with
// r = (x_b, y_b, h) in body axes and R = Ry(theta) Rx(phi), R^T e_z = r / |r| gives
// tan(phi) = y_b / h and sin(theta) = -x_b / |r|.
std::vector<Row> buoyancyTilt(const CaseContext& ctx) {
  HullSpec h;
  h.added_mass = true;
  h.added << 0.89, 1.59, 3.77, 0.0017, 0.0067, 0.0011;
  h.body_forces = true;
  h.damping_linear << 0, 0, 0, 0.11, 0.14, 0.16;  // the shipped hull's rotational damping
  const Vec3 r(-0.008, 0.012, 0.03);
  h.centre_of_buoyancy_B = ctx.corrupt ? Vec3(r.x(), -r.y(), r.z()) : r;
  h.duration_s = 25.0;
  const Recording rec = record(hullScene(h, ctx.work_dir));
  const double phi = std::atan2(r.y(), r.z()), theta = -std::asin(r.x() / r.norm());
  const std::string src =
      "tan(roll) = y_b / h, sin(pitch) = -x_b / |r| for a centre of buoyancy r = (-8, 12, 30) mm "
      "from the centre of mass (body axes)";
  return {{"", "rest roll, deg", rec.s.back().euler.roll_rad / kDeg, phi / kDeg, 0.05, src},
          {"", "rest pitch, deg", rec.s.back().euler.pitch_rad / kDeg, theta / kDeg, 0.05, src}};
}

// ---- towed hull ---------------------------------------------------------------------------------------
// A force F in the body's x-y plane at heading beta: surge settles where the CFD fit balances
// F cos(beta), sway where the hull's sway damping balances F sin(beta), heave where the heave
// damping balances the fit's lift F_z(u). Each is a quadratic's positive root.
double positiveRoot(double c2, double c1, double c0) {  // c2 x^2 + c1 x - c0 = 0, c0 >= 0
  if (c2 == 0.0) return c0 / c1;
  return (-c1 + std::sqrt(c1 * c1 + 4.0 * c2 * c0)) / (2.0 * c2);
}

std::vector<Row> towed(const CaseContext& ctx, double beta_deg, double yaw_deg) {
  HullSpec h;
  h.gravity_W = Vec3::Zero();
  h.buoyancy = false;
  h.body_forces = true;
  h.added_mass = true;
  h.added << 0.89, 1.59, 3.77, 0.0017, 0.0067, 0.0011;
  h.cfd_x = {0.0, 0.2, 11.2};  // the paper's fit (3-29), (3-30)
  h.cfd_z = {0.0, -0.5, 12.6};
  h.damping_linear << 0, 1.0, 1.0, 0.11, 0.14, 0.16;
  h.damping_quadratic << 0, 12.5, 22.0, 0.0043, 0.0074, 0.0060;
  const double F = 2.0, b = beta_deg * kDeg;
  h.tow_force_B = (ctx.corrupt ? -F : F) * Vec3(std::cos(b), std::sin(b), 0.0);
  h.initial_rpy_deg = Vec3(0, 0, yaw_deg);
  h.duration_s = 12.0;
  const Recording rec = record(hullScene(h, ctx.work_dir));
  const double u = positiveRoot(11.2, 0.2, F * std::cos(b));
  const double v = positiveRoot(12.5, 1.0, F * std::sin(b));
  const double Fz = 12.6 * u * u - 0.5 * u;
  const double w = Fz >= 0 ? positiveRoot(22.0, 1.0, Fz) : -positiveRoot(22.0, 1.0, -Fz);
  const Vec3& vb = rec.s.back().v_B;
  std::ostringstream src;
  src << "11.2 u^2 + 0.2 u = F cos(beta), 12.5 v^2 + v = F sin(beta), 22 w^2 + w = 12.6 u^2 - 0.5 u; F = 2 N, beta = " << beta_deg
      << " deg, initial yaw " << yaw_deg << " deg";
  std::vector<Row> rows{{"", "terminal u, m/s", vb.x(), u, 0.002, src.str()}};
  if (beta_deg != 0.0) rows.push_back({"", "terminal v, m/s", vb.y(), v, 0.002, src.str()});
  rows.push_back({"", "terminal w, m/s", vb.z(), w, 0.002, src.str()});
  return rows;
}

// ---- drift in a uniform current -----------------------------------------------------------------------
// A hull at rest in a current c along world y: the relative sway speed r = c - v obeys
// (m + A_y) r' = -(d1 + d2 r) r, so r(t) = d1 r0 e^{-d1 t / M} / (d1 + d2 r0 (1 - e^{-d1 t / M})).
std::vector<Row> uniformCurrent(const CaseContext& ctx) {
  HullSpec h;
  h.gravity_W = Vec3::Zero();
  h.buoyancy = false;
  h.body_forces = true;
  h.added_mass = true;
  h.added << 0.89, 1.59, 3.77, 0.0017, 0.0067, 0.0011;
  h.damping_linear << 0, 1.0, 1.0, 0.11, 0.14, 0.16;
  h.damping_quadratic << 0, 12.5, 22.0, 0.0043, 0.0074, 0.0060;
  const double c = 0.25;
  h.current_W = Vec3(0, ctx.corrupt ? -c : c, 0);
  h.duration_s = 1.0;
  const Recording rec = record(hullScene(h, ctx.work_dir));
  const double M = h.mass_kg + h.added[1], d1 = 1.0, d2 = 12.5, t = rec.t.back();
  const double e = std::exp(-d1 * t / M);
  const double r = d1 * c * e / (d1 + d2 * c * (1.0 - e));
  const double v = c - r;
  const double v_castor = (rec.s.back().v_B).y();  // yaw stays 0: body and world y coincide
  std::ostringstream src;
  src << "(m + A_y) r' = -(d1 + d2 r) r solved in closed form, r = c - v, c = 0.25 m/s, m + A_y = " << M
      << " kg, d1 = 1 N s/m, d2 = 12.5 N s^2/m^2, t = " << t << " s";
  return {{"", "sway velocity at t = 1 s, m/s", v_castor, v, 0.001, src.str()}};
}

// ---- drift in an oscillating current ------------------------------------------------------------------
// Without damping, a body of mass m and displaced mass rho V in a current accelerating at a_c
// feels the Froude-Krylov and added-mass force (rho V + A) a_c, so (m + A) a = (rho V + A) a_c and,
// from rest in a current that starts at zero, v(t) = (rho V + A) / (m + A) v_c(t).
std::vector<Row> oscillatingCurrent(const CaseContext& ctx) {
  HullSpec h;
  h.gravity_W = Vec3::Zero();
  h.buoyancy = true;  // displaced volume for the Froude-Krylov force; no gravity, so no buoyant force
  h.volume_m3 = 2.5e-3;
  h.body_forces = false;
  h.added_mass = true;
  h.added << 0.89, 1.59, 3.77, 0.0017, 0.0067, 0.0011;
  h.gust_amplitude_W = Vec3(ctx.corrupt ? -0.2 : 0.2, 0, 0);
  h.gust_frequency_hz = 0.5;
  h.duration_s = 4.0;
  const Recording rec = record(hullScene(h, ctx.work_dir));
  std::vector<double> vc, v;
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    vc.push_back(0.2 * std::sin(2.0 * kPi * 0.5 * rec.t[i]));
    v.push_back(rec.s[i].v_B.x());
  }
  const double gain = leastSquaresGain(vc, v);
  const double expected = (1000.0 * h.volume_m3 + h.added[0]) / (h.mass_kg + h.added[0]);
  return {{"", "surge velocity / current velocity", gain, expected, 0.005,
           "(rho V + A_x) / (m + A_x) with rho V = 2.5 kg, m = 3.28 kg, A_x = 0.89 kg; current 0.2 sin(pi t) m/s along x"}};
}

// ---- conservation -------------------------------------------------------------------------------------
struct Invariants {
  double kinetic_J = 0.0;
  Vec3 momentum_W = Vec3::Zero();
  Vec3 angular_momentum_W = Vec3::Zero();  // about the world origin
};

Invariants invariants(reference::ReferenceSimulation& sim) {
  reference::BulletRobot& robot = sim.robot();
  std::vector<reference::LinkState> states;
  robot.linkStates(states);
  Invariants m;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const robot::Inertial& in = robot.model().links[i].inertial;
    const Mat3 R_WL = states[i].R_WP * robot.T_LP(static_cast<int>(i)).linear().transpose();
    const Mat3 I_W = R_WL * in.inertia_com_L * R_WL.transpose();
    const Vec3& v = states[i].v_W;
    const Vec3& w = states[i].omega_W;
    m.kinetic_J += 0.5 * in.mass_kg * v.squaredNorm() + 0.5 * w.dot(I_W * w);
    m.momentum_W += in.mass_kg * v;
    m.angular_momentum_W += I_W * w + states[i].p_WPo.cross(in.mass_kg * v);
  }
  return m;
}

std::vector<Row> conservation(const CaseContext& ctx, bool driven) {
  // The shipped robot (11 links, 10 joints) with every fluid force and gravity off; free joints
  // start with the gait's velocities (no ramp), driven joints follow the gait.
  std::vector<scene::Override> o;
  for (const char* s :
       {"hydro.feet=false", "hydro.body=false", "hydro.buoyancy=false", "hydro.added_mass=false", "hydro.limb_drag=false",
        "hydro.foot_added_mass=false", "hydro.munk_moment=false", "ballast.mass=0", "gait.ramp_cycles=0", "simulation.duration=2",
        "analysis.settle_time=0", "robot.initial_velocity=[0.1, 0.05, -0.02]"})
    o.push_back(scene::parseOverride(s));
  o.push_back(scene::parseOverride(ctx.corrupt ? "simulation.gravity=[0, 0, -0.5]" : "simulation.gravity=[0, 0, 0]"));
  o.push_back(scene::parseOverride(driven ? "drive.enabled=true" : "drive.enabled=false"));
  const scene::Scene sc = scene::loadScene(ctx.source_dir + "/scenes/alternate.toml", o);
  reference::checkStepStability(sc);
  reference::ReferenceSimulation sim(sc);
  const Invariants m0 = invariants(sim);
  for (std::size_t i = 0; i < sc.numSteps(); ++i) sim.step();
  const Invariants m1 = invariants(sim);
  const double p_scale = m0.momentum_W.norm();
  // Angular momentum scale: what the links carry, each about its own centre of mass and in orbit.
  const double L_scale = std::sqrt(2.0 * sc.robot.totalMass_kg() * m0.kinetic_J) * 0.3;  // m |v| times the robot's size
  // Bullet integrates semi-implicitly: the invariants drift at first order in dt (2e-4 to 7e-4
  // here at 1 ms); gravity of 0.5 m/s^2 alone would move the momentum by nine times |P0|.
  std::vector<Row> rows{
      {"", "momentum drift norm(dP) / norm(P0), 2 s", (m1.momentum_W - m0.momentum_W).norm() / p_scale, 0.0, 2e-3,
       "no external force: momentum is constant"},
      {"", "angular momentum drift norm(dL) / (m v 0.3 m), 2 s", (m1.angular_momentum_W - m0.angular_momentum_W).norm() / L_scale,
       0.0, 2e-3, "no external moment: angular momentum about the world origin is constant"},
  };
  if (!driven)
    rows.push_back({"", "kinetic energy drift abs(dE) / E0, 2 s", std::abs(m1.kinetic_J - m0.kinetic_J) / m0.kinetic_J, 0.0, 5e-3,
                    "free joints, no fluid, no gravity: kinetic energy is constant"});
  return rows;
}

}  // namespace

std::vector<Case> closedFormCases() {
  return {
      {"roll_decay", "limbless hull, damping off: roll period and no growth", true,
       [](const CaseContext& c) { return freeDecay(c, 0); }},
      {"pitch_decay", "limbless hull, damping off: pitch period and no growth", true,
       [](const CaseContext& c) { return freeDecay(c, 1); }},
      {"roll_decrement", "limbless hull, linear roll damping: logarithmic decrement", true,
       [](const CaseContext& c) { return logDecrement(c, 0); }},
      {"pitch_decrement", "limbless hull, linear pitch damping: logarithmic decrement", true,
       [](const CaseContext& c) { return logDecrement(c, 1); }},
      {"buoyancy_tilt", "centre of buoyancy off the centre of mass's vertical: rest attitude", true, buoyancyTilt},
      {"tow_0", "towed hull, force ahead: terminal velocity from the CFD fit", true,
       [](const CaseContext& c) { return towed(c, 0.0, 0.0); }},
      {"tow_30", "towed hull, force 30 deg to port, hull yawed 45 deg: terminal velocity", true,
       [](const CaseContext& c) { return towed(c, 30.0, 45.0); }},
      {"tow_60", "towed hull, force 60 deg to port, hull yawed -120 deg: terminal velocity", true,
       [](const CaseContext& c) { return towed(c, 60.0, -120.0); }},
      {"current_uniform", "hull released in a uniform current: sway velocity approach", true, uniformCurrent},
      {"current_oscillating", "undamped hull in an oscillating current: velocity gain", true, oscillatingCurrent},
      {"conservation_free", "no fluid, no gravity, free joints: momentum, angular momentum, energy", true,
       [](const CaseContext& c) { return conservation(c, false); }},
      {"conservation_driven", "no fluid, no gravity, joints driven by the gait: momentum, angular momentum", true,
       [](const CaseContext& c) { return conservation(c, true); }},
  };
}

}  // namespace castor::validation
