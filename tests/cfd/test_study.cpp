// Tests plugin/src/cfd/study.cpp: a study file expands to the cases it says, takes the water and
// the hull from its scene, and every mistake in it is an InputError naming the file and the key.
#include "castor/cfd/study.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "castor/cfd/web_trajectory.hpp"
#include "castor/core/errors.hpp"
#include "castor/scene/scene_loader.hpp"

using namespace castor;
using namespace castor::cfd;

namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string p = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(p) << text;
  return p;
}

const std::string kScene = "scene = \"" CASTOR_SOURCE_DIR "/scenes/beaver.toml\"\n";

std::string errorOf(const std::string& text) {
  try {
    loadStudy(write("bad.toml", kScene + text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Study, ExpandsTheGroups) {
  const Study s =
      loadStudy(write("study.toml", kScene + "[defaults]\nlevels = [1]\n"
                                             "[[sphere]]\ndiameter = 0.1\nreynolds = [1.0e4, 1.0e5]\nlevels = [0, 1]\n"
                                             "[[hull]]\nspeed = [0.1, 0.2]\nincidence_deg = [0.0, 7.5]\n"
                                             "[[hull_oscillation]]\ndof = [\"pitch\", \"heave\"]\namplitude_deg = [5.0]\n"
                                             "amplitude_m = [0.01]\nfrequency_hz = [1.0]\n"));
  ASSERT_EQ(s.cases.size(), 4u + 4u + 2u);
  EXPECT_EQ(s.cases[0].id, "sphere-Re10000-g0");
  EXPECT_EQ(s.cases[3].id, "sphere-Re100000-g1");
  EXPECT_NEAR(s.cases[3].speed_mps(), 1e5 * s.kinematic_viscosity_m2ps / 0.1, 1e-12);
  EXPECT_EQ(s.cases[4].id, "hull-u0.1-a0-b0-g1");
  EXPECT_EQ(s.cases[5].id, "hull-u0.1-a7.5-b0-g1");
  // Incidence: the hull moves up its +z through the water.
  EXPECT_NEAR(s.cases[5].velocity_B.z(), 0.1 * std::sin(7.5 * M_PI / 180.0), 1e-15);
  EXPECT_EQ(s.cases[8].id, "hull-pitch-A5-f1-u0-g1");
  EXPECT_EQ(s.cases[9].id, "hull-heave-A10mm-f1-u0-g1");
  EXPECT_NEAR(s.cases[8].oscillation->amplitude, 5.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(s.cases[8].model, FlowModel::laminar);  // still water: laminar by default
  EXPECT_EQ(s.cases[4].model, FlowModel::k_omega_sst);
  EXPECT_EQ(s.density_kgm3, 1000.0);
  // The hull is the robot's: its mesh, its hash, its length.
  EXPECT_NE(s.hull_mesh.find("body.obj"), std::string::npos);
  EXPECT_EQ(s.hull_mesh_sha256.size(), 64u);
  EXPECT_NEAR(s.cases[4].body.reference_length_m, 0.28, 1e-3);
  EXPECT_EQ(s.groups.size(), 3u);
}

TEST(Study, APlateOscillationHeavesARectangularPlateAlongItsNormalInStillWater) {
  const Study s =
      loadStudy(write("plate_osc.toml", kScene + "[[plate_oscillation]]\nwidth = 0.06\nlength = 0.08\nthickness = 0.002\n"
                                                 "amplitude_m = [0.001, 0.004]\nfrequency_hz = [1.0]\ncycles = 3\n"));
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].id, "plate-60x80x2mm-A1mm-f1-g1");
  EXPECT_EQ(s.cases[1].id, "plate-60x80x2mm-A4mm-f1-g1");
  const CfdCase& c = s.cases[1];
  ASSERT_TRUE(c.oscillation.has_value());
  EXPECT_EQ(c.oscillation->dof, 0);  // along x, the plate's normal
  EXPECT_NEAR(c.oscillation->amplitude, 0.004, 1e-15);
  EXPECT_EQ(c.oscillation->cycles, 3.0);
  EXPECT_EQ(c.speed_mps(), 0.0);
  EXPECT_EQ(c.model, FlowModel::laminar);
  EXPECT_EQ(c.body.kind, BodyKind::plate);
  EXPECT_TRUE(c.body.sharp_edges);
  EXPECT_NEAR(c.body.extent_m.x(), 0.002, 1e-15);
  EXPECT_NEAR(c.body.extent_m.y(), 0.06, 1e-15);
  EXPECT_NEAR(c.body.extent_m.z(), 0.08, 1e-15);
  EXPECT_NEAR(c.body.reference_length_m, 0.06, 1e-15);
  EXPECT_NEAR(c.body.reference_area_m2, 0.0048, 1e-15);
  EXPECT_TRUE(s.hull_mesh.empty());  // no group needs the hull
  // A plate as thick as a fifth of its shorter side or more is no plate; the keys are checked.
  EXPECT_NE(errorOf("[[plate_oscillation]]\nwidth = 0.06\nlength = 0.08\nthickness = 0.013\namplitude_m = [0.001]\n"
                    "frequency_hz = [1.0]\n")
                .find("plate_oscillation[0].thickness"),
            std::string::npos);
  EXPECT_NE(errorOf("[[plate_oscillation]]\nlength = 0.08\nthickness = 0.002\namplitude_m = [0.001]\nfrequency_hz = [1.0]\n")
                .find("plate_oscillation[0].width: missing"),
            std::string::npos);
  EXPECT_NE(errorOf("[[plate_oscillation]]\nwidth = 0.06\nlength = 0.08\nthickness = 0.002\namplitude_m = [0.001]\n"
                    "frequency_hz = [1.0]\nspeed = [0.1]\n")
                .find("plate_oscillation[0].speed: is not a key"),
            std::string::npos);
}

// A web group: the scene's foot's web as a thin plate in its first pose along the gait, moments
// about the hip, the motion table of the trajectory from there, in a stream; laminar by default.
TEST(Study, AWebGroupCarriesTheFootsWebAlongTheGaitInAStream) {
  const std::string scene = "scene = \"" CASTOR_SOURCE_DIR "/scenes/alternate.toml\"\n";
  const Study s = loadStudy(write("web.toml", scene + "[[web]]\nfoot = \"right_foot\"\nspeed = [0.11]\ncycles = 3\n"
                                                      "steps_per_cycle = 50\nstart_cycle = 2\n"));
  ASSERT_EQ(s.cases.size(), 1u);
  const CfdCase& c = s.cases[0];
  EXPECT_EQ(c.id, "web-right_foot-u0.11-g1");
  ASSERT_TRUE(c.tabulated.has_value());
  EXPECT_FALSE(c.steady());
  EXPECT_EQ(c.model, FlowModel::laminar);
  EXPECT_NEAR(c.velocity_B.x(), 0.11, 1e-15);
  const TabulatedMotion& m = *c.tabulated;
  EXPECT_EQ(m.foot, "right_foot");
  EXPECT_EQ(m.rows.size(), 3u * 50u + 2u);  // the run, its end and one row past it
  const scene::Scene sc = scene::loadScene(CASTOR_SOURCE_DIR "/scenes/alternate.toml");
  const std::vector<WebPose> traj = webTrajectory(sc, m.foot_index, 2.0, 3.0, 50);
  EXPECT_NEAR(m.start_s, 2.0, 1e-15);
  EXPECT_LT((m.centre_B - traj.front().p_BFo_m).norm(), 1e-15);
  EXPECT_LT((c.body.moment_point_B - traj.front().p_BHo_m).norm(), 1e-15);
  // The plate: the web's 80 x 60 mm in its first pose, 2.5 mm thick; its centre is the web's.
  EXPECT_NEAR(c.body.reference_area_m2, 0.0048, 1e-12);
  EXPECT_LT((c.body.centre_B - traj.front().p_BFo_m).norm(), 1e-12);
  // The table is the trajectory's (web_trajectory.hpp), row for row.
  const std::vector<MotionSample> table = webMotionTable(traj);
  for (std::size_t i = 0; i < table.size(); i += 13) {
    EXPECT_LT((m.rows[i].translation_m - table[i].translation_m).norm(), 1e-15);
    EXPECT_LT((m.rows[i].angles_xyz_deg - table[i].angles_xyz_deg).norm(), 1e-12);
  }
  EXPECT_NE(errorOf("[[web]]\nfoot = \"left_paw\"\nspeed = [0.1]\n")
                .find("web[0].foot: is \"left_paw\"; expected one of the "
                      "scene's feet: left_foot, right_foot"),
            std::string::npos);
  EXPECT_NE(errorOf("[[web]]\nfoot = \"left_foot\"\n").find("web[0].speed: missing"), std::string::npos);
}

// A web group may follow another scene's gait (a held-out motion): its table is that gait's, its id
// carries the scene's stem, and its role says whether the fit takes it.
TEST(Study, AWebGroupMayFollowAnotherScenesGait) {
  const std::string scene = "scene = \"" CASTOR_SOURCE_DIR "/scenes/alternate.toml\"\n";
  const Study s = loadStudy(write("web2.toml", scene + "[[web]]\nfoot = \"left_foot\"\nspeed = [0.11]\n"
                                                       "[[web]]\nrole = \"hold_out\"\nscene = \"" CASTOR_SOURCE_DIR
                                                       "/scenes/synchronous.toml\"\nfoot = \"left_foot\"\n"
                                                       "speed = [0.041]\ncycles = 3\nsteps_per_cycle = 40\n"));
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.groups[0].role, WebRole::fit);
  EXPECT_EQ(s.groups[1].role, WebRole::hold_out);
  EXPECT_EQ(s.cases[0].id, "web-left_foot-u0.11-g1");
  EXPECT_EQ(s.cases[1].id, "web-synchronous-left_foot-u0.041-g1");
  const TabulatedMotion& m = *s.cases[1].tabulated;
  EXPECT_EQ(m.scene_path, CASTOR_SOURCE_DIR "/scenes/synchronous.toml");
  // The table follows the synchronous gait: the alternate's would differ from it.
  const scene::Scene sync = scene::loadScene(CASTOR_SOURCE_DIR "/scenes/synchronous.toml");
  const std::vector<WebPose> traj = webTrajectory(sync, m.foot_index, m.start_s, 3.0, 40);
  const std::vector<MotionSample> table = webMotionTable(traj);
  ASSERT_EQ(table.size(), m.rows.size());
  for (std::size_t i = 0; i < table.size(); i += 7) {
    EXPECT_LT((m.rows[i].translation_m - table[i].translation_m).norm(), 1e-15);
    EXPECT_LT((m.rows[i].angles_xyz_deg - table[i].angles_xyz_deg).norm(), 1e-12);
  }
  EXPECT_NE(errorOf("[[web]]\nrole = \"check\"\nfoot = \"left_foot\"\nspeed = [0.1]\n").find("web[0].role"), std::string::npos);
  EXPECT_NE(errorOf("[[web]]\nscene = \"nowhere.toml\"\nfoot = \"left_foot\"\nspeed = [0.1]\n").find("nowhere.toml"),
            std::string::npos);
}

TEST(Study, RefusesMistakes) {
  EXPECT_NE(errorOf("[[spere]]\ndiameter = 0.1\n").find("did you mean 'sphere'"), std::string::npos);
  EXPECT_NE(errorOf("[[sphere]]\ndiametr = 0.1\nreynolds = [1e4]\n").find("sphere[0].diameter"), std::string::npos);
  EXPECT_NE(errorOf("[[sphere]]\ndiameter = 0.1\nreynolds = [1e4]\ncolour = 1\n").find("sphere[0].colour: is not a key"),
            std::string::npos);
  EXPECT_NE(errorOf("[[sphere]]\ndiameter = 0.1\nreynolds = [1e4]\nlevel = [1]\n").find("did you mean 'levels'"),
            std::string::npos);
  EXPECT_NE(errorOf("[[hull]]\nspeed = []\n").find("hull[0].speed"), std::string::npos);
  EXPECT_NE(errorOf("[[hull_oscillation]]\ndof = [\"wobble\"]\namplitude_deg = [5.0]\nfrequency_hz = [1.0]\n").find("wobble"),
            std::string::npos);
  EXPECT_NE(errorOf("[[hull]]\nspeed = [0.1]\ngrid_ratio = 1.1\n").find("grid_ratio"), std::string::npos);
  EXPECT_NE(errorOf("[[sphere]]\ndiameter = 0.1\nreynolds = [1e4]\nreference = \"nowhere.csv\"\n").find("nowhere.csv"),
            std::string::npos);
  EXPECT_NE(errorOf("[[sphere]]\ndiameter = 0.1\nreynolds = [1e4, 1e4]\n").find("again"), std::string::npos);
  EXPECT_NE(
      errorOf("[defaults]\nmax_iteration = 10\n[[sphere]]\ndiameter = 0.1\nreynolds = [1e4]\n").find("defaults.max_iteration"),
      std::string::npos);
  EXPECT_NE(errorOf("").find("lists no cases"), std::string::npos);
  try {
    loadStudy(write("noscene.toml", "[[sphere]]\ndiameter = 0.1\nreynolds = [1e4]\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene"), std::string::npos);
  }
}
