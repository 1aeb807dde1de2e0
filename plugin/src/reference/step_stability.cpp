#include "castor/reference/step_stability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/dynamics/newton_euler.hpp"
#include "castor/hydro/added_mass.hpp"
#include "castor/reference/web_counter_inertia.hpp"
#include "castor/robot/kinematics.hpp"
#include "castor/scene/water_loads.hpp"

namespace castor::reference {

double pdStepRatio(double lambda, double omega_h, double zeta) {
  // In (x, h x'): trace 2 - a - b, determinant 1 - b, a = lambda (w h)^2, b = 2 lambda zeta w h.
  // Jury: |1 - b| < 1 and a + 2 b < 4; the second is the binding one for b > 0 (a > 0).
  return lambda * omega_h * (omega_h + 4.0 * zeta) / 4.0;
}

double dampingStepRatio(double c, double h, double lagged_mass, double mass) {
  // In (v, h a_prev): a = -(k v + r h a_prev) / h with k = c h / m, r = M_lag / m:
  // characteristic polynomial z^2 - (1 - k - r) z - r; Jury: r < 1 and k < 2 (1 - r).
  return std::max(lagged_mass / mass, (c * h + 2.0 * lagged_mass) / (2.0 * mass));
}

double dampingStepLimit_s(double c, double lagged_mass, double mass) {
  if (!(lagged_mass < mass)) return 0.0;
  return c > 0.0 ? (2.0 * mass - 2.0 * lagged_mass) / c : std::numeric_limits<double>::infinity();
}

double cfdSurgeSlope(const hydro::CfdFit& cfd, double speed) {
  // The CFD fit's surge force -(c0 + c1 |u| + c2 u^2) sign(u) has slope c1 + 2 c2 |u|.
  return std::max({0.0, cfd.x[1], cfd.x[1] + 2.0 * cfd.x[2] * speed});
}

double hullDampingSlope(const hydro::HullDamping& damping, const hydro::CfdFit& cfd, int axis, double speed) {
  return damping.linear[axis] + 2.0 * damping.quadratic[axis] * speed + (axis == 0 ? cfdSurgeSlope(cfd, speed) : 0.0);
}

Vec3 webCounterInertia_L(const scene::Scene& sc) {
  if (!sc.foot_added_mass) return Vec3::Zero();
  return webCounterInertia_L(sc.robot, sc.makeGait(), scene::waterLoads(sc).webs, sc.density_kgm3);
}

double driveGainRatio(const scene::Scene& sc) {
  robot::RobotModel model = sc.robot;
  model.links[0].inertial.inertia_com_L += Mat3(webCounterInertia_L(sc).asDiagonal());
  const auto n = static_cast<Eigen::Index>(model.numJoints());
  if (n == 0) return 0.0;
  if (sc.added_mass) {
    const hydro::AddedMassSplit split = hydro::splitAddedMass(sc.body.added_mass);
    model.links[0].inertial.mass_kg += split.folded_mass_kg;
    model.links[0].inertial.inertia_com_L += Mat3(split.folded_inertia_kgm2.asDiagonal());
  }
  dynamics::NewtonEuler rnea(model);
  const std::vector<Wrench> no_load(model.links.size());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);

  // Joint-space inertia M_qq(q) column by column: torques for a unit joint acceleration, at rest,
  // without gravity; M_qb likewise for unit base accelerations (root origin, root axes).
  auto jointInertia = [&](const Eigen::VectorXd& q) {
    Eigen::MatrixXd M(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      Eigen::VectorXd e = zero;
      e[j] = 1.0;
      rnea.inverseDynamics(dynamics::BaseMotion{}, q, zero, e, no_load, Vec3::Zero());
      M.col(j) = rnea.torques();
    }
    return M;
  };
  auto effectiveInertia = [&](const Eigen::VectorXd& q, const Eigen::MatrixXd& Mqq) -> Eigen::MatrixXd {
    if (sc.fixed_base) return Mqq;
    Eigen::MatrixXd Mqb(n, 6);
    for (int k = 0; k < 6; ++k) {
      dynamics::BaseMotion base;
      (k < 3 ? base.a_W[k] : base.alpha_W[k - 3]) = 1.0;
      rnea.inverseDynamics(base, q, zero, zero, no_load, Vec3::Zero());
      Mqb.col(k) = rnea.torques();
    }
    const Mat6 Mbb = robot::compositeRigidBodyMatrix(model, q, Vec3::Zero());
    return Mqq - Mqb * Mbb.ldlt().solve(Mqb.transpose());
  };

  const gait::Gait gait = sc.makeGait();
  Eigen::VectorXd q0(n);
  for (Eigen::Index j = 0; j < n; ++j) q0[j] = gait.motion(static_cast<std::size_t>(j)).offset_rad;
  const Eigen::MatrixXd D = jointInertia(q0).diagonal().asDiagonal();  // the PD gains' scale

  // Postures over one full-amplitude cycle (after the ramp); a held gait has only its offsets.
  const int samples = sc.gait.type == gait::GaitType::none ? 1 : 16;
  const double period_s = 1.0 / sc.gait.frequency_hz, t0_s = (sc.gait.ramp_cycles + 1.0) * period_s;
  double lambda = 0.0;
  for (int s = 0; s < samples; ++s) {
    Eigen::VectorXd q = q0;
    if (samples > 1)
      for (Eigen::Index j = 0; j < n; ++j) q[j] = gait.joint(static_cast<std::size_t>(j), t0_s + s * period_s / samples).q_rad;
    const Eigen::MatrixXd Mqq = jointInertia(q);
    const Eigen::MatrixXd H = effectiveInertia(q, Mqq);
    const Eigen::MatrixXd G = sc.drive.feedforward ? Mqq : D;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (G + G.transpose()), 0.5 * (H + H.transpose()));
    if (eig.info() == Eigen::Success) lambda = std::max(lambda, eig.eigenvalues().maxCoeff());
  }
  return lambda;
}

namespace {

// The drive's stability ratio is computed at sampled postures, without the velocity terms and
// the fluid's loads: keep a factor-two margin on the loop gain. Measured on the beaver
// (alternate gait, dt = 1 ms): the computed limit w dt = 0.62 (feed-forward) and 0.072 (PD
// alone) against observed divergence between 0.57 and 0.63, and between 0.069 and 0.075.
constexpr double kMaxDriveRatio = 0.5;

// Derived quantities (limits, ratios), to three significant digits.
std::string derivedText(double v) { return numberText(v, 3); }

// The error the scene loader would give for `key`, where the scene wrote it.
[[noreturn]] void failAt(const scene::Scene& sc, const std::string& key, const std::string& what) {
  const scene::KeyOrigin o = sc.origin(key);
  throw InputError(o.file, o.where, what);
}

// The drive's PD: the largest w dt with lambda (w dt)(w dt + 4 zeta) / 4 <= kMaxDriveRatio, or
// infinity for a robot without joints or without a drive.
double driveStepLimit_wh(double lambda, double z) {
  if (!(lambda > 0.0)) return std::numeric_limits<double>::infinity();
  return -2.0 * z + std::sqrt(4.0 * z * z + 4.0 * kMaxDriveRatio / lambda);
}

std::string driveName(const scene::Scene& sc) {
  return "the joint drive (drive.bandwidth_hz = " + numberText(sc.drive.bandwidth_hz) +
         ", damping_ratio = " + numberText(sc.drive.damping_ratio) +
         ", feedforward = " + (sc.drive.feedforward ? "true" : "false") + ")";
}

// The joint drive's PD (pdStepRatio) with a margin on the loop gain.
void checkDriveStep(const scene::Scene& sc, double lambda) {
  const double h = sc.dt_s;
  const double w = 2.0 * M_PI * sc.drive.bandwidth_hz, z = sc.drive.damping_ratio;
  const double ratio = pdStepRatio(lambda, w * h, z);
  if (ratio > kMaxDriveRatio) {
    const double wh_max = driveStepLimit_wh(lambda, z);
    failAt(sc, "simulation.dt",
           "is " + numberText(h) + " s, too large for " + driveName(sc) + ": its PD, stepped explicitly, acts " +
               derivedText(lambda) +
               " times stiffer on this robot than its gains assume and is stable for lambda (w dt)(w dt + 4 zeta) < 4; "
               "expected at most half that, dt <= " +
               derivedText(wh_max / w) + " s, or drive.bandwidth_hz <= " + derivedText(wh_max / (2.0 * M_PI * h)) +
               (sc.drive.feedforward ? "" : ", or drive.feedforward = true"));
  }
}

// One axis of the hull's explicit loads (dampingStepRatio): its damping c, linearised at the
// speeds up to [limits], its lagged added mass and the inertia they act on.
struct HullAxis {
  double lin = 0.0, quad = 0.0, cfd = 0.0;  // the parts of c
  double c = 0.0, lag = 0.0, mass = 0.0;
  double V = 0.0, W = 0.0, current = 0.0;  // the speeds it is linearised at, and the current's share
  double maxStep_s() const { return dampingStepLimit_s(c, lag, mass); }
};

const char* const kAxis[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

HullAxis hullAxis(const scene::Scene& sc, int i) {
  // The body as the least inertia the hull's loads can act on: its own link, with the folded
  // added mass (the legs, free or driven, only add to it).
  const robot::Inertial& body = sc.robot.links[0].inertial;
  const hydro::AddedMassSplit split = sc.added_mass ? hydro::splitAddedMass(sc.body.added_mass) : hydro::AddedMassSplit{};
  const double m = body.mass_kg + split.folded_mass_kg;
  const Mat3 I_inv = (body.inertia_com_L + Mat3(split.folded_inertia_kgm2.asDiagonal())).inverse();
  HullAxis a;
  // Speeds through the water up to the divergence limits (the run may legitimately reach them).
  a.current = sc.current.mean_W.norm() + sc.current.amplitude_W.norm() + sc.current.pulse_W.norm();
  a.V = sc.limits.max_speed_mps + a.current;
  a.W = sc.limits.max_angular_speed_radps;
  const bool rot = i >= 3;
  const double speed = rot ? a.W : a.V;
  a.mass = rot ? 1.0 / I_inv(i - 3, i - 3) : m;
  a.lin = sc.body_forces ? sc.body.damping.linear[i] : 0.0;
  a.quad = sc.body_forces ? 2.0 * sc.body.damping.quadratic[i] * speed : 0.0;
  a.cfd = (sc.body_forces && i == 0) ? cfdSurgeSlope(sc.body.cfd, speed) : 0.0;
  a.lag = rot ? 0.0 : split.residual_mass_kg[i];
  a.c = a.lin + a.quad + a.cfd;
  return a;
}

// Each axis of the hull's damping (with the CFD fit's surge drag) and lagged added mass
// (dampingStepRatio).
void checkHullStep(const scene::Scene& sc) {
  const double h = sc.dt_s;
  for (int i = 0; i < 6; ++i) {
    const HullAxis a = hullAxis(sc, i);
    const bool rot = i >= 3;
    const double W = a.W, current = a.current, mass = a.mass, lin = a.lin, quad = a.quad, cfd = a.cfd, lag = a.lag, c = a.c;
    if (dampingStepRatio(c, h, lag, mass) < 1.0) continue;
    const std::string unit = rot ? " kg m^2" : " kg", speed_name = rot ? "limits.max_angular_speed" : "limits.max_speed";
    const std::string who = std::string(kAxis[i]) + " (item " + std::to_string(i + 1) + ")";
    if (lag >= mass)
      failAt(sc, "body.added_mass",
             who + ": the part above the folded isotropic added mass, " + derivedText(lag) +
                 " kg, is applied from the last step's acceleration and exceeds the body's own " + derivedText(mass) +
                 " kg (with the folded part): each step amplifies the last; expected less than " + derivedText(mass) + " kg");
    const std::string key = cfd > std::max(lin, quad) ? "cfd_fit_x" : quad > lin ? "damping_quadratic" : "damping_linear";
    std::string what = who + ": the hull's damping, applied explicitly each step" +
                       (quad > 0.0 || cfd > 0.0 ? ", linearised at " + speed_name + " = " +
                                                      numberText(rot ? W : sc.limits.max_speed_mps) + (rot ? " rad/s" : " m/s")
                                                : std::string()) +
                       ", is " + derivedText(c) + (rot ? " N m s" : " N s/m") + " on the body's " + derivedText(mass) + unit +
                       (lag > 0.0 ? " with " + derivedText(lag) + " kg of lagged added mass" : std::string()) +
                       "; explicit damping is stable for c dt + 2 M_lag < 2 m; expected simulation.dt < " +
                       derivedText((2.0 * mass - 2.0 * lag) / c) + " s";
    if (quad > 0.0 && key != "damping_linear") {
      const double v_max = ((2.0 * mass - 2.0 * lag) / h - lin - (i == 0 ? std::max(0.0, sc.body.cfd.x[1]) : 0.0)) /
                           (2.0 * (sc.body.damping.quadratic[i] + (i == 0 ? std::max(0.0, sc.body.cfd.x[2]) : 0.0)));
      if (v_max > current && !rot) what += " or " + speed_name + " < " + derivedText(v_max - current) + " m/s";
      if (v_max > 0.0 && rot) what += " or " + speed_name + " < " + derivedText(v_max) + " rad/s";
    }
    failAt(sc, "body." + key, what);
  }
}

}  // namespace

void checkStepStability(const scene::Scene& sc) {
  checkDriveStep(sc, driveGainRatio(sc));
  checkHullStep(sc);
}

StepLimit stepLimit(const scene::Scene& sc) {
  StepLimit limit;
  const double lambda = driveGainRatio(sc);
  const double w = 2.0 * M_PI * sc.drive.bandwidth_hz;
  const double drive_s = driveStepLimit_wh(lambda, sc.drive.damping_ratio) / w;
  if (drive_s < limit.max_step_s) {
    limit.max_step_s = drive_s;
    limit.binding = "the joint drive's PD (drive.bandwidth_hz = " + numberText(sc.drive.bandwidth_hz) +
                    ", damping_ratio = " + numberText(sc.drive.damping_ratio) +
                    ", feedforward = " + (sc.drive.feedforward ? "true" : "false") + ", stepped explicitly)";
  }
  for (int i = 0; i < 6; ++i) {
    const HullAxis a = hullAxis(sc, i);
    const double hull_s = a.maxStep_s();
    if (hull_s < limit.max_step_s) {
      limit.max_step_s = hull_s;
      limit.binding =
          std::string("the hull's ") + kAxis[i] + " damping" + (a.lag > 0.0 ? " and lagged added mass" : "") +
          " (body.damping_*, cfd_fit_x, body.added_mass at limits.max_speed = " + numberText(sc.limits.max_speed_mps) +
          " m/s and limits.max_angular_speed = " + numberText(sc.limits.max_angular_speed_radps) + " rad/s, applied explicitly)";
    }
  }
  return limit;
}

}  // namespace castor::reference
