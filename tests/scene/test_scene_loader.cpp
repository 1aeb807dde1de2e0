// Tests plugin/src/scene/scene_loader.cpp: the shipped scenes, overrides and validation.
#include "castor/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "castor/core/errors.hpp"

using namespace castor;
using namespace castor::scene;

namespace {

const std::string kScenes = std::string(CASTOR_SOURCE_DIR) + "/scenes/";

std::string errorOf(const std::vector<Override>& o, const std::string& file = "alternate.toml") {
  try {
    loadScene(kScenes + file, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneLoader, ShippedScenesLoad) {
  const Scene alt = loadScene(kScenes + "alternate.toml");
  const Scene syn = loadScene(kScenes + "synchronous.toml");
  EXPECT_EQ(alt.gait.type, gait::GaitType::alternate);
  EXPECT_EQ(syn.gait.type, gait::GaitType::synchronous);
  EXPECT_DOUBLE_EQ(alt.duration_s, 40.0);
  EXPECT_EQ(alt.feet.size(), 2u);
  EXPECT_EQ(alt.link_buoyancy.size(), alt.robot.links.size());
  // Neutral buoyancy without the trim ballast: the meshes displace the robot's mass of water
  // (physics.md 4.3); the scene's [ballast] weight comes on top (4.7).
  double volume = 0.0;
  for (const auto& b : alt.link_buoyancy) volume += b.volume_m3;
  EXPECT_GT(alt.ballast.mass_kg, 0.0);
  EXPECT_NEAR(volume * alt.density_kgm3, alt.robot.totalMass_kg() - alt.ballast.mass_kg, 1e-3);
  // The centre of buoyancy of the hull is above the body's centre of mass.
  EXPECT_GT(alt.link_buoyancy[0].centre_L.z(), alt.robot.links[0].inertial.com_L.z());
}

TEST(SceneLoader, OverridesReplaceValuesOfAnyType) {
  const Scene s =
      loadScene(kScenes + "alternate.toml", {parseOverride("gait.frequency=1.3"), parseOverride("hydro.feet=false"),
                                             parseOverride("fluid.current=[0.1, 0, 0]"), parseOverride("gait.type=synchronous")});
  EXPECT_DOUBLE_EQ(s.gait.frequency_hz, 1.3);
  EXPECT_FALSE(s.feet_forces);
  EXPECT_DOUBLE_EQ(s.current.mean_W.x(), 0.1);
  EXPECT_EQ(s.gait.type, gait::GaitType::synchronous);
  EXPECT_NE(s.as_run_json.find("1.3"), std::string::npos);
}

TEST(SceneLoader, ErrorsNameTheFileTheKeyAndWhatWasExpected) {
  std::string e = errorOf({parseOverride("gait.frequency=-1")});
  EXPECT_NE(e.find("--set gait.frequency=-1"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number in (0, 20] Hz (paddling swimmers"), std::string::npos) << e;  // the bound and why
  e = errorOf({parseOverride("gait.frequncy=1")});
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'gait.frequency'"), std::string::npos) << e;
  e = errorOf({parseOverride("simulation.dt=\"fast\"")});
  EXPECT_NE(e.find("found a string"), std::string::npos) << e;
  e = errorOf({parseOverride("simulation.dt=nan")});
  EXPECT_NE(e.find("simulation.dt"), std::string::npos) << e;
  e = errorOf(
      {parseOverride("simulation.dt=0.08"), parseOverride("simulation.duration=0.05"), parseOverride("analysis.settle_time=0")});
  EXPECT_NE(e.find("larger than simulation.duration"), std::string::npos) << e;
  // Whether the reference can step it is the reference's check (reference/step_stability.hpp).
  EXPECT_EQ(errorOf({parseOverride("simulation.dt=0.01")}), "");
  e = errorOf({parseOverride("fluid.density=0")});
  EXPECT_NE(e.find("fluid.density"), std::string::npos) << e;
  e = errorOf({parseOverride("feet.left_foot.area_extended=-0.1")});
  EXPECT_NE(e.find("feet.left_foot.area_extended"), std::string::npos) << e;
  e = errorOf({parseOverride("gait.type=trot")});
  EXPECT_NE(e.find("\"alternate\""), std::string::npos) << e;
  e = errorOf({parseOverride("robot.urdf=\"nowhere.urdf\"")});
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
}

TEST(SceneLoader, KeysFromTheBaseSceneAreReportedInTheBaseFile) {
  // A bad value written in beaver.toml is reported there, with its line.
  const std::string text = "extends = \"beaver.toml\"\n[gait]\ntype = \"alternate\"\nfrequency = 0\n";
  try {
    parseScene(text, "inline.toml", kScenes);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inline.toml: gait.frequency (line 4)"), std::string::npos) << e.what();
  }
  try {
    parseScene("extends = \"beaver.toml\"\n", "inline.toml", kScenes, {parseOverride("simulation.sample_rate=3")});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
  }
}

TEST(SceneLoader, TomlSyntaxErrorsGiveTheLine) {
  try {
    parseScene("[simulation]\nduration = \n", "broken.toml", ".");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.toml: line 2"), std::string::npos) << e.what();
  }
}

TEST(SceneLoader, MalformedOverridesAreRejected) {
  EXPECT_THROW(parseOverride("novalue"), InputError);
  EXPECT_THROW(parseOverride("a..b=1"), InputError);
  EXPECT_THROW(parseOverride("=1"), InputError);
}

TEST(SceneLoader, SensorsAreReadFromTheirTablesAndOffWithout) {
  const Scene alt = loadScene(kScenes + "alternate.toml");
  ASSERT_TRUE(alt.sensors.imu.has_value());
  ASSERT_TRUE(alt.sensors.depth.has_value());
  EXPECT_TRUE(alt.sensors.imu->mount.p_BoS_B.isApprox(Vec3(0.05, 0.0, 0.03)));
  EXPECT_DOUBLE_EQ(alt.sensors.imu->rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(alt.sensors.imu->gyro.density, 2.4e-4);
  EXPECT_DOUBLE_EQ(alt.sensors.imu->accel.bias_instability, 4.0e-4);
  EXPECT_DOUBLE_EQ(alt.sensors.depth->noise_m, 0.002);
  EXPECT_EQ(alt.sensors.depth->seed, 2u);
  const Scene rotated =
      loadScene(kScenes + "alternate.toml", {parseOverride("sensors.imu.rpy_B_rad=[0, 0, 1.5707963267948966]")});
  EXPECT_NEAR((rotated.sensors.imu->mount.R_BS * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-15);
  // An empty [sensors] table mounts nothing.
  const Scene none = loadScene(kScenes + "alternate.toml", {parseOverride("sensors={}")});
  EXPECT_FALSE(none.sensors.any());
  // A table given with no keys takes the documented defaults.
  const Scene defaults = loadScene(kScenes + "alternate.toml", {parseOverride("sensors={imu={}, depth={}}")});
  ASSERT_TRUE(defaults.sensors.imu && defaults.sensors.depth);
  EXPECT_DOUBLE_EQ(defaults.sensors.imu->rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(defaults.sensors.imu->gyro.bias_time_s, 100.0);
  EXPECT_DOUBLE_EQ(defaults.sensors.depth->rate_hz, 10.0);
  EXPECT_TRUE(defaults.sensors.depth->p_BoS_B.isZero());
}

TEST(SceneLoader, BadSensorKeysAreErrorsNamingTheKey) {
  std::string e = errorOf({parseOverride("sensors.imu.rate_hz=-100")});
  EXPECT_NE(e.find("sensors.imu.rate_hz"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number in (0, 1e+06] Hz"), std::string::npos) << e;
  e = errorOf({parseOverride("sensors.imu.rate_hz=2000")});  // dt = 1 ms
  EXPECT_NE(e.find("faster than the time step"), std::string::npos) << e;
  e = errorOf({parseOverride("sensors.imu.gyro_noise_densty=1e-4")});
  EXPECT_NE(e.find("unknown key (did you mean 'sensors.imu.gyro_noise_density'?)"), std::string::npos) << e;
  e = errorOf({parseOverride("sensors.depth.noise_std_m=\"small\"")});
  EXPECT_NE(e.find("sensors.depth.noise_std_m"), std::string::npos) << e;
  e = errorOf({parseOverride("sensors.depth.position_B_m=[1, 0, 0]")});
  EXPECT_NE(e.find("outside the body's hull"), std::string::npos) << e;
  e = errorOf({parseOverride("sensors.imu.seed=-1")});
  EXPECT_NE(e.find("sensors.imu.seed"), std::string::npos) << e;
  e = errorOf({parseOverride("sensors.sonar={}")});
  EXPECT_NE(e.find("sensors.sonar"), std::string::npos) << e;
}

TEST(SceneLoader, ARobotWithoutJointsOrFeetNeedsNoEmptyTables) {
  // The corpus's one-link robot (the body alone) with its empty [feet] and [gait.joints] left out.
  const std::string corpus = std::string(CASTOR_SOURCE_DIR) + "/tests/corpus/scenes/";
  std::ifstream in(corpus + "one_link.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text;
  for (std::string line; std::getline(ss, line);)
    if (line != "[feet]" && line != "[gait.joints]")
      text += (line == "foot_added_mass = true" ? "foot_added_mass = false" : line) + "\n";
  const Scene sc = parseScene(text, "hull_alone.toml", corpus);
  EXPECT_EQ(sc.robot.numJoints(), 0u);
  EXPECT_TRUE(sc.feet.empty());
  EXPECT_TRUE(sc.joint_motions.empty());
  // Asking for foot forces (or the webs' added mass) without a [feet] table is an error, not no feet.
  for (const char* wanted : {"hydro.feet=true", "hydro.foot_added_mass=true"}) {
    try {
      parseScene(text, "hull_alone.toml", corpus, {parseOverride(wanted)});
      ADD_FAILURE() << wanted << ": expected an InputError";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "feet") << wanted;
      EXPECT_NE(std::string(e.what()).find("a table [feet.<link>] per webbed foot"), std::string::npos) << e.what();
    }
  }
}

namespace {

const std::string kCorpusScenes = std::string(CASTOR_SOURCE_DIR) + "/tests/corpus/scenes/";

std::string sceneError(const std::string& text, const std::string& base_dir, const std::vector<Override>& o = {}) {
  try {
    parseScene(text, "inline.toml", base_dir, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneLoader, ScenesWithoutLegsHaveTheLegsLeftAndRight) {
  for (const char* file : {"alternate.toml", "synchronous.toml", "phase_offset.toml"}) {
    const Scene sc = loadScene(kScenes + file);
    EXPECT_EQ(sc.leg_names, (std::vector<std::string>{"left", "right"})) << file;
    EXPECT_TRUE(sc.gait.leg_phase_rad.empty()) << file;
    EXPECT_EQ(sc.makeGait().numLegs(), 2u) << file;
    EXPECT_EQ(sc.joint_motions[static_cast<std::size_t>(sc.robot.jointIndex("left_hip"))].leg, 0) << file;
    EXPECT_EQ(sc.joint_motions[static_cast<std::size_t>(sc.robot.jointIndex("right_ankle"))].leg, 1) << file;
    EXPECT_EQ(sc.joint_motions[static_cast<std::size_t>(sc.robot.jointIndex("left_fore_hip"))].leg, -1) << file;
    for (const FootSpec& f : sc.feet)
      EXPECT_EQ(f.leg, sc.robot.links[static_cast<std::size_t>(f.link)].name == "left_foot" ? 0 : 1) << file;
    EXPECT_EQ(sc.control.leg_names, sc.leg_names) << file;
  }
  EXPECT_DOUBLE_EQ(loadScene(kScenes + "alternate.toml").makeGait().legPhase(1), M_PI);
  EXPECT_DOUBLE_EQ(loadScene(kScenes + "synchronous.toml").makeGait().legPhase(1), 0.0);
}

TEST(SceneLoader, NamedLegsAreNumberedInFileOrderWithTheirPhases) {
  // The beaver's legs named in the other order and phased by the scene: joints and feet follow
  // the names, not left = 0.
  const std::string text =
      "extends = \"beaver.toml\"\n[gait]\ntype = \"per_leg\"\n"
      "[gait.legs.right]\nphase_deg = 40.0\n[gait.legs.left]\nphase_deg = -75.0\n";
  const Scene sc = parseScene(text, "inline.toml", kScenes);
  EXPECT_EQ(sc.leg_names, (std::vector<std::string>{"right", "left"}));
  EXPECT_EQ(sc.gait.type, gait::GaitType::per_leg);
  const gait::Gait g = sc.makeGait();
  EXPECT_NEAR(g.legPhase(0), 40.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(g.legPhase(1), -75.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(sc.joint_motions[static_cast<std::size_t>(sc.robot.jointIndex("left_knee"))].leg, 1);
  EXPECT_EQ(sc.joint_motions[static_cast<std::size_t>(sc.robot.jointIndex("right_hip"))].leg, 0);
  for (const FootSpec& f : sc.feet)
    EXPECT_EQ(sc.leg_names[static_cast<std::size_t>(f.leg)] + "_foot", sc.robot.links[static_cast<std::size_t>(f.link)].name);

  // Four flippers: gait.type left out is per_leg.
  const Scene turtle = loadScene(kCorpusScenes + "turtle.toml");
  EXPECT_EQ(turtle.gait.type, gait::GaitType::per_leg);
  EXPECT_EQ(turtle.leg_names.size(), 4u);
  EXPECT_EQ(turtle.gait.leg_phase_rad.size(), 4u);
  EXPECT_EQ(turtle.control.leg_names, turtle.leg_names);
}

TEST(SceneLoader, LegErrorsNameTheKeyAndTheScenesLegs) {
  // A joint's leg that is not a leg of the scene: the file, the key, the legs and the nearest one.
  std::string e = sceneError("extends = \"turtle.toml\"\n[gait.joints.rear_left_hip]\nleg = \"rear_lfet\"\n", kCorpusScenes);
  EXPECT_NE(e.find("inline.toml: gait.joints.rear_left_hip.leg (line 3)"), std::string::npos) << e;
  EXPECT_NE(e.find("\"front_left\", \"front_right\", \"rear_left\", \"rear_right\""), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean \"rear_left\"?"), std::string::npos) << e;
  // A foot's too; the two-leg names are not legs of a scene that names its own.
  e = sceneError("extends = \"turtle.toml\"\n[feet.rear_left_flipper]\nleg = \"left\"\n", kCorpusScenes);
  EXPECT_NE(e.find("feet.rear_left_flipper.leg (line 3)"), std::string::npos) << e;
  // Without [gait.legs] the legs are left and right.
  e = errorOf({parseOverride("gait.joints.left_hip.leg=\"front_left\"")});
  EXPECT_NE(e.find("expected one of the scene's legs \"left\", \"right\""), std::string::npos) << e;
  // A moving joint without a leg is told the scene's legs.
  e = sceneError("extends = \"turtle.toml\"\n", kCorpusScenes,
                 {parseOverride("gait.joints={front_left_hip={offset_deg=0,amplitude_deg=10}}")});
  EXPECT_NE(e.find("add leg = \"front_left\", \"front_right\", \"rear_left\" or \"rear_right\""), std::string::npos) << e;
  // Two-leg types and named legs conflict; per_leg needs the legs.
  e = sceneError("extends = \"turtle.toml\"\n[gait]\ntype = \"synchronous\"\n", kCorpusScenes);
  EXPECT_NE(e.find("gait.type (line 3): is \"synchronous\""), std::string::npos) << e;
  EXPECT_NE(e.find("expected \"per_leg\""), std::string::npos) << e;
  e = errorOf({parseOverride("gait.type=\"per_leg\"")});
  EXPECT_NE(e.find("the scene has no [gait.legs]"), std::string::npos) << e;
  // A leg table needs its phase, and nothing else.
  e = sceneError("extends = \"turtle.toml\"\n[gait.legs.extra]\nphase = 10.0\n", kCorpusScenes);
  EXPECT_NE(e.find("gait.legs.extra.phase_deg: missing"), std::string::npos) << e;
  // Heading hold needs a left and a right leg; the hip-bias controllers take any legs.
  e = sceneError("extends = \"turtle.toml\"\n[control]\ntype = \"heading_hold\"\nideal_sensors = true\n", kCorpusScenes);
  EXPECT_NE(e.find("control.type (line 3): is \"heading_hold\""), std::string::npos) << e;
  EXPECT_NE(e.find("the scene's legs are \"front_left\""), std::string::npos) << e;
  EXPECT_EQ(sceneError("extends = \"turtle.toml\"\n[control]\ntype = \"pitch_hold\"\nideal_sensors = true\n", kCorpusScenes), "");
}
