// Tests for plugin/src/scene/scene_loader.cpp (keys added since the first release take their
// defaults, and defaultsNote says which; deprecated keys load and change nothing, and
// ignoredKeysNote says which): the first release's scenes, recovered from git
// (tests/corpus/first_release: scenes/{beaver,alternate,synchronous}.toml of commit 3a532d2 with
// its URDF and meshes, byte for byte), load and run through the real castor.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "castor/core/errors.hpp"
#include "castor/scene/scene_loader.hpp"
#include "child_process.hpp"

namespace castor::scene {
namespace {

namespace fs = std::filesystem;
const std::string kFirst = CASTOR_SOURCE_DIR "/tests/corpus/first_release/scenes/";

// The keys the first release's scenes lack, and what they take.
const char* kNote =
    ": keys added since castor's first release took their defaults (docs/scene_keys.md): analysis.paper_scene = false, "
    "robot.initial_velocity = [0, 0, 0], robot.initial_angular_velocity = [0, 0, 0], fluid.kinematic_viscosity = 1e-06, "
    "hydro.limb_drag = false, "
    "hydro.foot_added_mass = true, hydro.foot_added_mass_law = \"whole\", hydro.munk_moment = true, "
    "gait.web_phase_lag_deg = 0, drive.enabled = true";

class FirstRelease : public testing::TestWithParam<std::string> {};

TEST_P(FirstRelease, LoadsWithTheDefaultsOfTheKeysAddedSince) {
  const Scene sc = loadScene(kFirst + GetParam());
  EXPECT_FALSE(sc.limb_drag);  // it gives no limb segments
  EXPECT_TRUE(sc.foot_added_mass);
  EXPECT_TRUE(sc.munk_moment);
  EXPECT_TRUE(sc.drive.enabled);
  EXPECT_EQ(defaultsNote(sc), kFirst + GetParam() + kNote);
  // The scene file, the base it extends, the URDF and its meshes are what it is made of.
  EXPECT_EQ(sc.input_files.front(), kFirst + GetParam());
  EXPECT_GE(sc.input_files.size(), 7u);
}

TEST_P(FirstRelease, RunsThroughCastorSayingOnceWhichDefaultsItTook) {
  const fs::path out = fs::temp_directory_path() / ("first_release_" + GetParam());
  const test::ChildResult r = test::runChild({CASTOR_BINARY, "run", GetParam(), "--out", out.string()}, kFirst, 120.0);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string note = std::string("castor: ") + GetParam() + kNote + "\n";
  const auto at = r.err.find(note);
  EXPECT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(note, at + 1), std::string::npos) << "said twice:\n" << r.err;
  const nlohmann::json s = nlohmann::json::parse(test::readFile((out / "summary.json").string()));
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["theory"]["status"], "completed");
  EXPECT_NEAR(s["simulated_time_s"].get<double>(), 40.0, 1e-9);
  const test::ChildResult check = test::runChild({CASTOR_BINARY, "check", out.string()}, kFirst, 60.0);
  EXPECT_EQ(check.exit_status, 0) << check.out;
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Scenes, FirstRelease, testing::Values("beaver.toml", "alternate.toml", "synchronous.toml"),
                         [](const auto& info) { return info.param.substr(0, info.param.find('.')); });

// The shipped scenes set every key added since: they take none of those defaults, and castor
// says nothing.
TEST(FirstRelease, TheShippedScenesTakeNoneOfThoseDefaults) {
  for (const char* s : {"beaver.toml", "alternate.toml", "synchronous.toml", "phase_offset.toml", "gust.toml",
                        "cross_current.toml", "paper_inertia.toml"})
    EXPECT_EQ(defaultsNote(loadScene(CASTOR_SOURCE_DIR "/scenes/" + std::string(s))), "") << s;
}

// limb_drag.<link>.strips set the strip sum the exact integral replaced: a scene that gives it
// loads with the same segments, castor says once that it is ignored, and it is still range-checked.
TEST(DeprecatedKeys, LimbDragStripsLoadsChangesNothingAndIsNamedOnce) {
  const std::string path = CASTOR_SOURCE_DIR "/scenes/alternate.toml";
  const Scene plain = loadScene(path);
  EXPECT_EQ(ignoredKeysNote(plain), "");
  const Scene with =
      loadScene(path, {parseOverride("limb_drag.left_calf.strips=8"), parseOverride("limb_drag.right_calf.strips=2")});
  ASSERT_EQ(with.limb_drag_segments.size(), plain.limb_drag_segments.size());
  for (std::size_t i = 0; i < plain.limb_drag_segments.size(); ++i) {
    const hydro::LimbSegment &a = plain.limb_drag_segments[i].segment, &b = with.limb_drag_segments[i].segment;
    EXPECT_EQ(a.start_L, b.start_L);
    EXPECT_EQ(a.axis_L, b.axis_L);
    EXPECT_EQ(a.length_m, b.length_m);
    EXPECT_EQ(a.diameter_m, b.diameter_m);
    EXPECT_EQ(a.drag_coefficient, b.drag_coefficient);
  }
  EXPECT_EQ(ignoredKeysNote(with), path +
                                       ": deprecated keys, ignored (docs/scene_keys.md): limb_drag.left_calf.strips, "
                                       "limb_drag.right_calf.strips; the limbs' drag is integrated exactly along each "
                                       "segment (docs/physics.md §4.6)");
  EXPECT_THROW(loadScene(path, {parseOverride("limb_drag.left_calf.strips=0")}), InputError);

  const fs::path out = fs::temp_directory_path() / "deprecated_strips";
  const test::ChildResult r =
      test::runChild({CASTOR_BINARY, "run", "alternate.toml", "--out", out.string(), "--set", "simulation.duration=1.2", "--set",
                      "analysis.settle_time=0.1", "--set", "limb_drag.left_calf.strips=8"},
                     CASTOR_SOURCE_DIR "/scenes", 120.0);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string note = "castor: alternate.toml: deprecated keys, ignored";
  const auto at = r.err.find(note);
  EXPECT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(note, at + 1), std::string::npos) << "said twice:\n" << r.err;
  fs::remove_all(out);
}

}  // namespace
}  // namespace castor::scene
