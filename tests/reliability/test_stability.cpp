// Tests: plugin/src/reference/step_stability.cpp, the time-step criteria castor enforces before a run.
// Each closed form is checked against the spectral radius of the step's own update matrix, and
// the drive and hull criteria against the Bullet reference simulator itself: a step inside the
// criterion stays bounded, one outside it diverges.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "castor/core/errors.hpp"
#include "castor/reference/web_counter_inertia.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene_loader.hpp"

namespace {

using castor::reference::checkStepStability;
using castor::reference::dampingStepRatio;
using castor::reference::driveGainRatio;
using castor::reference::pdStepRatio;

double spectralRadius(const Eigen::Matrix2d& A) { return A.eigenvalues().cwiseAbs().maxCoeff(); }

// One semi-implicit Euler step of x'' = -lambda (w^2 x + 2 zeta w x'), as a matrix on (x, v):
// v+ = v + h a(x, v), x+ = x + h v+.
Eigen::Matrix2d pdStep(double lambda, double w, double zeta, double h) {
  const double kx = lambda * w * w, kv = 2.0 * lambda * zeta * w;
  Eigen::Matrix2d A;
  A << 1.0 - h * h * kx, h * (1.0 - h * kv),  // x+
      -h * kx, 1.0 - h * kv;                  // v+
  return A;
}

// One step of m a_n = -c v_n - M a_{n-1}, v_{n+1} = v_n + h a_n, as a matrix on (v, a_prev).
Eigen::Matrix2d dampedStep(double c, double h, double M, double m) {
  const double av = -c / m, aa = -M / m;  // a_n = av v_n + aa a_{n-1}
  Eigen::Matrix2d A;
  A << 1.0 + h * av, h * aa,  // v+
      av, aa;                 // a_n becomes a_prev
  return A;
}

TEST(PdStepRatio, IsOneExactlyWhereTheStepStopsBeingStable) {
  for (const double lambda : {1.0, 1.37, 13.7})
    for (const double zeta : {0.3, 1.0, 2.2}) {
      const double w = 2.0 * M_PI * 23.0;
      // h where the closed form says 1: lambda (w h)(w h + 4 zeta) = 4.
      const double wh = -2.0 * zeta + std::sqrt(4.0 * zeta * zeta + 4.0 / lambda);
      const double h = wh / w;
      EXPECT_NEAR(pdStepRatio(lambda, wh, zeta), 1.0, 1e-12);
      EXPECT_LT(spectralRadius(pdStep(lambda, w, zeta, 0.98 * h)), 1.0) << lambda << " " << zeta;
      EXPECT_GT(spectralRadius(pdStep(lambda, w, zeta, 1.02 * h)), 1.0) << lambda << " " << zeta;
      EXPECT_LT(pdStepRatio(lambda, 0.98 * wh, zeta), 1.0);
      EXPECT_GT(pdStepRatio(lambda, 1.02 * wh, zeta), 1.0);
    }
}

TEST(DampingStepRatio, IsOneExactlyWhereTheStepStopsBeingStable) {
  const double m = 4.17, h = 1.3e-3;
  for (const double M : {0.0, 0.7, 2.88, 3.9}) {
    const double c_edge = (2.0 * m - 2.0 * M) / h;  // closed form: c h + 2 M = 2 m
    EXPECT_NEAR(dampingStepRatio(c_edge, h, M, m), 1.0, 1e-12);
    EXPECT_LT(spectralRadius(dampedStep(0.98 * c_edge, h, M, m)), 1.0) << M;
    EXPECT_GT(spectralRadius(dampedStep(1.02 * c_edge, h, M, m)), 1.0) << M;
  }
  // A lagged mass above the body's is unstable with no damping at all.
  EXPECT_GT(dampingStepRatio(0.0, h, 1.02 * m, m), 1.0);
  EXPECT_GT(spectralRadius(dampedStep(1e-9, h, 1.02 * m, m)), 1.0);
  EXPECT_LT(spectralRadius(dampedStep(1e-9, h, 0.98 * m, m)), 1.0);
}

castor::scene::Scene beaver(const std::vector<castor::scene::Override>& overrides) {
  return castor::scene::loadScene(CASTOR_SOURCE_DIR "/scenes/alternate.toml", overrides);
}

// The scene loads (its keys are valid); the reference refuses its step, naming the key where the
// scene loader names it: the --set override, or the file and line.
TEST(CheckStepStability, NamesTheKeyWhereTheSceneWroteIt) {
  EXPECT_NO_THROW(checkStepStability(beaver({})));
  const castor::scene::Scene fast = beaver({{"simulation.dt", "0.01"}});
  try {
    checkStepStability(fast);
    FAIL() << "dt = 0.01 s passed";
  } catch (const castor::InputError& e) {
    EXPECT_EQ(e.file(), "--set simulation.dt=0.01");
    EXPECT_EQ(e.where(), "simulation.dt");
    EXPECT_NE(std::string(e.what()).find("too large for the joint drive"), std::string::npos) << e.what();
  }
  castor::scene::Scene sway = beaver({});
  sway.body.damping.linear[1] = 1e6;
  try {
    checkStepStability(sway);
    FAIL() << "sway damping of 1e6 N s/m passed";
  } catch (const castor::InputError& e) {
    // alternate.toml extends beaver.toml, whose hull coefficients file writes the damping
    EXPECT_NE(e.file().find("hull_coefficients.toml"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().rfind("body.damping_linear (line ", 0), 0u) << e.what();
  }
  // A scene built in code has no origins: the scene's path and the bare key.
  castor::scene::Scene built = fast;
  built.key_origins.clear();
  try {
    checkStepStability(built);
    FAIL();
  } catch (const castor::InputError& e) {
    EXPECT_EQ(e.file(), built.path);
    EXPECT_EQ(e.where(), "simulation.dt");
  }
}

// The scene's web counter-inertia is the hydro one for its feet; zero with the webs' added mass off.
TEST(WebCounterInertiaOfAScene, IsTheHydroOneForItsFeet) {
  const castor::scene::Scene sc = beaver({});
  std::vector<castor::reference::WebSpec> webs;
  for (const castor::scene::FootSpec& f : sc.feet)
    webs.push_back({f.link, f.geometry, f.coefficients, {f.leg, f.area_contracted_m2, f.area_extended_m2}});
  EXPECT_TRUE(castor::reference::webCounterInertia_L(sc.robot, sc.makeGait(), webs, sc.density_kgm3)
                  .isApprox(castor::reference::webCounterInertia_L(sc), 1e-15));
  EXPECT_TRUE(castor::reference::webCounterInertia_L(beaver({{"hydro.foot_added_mass", "false"}})).isZero(0.0));
}

TEST(DriveGainRatio, IsOneOnAFixedBaseWithFeedForward) {
  // Computed torque on a fixed base cancels the joint-space inertia exactly.
  EXPECT_NEAR(driveGainRatio(beaver({{"robot.fixed_base", "true"}})), 1.0, 1e-9);
}

TEST(DriveGainRatio, ExceedsOneOnAFloatingBaseAndMoreWithoutFeedForward) {
  // A free base yields to the legs: the effective inertia is smaller than M_qq, never larger.
  const double ff = driveGainRatio(beaver({}));
  EXPECT_GT(ff, 1.0);
  // The diagonal gains ignore the coupling between joints of a leg.
  EXPECT_GT(driveGainRatio(beaver({{"drive.feedforward", "false"}, {"simulation.dt", "0.0001"}})), ff);
}

// Runs the reference simulator on a scene (the loader's checks already passed) and says whether
// it stayed within its limits.
bool staysBounded(castor::scene::Scene sc, double duration_s) {
  sc.duration_s = duration_s;
  castor::reference::ReferenceSimulation sim(sc);
  for (std::size_t i = 0; i < sc.numSteps(); ++i) {
    sim.step();
    if (!sim.divergence().empty()) return false;
  }
  return true;
}

// The drive criterion against Bullet: the bandwidth where pdStepRatio = r, for r = 0.8 (inside,
// bounded) and r = 1.25 (outside, diverges), with and without feed-forward.
class DriveAgainstBullet : public testing::TestWithParam<bool> {};

TEST_P(DriveAgainstBullet, BoundedInsideTheCriterionDivergesOutside) {
  const bool feedforward = GetParam();
  // Held joints (gravity and buoyancy excite them) for the PD alone, the gait with feed-forward.
  castor::scene::Scene sc = beaver({{"drive.feedforward", feedforward ? "true" : "false"},
                                    {"gait.type", feedforward ? "alternate" : "none"},
                                    {"simulation.dt", "0.0001"}});
  sc.dt_s = 1e-3;  // past the check's margin on purpose
  const double lambda = driveGainRatio(sc), z = sc.drive.damping_ratio;
  for (const double r : {0.8, 1.25}) {
    const double wh = -2.0 * z + std::sqrt(4.0 * z * z + 4.0 * r / lambda);
    sc.drive.bandwidth_hz = wh / (2.0 * M_PI * sc.dt_s);
    EXPECT_NEAR(pdStepRatio(lambda, wh, z), r, 1e-12);
    EXPECT_EQ(staysBounded(sc, 2.0), r < 1.0) << "ratio " << r << ", bandwidth " << sc.drive.bandwidth_hz << " Hz";
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, DriveAgainstBullet, testing::Bool(),
                         [](const testing::TestParamInfo<bool>& i) { return std::string(i.param ? "FeedForward" : "PdOnly"); });

// The hull criterion against Bullet, on the body's sway damping and heave added mass: the
// criterion uses the body link alone, a lower bound on what the hull's loads move, so it is on
// the safe side; it must not be loose by more than the legs' share of the mass.
TEST(HullAgainstBullet, SwayDampingBoundedInsideDivergesOutside) {
  castor::scene::Scene sc = beaver({});
  const double m = sc.robot.links[0].inertial.mass_kg + sc.body.added_mass.head<3>().minCoeff();
  const double M = sc.body.added_mass[1] - sc.body.added_mass.head<3>().minCoeff();
  for (const double r : {0.8, 1.25}) {
    // c dt + 2 M = 2 m r, with the linear term carrying c.
    sc.body.damping.linear[1] = (2.0 * m * r - 2.0 * M) / sc.dt_s;
    sc.body.damping.quadratic[1] = 0.0;
    EXPECT_NEAR(dampingStepRatio(sc.body.damping.linear[1], sc.dt_s, M, m), r, 1e-12);
    EXPECT_EQ(staysBounded(sc, 2.0), r < 1.0) << "ratio " << r;
  }
}

TEST(HullAgainstBullet, HeaveAddedMassBoundedInsideDivergesOutside) {
  castor::scene::Scene sc = beaver({});
  const double folded = sc.body.added_mass.head<3>().minCoeff();
  const double m = sc.robot.links[0].inertial.mass_kg + folded;
  for (const double r : {0.8, 1.25}) {
    sc.body.added_mass[2] = folded + r * m;  // lagged part M = r m
    EXPECT_NEAR(dampingStepRatio(0.0, sc.dt_s, r * m, m), r, 1e-12);
    EXPECT_EQ(staysBounded(sc, 2.0), r < 1.0) << "ratio " << r;
  }
}

}  // namespace
