#include "castor/app/trim.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "castor/analysis/posture_stats.hpp"
#include "castor/core/errors.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/scene/ballast.hpp"
#include "castor/theory/theory_simulation.hpp"

namespace castor::app {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = M_PI / 180.0;
using Vec2 = Eigen::Vector2d;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

template <class Sim>
TrimEvaluation runLevel(const scene::Scene& sc, const scene::Ballast& b, bool reference, const std::atomic<bool>* stop) {
  Sim sim(sc);
  analysis::PostureStats stats(sc.settle_time_s, 1.0 / sc.gait.frequency_hz);
  io::PostureSample last = sim.posture(nullptr);
  stats.add(last);
  const std::size_t steps = sc.numSteps(), every = sc.sampleEvery();
  for (std::size_t i = 0; i < steps; ++i) {
    if (stop && stop->load(std::memory_order_relaxed)) throw TrimFailure("interrupted");
    sim.step();
    if ((i + 1) % every == 0) {
      last = sim.posture(&last);
      stats.add(last);
      const std::string div = sim.divergence();
      if (!div.empty()) {
        std::ostringstream m;
        m << (reference ? "the reference" : "the theory") << " diverged at t = " << sim.time() << " s with a ballast of "
          << b.mass_kg << " kg at x = " << b.position_B.x() << " m: " << div;
        throw TrimFailure(m.str());
      }
    }
  }
  if (stats.wholeCycles() == 0)
    throw InputError(sc.path, "simulation.duration",
                     "leaves no whole gait cycle after analysis.settle_time; trim levels the mean over whole cycles");
  TrimEvaluation e;
  e.ballast = b;
  e.mean_vertical_speed_mps = stats.meanVerticalSpeed();
  e.mean_pitch_rad = stats.meanAngles()[1];
  e.whole_cycles = stats.wholeCycles();
  e.reference = reference;
  return e;
}

// The residual in units of the tolerances, so the two components weigh alike.
Vec2 scaled(const TrimEvaluation& e, double tol_mps, double tol_rad) {
  return Vec2(e.mean_vertical_speed_mps / tol_mps, e.mean_pitch_rad / tol_rad);
}

double roundTo(double v, double q) { return std::round(v / q) * q; }

}  // namespace

TrimEvaluation evaluateLevel(const scene::Scene& base, const scene::Ballast& b, bool reference) {
  scene::Scene sc = base;
  scene::setBallast(sc, b);
  return reference ? runLevel<reference::ReferenceSimulation>(sc, b, true, nullptr)
                   : runLevel<theory::TheorySimulation>(sc, b, false, nullptr);
}

TrimResult trimScene(const scene::Scene& base, const TrimOptions& o) {
  if (const std::string why = theory::theoryUnsupported(base); !why.empty())
    throw InputError(base.path, "", "trim searches with the theory, which cannot model this scene: " + why);
  if (!base.buoyancy)
    throw InputError(base.path, "hydro.buoyancy", "is false: without weight and buoyancy no ballast can trim the robot");
  const double robot_kg = base.robot.totalMass_kg() - base.ballast.mass_kg * (base.ballast.mass_kg > 0.0 ? 1.0 : 0.0);
  const double m_max = o.max_mass_fraction * robot_kg;
  Vec3 lo, hi;
  if (!scene::hullBounds(base.robot, lo, hi)) {
    lo = Vec3::Constant(-std::numeric_limits<double>::infinity());
    hi = -lo;
  }
  const double y = base.ballast.position_B.y(), z = base.ballast.position_B.z();
  const double tol_w = o.theory_tolerance_mps, tol_p = o.theory_tolerance_deg * kDeg;

  TrimResult res;
  auto ballastOf = [&](const Vec2& u) {  // u = (m, m x)
    scene::Ballast b;
    b.mass_kg = u[0];
    b.position_B = Vec3(u[0] != 0.0 ? u[1] / u[0] : 0.0, y, z);
    return b;
  };
  auto evalTheory = [&](const Vec2& u) {
    scene::Scene sc = base;
    const scene::Ballast b = ballastOf(u);
    scene::setBallast(sc, b);
    ++res.simulations;
    return runLevel<theory::TheorySimulation>(sc, b, false, o.stop);
  };
  auto evalReference = [&](const scene::Ballast& b) {
    scene::Scene sc = base;
    scene::setBallast(sc, b);
    ++res.simulations;
    return runLevel<reference::ReferenceSimulation>(sc, b, true, o.stop);
  };
  // Why a step was cut short, for the message if the search ends against a bound.
  std::string bound_hit;
  auto clampToBounds = [&](Vec2 u, const Vec2& want) {
    if (std::abs(want[0]) > m_max) bound_hit = "a ballast of " + fmt("%.3f", want[0]) + " kg";
    u[0] = std::clamp(want[0], -m_max, m_max);
    const double x = u[0] != 0.0 ? want[1] / u[0] : 0.0;
    if (x < lo.x() || x > hi.x()) bound_hit = "a ballast of " + fmt("%.3f", u[0]) + " kg at x = " + fmt("%.3f", x) + " m";
    u[1] = u[0] * std::clamp(x, lo.x(), hi.x());
    return u;
  };

  // Start from the scene's own ballast if it has one, else from a small weight at the centre of
  // mass; the Jacobian's steps are a few grams and a few gram-centimetres.
  // (At m = 0 the moment m x has no effect, so the start is never exactly there.)
  Vec2 u(base.ballast.mass_kg, base.ballast.mass_kg * base.ballast.position_B.x());
  if (std::abs(u[0]) < 0.01) u = Vec2(0.05, 0.0);
  const Vec2 h(0.01, 0.0005);
  TrimEvaluation e = evalTheory(u);
  res.iterations.push_back(e);
  Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
  bool converged = false;
  for (int it = 0; it < o.max_iterations; ++it) {
    if (std::abs(e.mean_vertical_speed_mps) < tol_w && std::abs(e.mean_pitch_rad) < tol_p) {
      converged = true;
      break;
    }
    const Vec2 r(e.mean_vertical_speed_mps, e.mean_pitch_rad);
    for (int k = 0; k < 2; ++k) {
      Vec2 uk = u;
      uk[k] += h[k];
      const TrimEvaluation ek = evalTheory(uk);
      J.col(k) = (Vec2(ek.mean_vertical_speed_mps, ek.mean_pitch_rad) - r) / h[k];
    }
    if (!(std::abs(J.determinant()) > 0.0) || !J.allFinite())
      throw TrimFailure("the mean vertical speed and pitch do not respond to the ballast (singular Jacobian " +
                        fmt("%g", J.determinant()) + "); is the theory's hydrostatics on?");
    const Vec2 step = -J.fullPivLu().solve(r);
    // Damped: halve the step until the scaled residual falls.
    const double r0 = scaled(e, tol_w, tol_p).norm();
    bool improved = false;
    for (double lambda = 1.0; lambda > 1.0 / 64.0; lambda *= 0.5) {
      bound_hit.clear();
      const Vec2 un = clampToBounds(u, u + lambda * step);
      const TrimEvaluation en = evalTheory(un);
      if (scaled(en, tol_w, tol_p).norm() < r0) {
        u = un;
        e = en;
        improved = true;
        break;
      }
    }
    res.iterations.push_back(e);
    if (!improved) {
      std::ostringstream m;
      m << "no ballast levels " << base.path << ": ";
      if (!bound_hit.empty())
        m << "the search ran into the bounds asking for " << bound_hit << ", outside the allowed |m| <= " << fmt("%.3f", m_max)
          << " kg (" << o.max_mass_fraction << " of the robot's " << fmt("%.3f", robot_kg) << " kg) within the hull (x "
          << fmt("%.3f", lo.x()) << " ... " << fmt("%.3f", hi.x()) << " m)";
      else
        m << "the search stalled";
      m << "; best found: " << fmt("%.4f", e.ballast.mass_kg) << " kg at x = " << fmt("%.4f", e.ballast.position_B.x())
        << " m leaves a mean vertical speed of " << fmt("%+.4f", e.mean_vertical_speed_mps) << " m/s and a mean pitch of "
        << fmt("%+.3f", e.mean_pitch_rad / kDeg) << " deg (theory)";
      throw TrimFailure(m.str());
    }
  }
  if (!converged) {
    std::ostringstream m;
    m << "the search did not converge in " << o.max_iterations << " iterations; last: " << fmt("%.4f", e.ballast.mass_kg)
      << " kg at x = " << fmt("%.4f", e.ballast.position_B.x()) << " m, mean vertical speed "
      << fmt("%+.4f", e.mean_vertical_speed_mps) << " m/s, mean pitch " << fmt("%+.3f", e.mean_pitch_rad / kDeg)
      << " deg (theory)";
    throw TrimFailure(m.str());
  }

  // Round as printed, confirm (and if need be correct) in the reference.
  auto rounded = [&](const scene::Ballast& b) {
    scene::Ballast r = b;
    r.mass_kg = roundTo(b.mass_kg, 1e-4);
    r.position_B.x() = roundTo(b.position_B.x(), 1e-5);
    return r;
  };
  res.ballast = rounded(e.ballast);
  res.theory = evalTheory(Vec2(res.ballast.mass_kg, res.ballast.mass_kg * res.ballast.position_B.x()));
  res.reference = evalReference(res.ballast);
  res.iterations.push_back(res.reference);
  const double ref_w = o.reference_tolerance_mps, ref_p = o.reference_tolerance_deg * kDeg;
  // Correct in the reference when it is off by more than a tenth of what it must meet.
  for (int c = 0; c < o.max_reference_corrections; ++c) {
    if (std::abs(res.reference.mean_vertical_speed_mps) < 0.1 * ref_w && std::abs(res.reference.mean_pitch_rad) < 0.1 * ref_p)
      break;
    const Vec2 ur(res.ballast.mass_kg, res.ballast.mass_kg * res.ballast.position_B.x());
    const Vec2 r(res.reference.mean_vertical_speed_mps, res.reference.mean_pitch_rad);
    const Vec2 un = clampToBounds(ur, ur - J.fullPivLu().solve(r));
    res.ballast = rounded(ballastOf(un));
    res.reference = evalReference(res.ballast);
    res.iterations.push_back(res.reference);
    res.theory = evalTheory(Vec2(res.ballast.mass_kg, res.ballast.mass_kg * res.ballast.position_B.x()));
  }
  if (std::abs(res.reference.mean_vertical_speed_mps) > ref_w || std::abs(res.reference.mean_pitch_rad) > ref_p) {
    std::ostringstream m;
    m << "the theory levels " << base.path << " with " << fmt("%.4f", res.ballast.mass_kg)
      << " kg at x = " << fmt("%.5f", res.ballast.position_B.x()) << " m, but the reference does not: mean vertical speed "
      << fmt("%+.4f", res.reference.mean_vertical_speed_mps) << " m/s, mean pitch "
      << fmt("%+.3f", res.reference.mean_pitch_rad / kDeg) << " deg (allowed " << ref_w << " m/s, " << o.reference_tolerance_deg
      << " deg)";
    throw TrimFailure(m.str());
  }
  return res;
}

std::string ballastToml(const TrimResult& r, const std::string& command) {
  std::ostringstream t;
  const TrimEvaluation& e = r.reference;
  t << "# Trim ballast (physics.md 4.7), found by: " << command << "\n"
    << "# Reference after the settle time, over " << e.whole_cycles << " whole gait cycles: mean vertical speed "
    << fmt("%+.5f", e.mean_vertical_speed_mps) << " m/s, mean pitch " << fmt("%+.4f", e.mean_pitch_rad / kDeg) << " deg.\n"
    << "[ballast]\n"
    << "mass = " << fmt("%.4f", r.ballast.mass_kg)
    << (r.ballast.mass_kg < 0 ? "               # kg; negative: a float of this net buoyancy\n"
                              : "                # kg (a weight)\n")
    << "position = [" << fmt("%.5f", r.ballast.position_B.x()) << ", " << fmt("%.5f", r.ballast.position_B.y()) << ", "
    << fmt("%.5f", r.ballast.position_B.z()) << "]   # m, body frame\n";
  return t.str();
}

std::string trimmedSceneText(const std::string& input_path, const std::string& out_path,
                             const std::vector<scene::Override>& overrides, const TrimResult& r, const std::string& command) {
  fs::path dir = fs::absolute(out_path).parent_path();
  const std::string rel = fs::absolute(input_path).lexically_normal().lexically_relative(dir.lexically_normal()).generic_string();
  std::ostringstream t;
  t << "# " << fs::path(input_path).filename().string() << ", trimmed for level swimming.\n"
    << "extends = \"" << rel << "\"\n";
  for (const auto& o : overrides) {
    if (o.key.rfind("ballast.", 0) == 0) continue;  // replaced by the trim's own
    // parseOverride takes a bare word that is not TOML as a string: quote it here.
    const bool bare = !o.value.empty() && o.value != "true" && o.value != "false" && o.value != "inf" && o.value != "nan" &&
                      std::all_of(o.value.begin(), o.value.end(),
                                  [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; });
    t << o.key << " = " << (bare ? "\"" + o.value + "\"" : o.value) << "\n";
  }
  t << "\n" << ballastToml(r, command);
  return t.str();
}

}  // namespace castor::app
