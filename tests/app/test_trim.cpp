// Tests plugin/src/app/trim.cpp: trim levels both shipped gaits (shortened runs) as the reference
// confirms, the keys it prints give the same robot through the scene, and a robot no allowed
// ballast can level is reported as such.
#include "castor/app/trim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "castor/core/errors.hpp"
#include "castor/scene/scene_loader.hpp"

using namespace castor;
namespace fs = std::filesystem;

namespace {

const std::string kScenes = std::string(CASTOR_SOURCE_DIR) + "/scenes/";

// 5 whole cycles after a 4 s settle: enough for the means, quick under the sanitizers.
std::vector<scene::Override> shortRun() { return {{"simulation.duration", "10.0"}, {"analysis.settle_time", "4.0"}}; }

void expectLevels(const std::string& name) {
  const scene::Scene sc = scene::loadScene(kScenes + name, shortRun());
  const app::TrimResult r = app::trimScene(sc, {});
  SCOPED_TRACE(name);
  EXPECT_LE(std::abs(r.reference.mean_vertical_speed_mps), 0.01);
  EXPECT_LE(std::abs(r.reference.mean_pitch_rad), 1.0 * M_PI / 180.0);
  EXPECT_TRUE(r.reference.reference);
  EXPECT_EQ(r.reference.whole_cycles, 5u);  // from the first sample after t = 4 s to the last cycle's end
  EXPECT_LE(std::abs(r.ballast.mass_kg), 0.25 * (sc.robot.totalMass_kg() - std::max(0.0, sc.ballast.mass_kg)));
  EXPECT_GE(r.iterations.size(), 2u);
  // The theory at the result agrees with the reference (they model the same robot) to well within
  // what trim must meet (measured: 0.002-0.003 m/s and 0.03 deg apart).
  EXPECT_NEAR(r.theory.mean_pitch_rad, r.reference.mean_pitch_rad, 0.1 * M_PI / 180.0);
  EXPECT_NEAR(r.theory.mean_vertical_speed_mps, r.reference.mean_vertical_speed_mps, 0.005);
  // The scene it writes extends the input and carries the ballast, and the reference run from that
  // scene reproduces the residual trim reported.
  const fs::path out = fs::temp_directory_path() / ("trim_" + std::to_string(::getpid()) + "_" + name);
  {
    std::ofstream f(out);
    f << app::trimmedSceneText(kScenes + name, out.string(), shortRun(), r, "castor trim " + name);
  }
  const scene::Scene written = scene::loadScene(out.string());
  fs::remove(out);
  EXPECT_DOUBLE_EQ(written.ballast.mass_kg, r.ballast.mass_kg);
  EXPECT_TRUE(written.ballast.position_B.isApprox(r.ballast.position_B));
  EXPECT_DOUBLE_EQ(written.duration_s, 10.0);
  const app::TrimEvaluation again = app::evaluateLevel(written, written.ballast, true);
  // To round-off: the written position is the decimal the scene file holds (isApprox above), and
  // a last-digit change in it moves the 10 s run's means by about 1e-17 (measured).
  EXPECT_NEAR(again.mean_vertical_speed_mps, r.reference.mean_vertical_speed_mps, 1e-12);
  EXPECT_NEAR(again.mean_pitch_rad, r.reference.mean_pitch_rad, 1e-12);
}

}  // namespace

// The alternate gait on the paper's hull: on castor's own (alternate.toml) the level the search asks
// for puts the weight 1 mm past the hull's nose, which SaysWhyWhen... below covers.
TEST(Trim, LevelsTheAlternateGait) { expectLevels("paper_body.toml"); }

TEST(Trim, LevelsTheSynchronousGait) { expectLevels("synchronous.toml"); }

TEST(Trim, SaysWhyWhenNoAllowedBallastLevelsTheRobot) {
  // In brine of 1400 kg/m^3 the robot has 1.7 kg of net buoyancy: more than the allowed quarter
  // of its 4.2 kg.
  std::vector<scene::Override> o = shortRun();
  o.push_back({"fluid.density", "1400"});
  const scene::Scene sc = scene::loadScene(kScenes + "alternate.toml", o);
  try {
    app::trimScene(sc, {});
    FAIL() << "expected a TrimFailure";
  } catch (const app::TrimFailure& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no ballast levels"), std::string::npos) << m;
    EXPECT_NE(m.find("outside the allowed |m| <= 1.050 kg"), std::string::npos) << m;
    EXPECT_NE(m.find("mean vertical speed of +"), std::string::npos) << m;  // still rising
  }
}

TEST(Trim, WithoutBuoyancyTheSceneIsAnInputError) {
  std::vector<scene::Override> o = shortRun();
  o.push_back({"hydro.buoyancy", "false"});
  EXPECT_THROW(app::trimScene(scene::loadScene(kScenes + "alternate.toml", o), {}), InputError);
}

TEST(Trim, AnIterationLimitReachedIsAFailureThatSaysWhereItStopped) {
  app::TrimOptions t;
  t.max_iterations = 0;
  try {
    app::trimScene(scene::loadScene(kScenes + "alternate.toml", shortRun()), t);
    FAIL() << "expected a TrimFailure";
  } catch (const app::TrimFailure& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge in 0 iterations; last: "), std::string::npos) << e.what();
  }
}
