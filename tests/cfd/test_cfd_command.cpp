// Tests plugin/src/cfd/cfd_command.cpp through the real `castor cfd` and the real OpenFOAM (v1912,
// Debian's): a coarse sphere end to end (meshing, simpleFoam, the report, its check against the
// standard drag curve), resume without redoing a finished case, the message and exit status 2
// without OpenFOAM, and exit 3 naming the log for a case that diverges.
#include "castor/cfd/cfd_command.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "castor/app/pool_command.hpp"
#include "castor/cfd/foam_text.hpp"
#include "castor/cfd/rigid_motion.hpp"
#include "castor/io/csv_reader.hpp"
#include "child_process.hpp"

namespace castor::cfd {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::readFile;
using test::runChild;

class CfdCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("castor_cfd_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  // Generous: on a busy machine the coarse case takes minutes; on an idle one about 40 s.
  test::ChildResult cfd(const std::vector<std::string>& args, double timeout_s = 900.0) {
    std::vector<std::string> argv = {CASTOR_BINARY, "cfd"};
    argv.insert(argv.end(), args.begin(), args.end());
    return runChild(argv, dir_.string(), timeout_s);
  }
  fs::path dir_;
};

// The coarsest sphere that still meets the standard drag curve within 25 %: the surface at d/24,
// 3 prism layers, 400 SIMPLE iterations.
const char* kCoarseSphere =
    "scene = \"" CASTOR_SOURCE_DIR
    "/scenes/beaver.toml\"\n"
    "[[sphere]]\ndiameter = 0.1\nreynolds = [1.0e4]\nlevels = [1]\nsurface_cells_per_length = 24\nmax_iterations = 400\n"
    "reference = \"" CASTOR_SOURCE_DIR "/data/cfd/reference/sphere_drag.csv\"\ntolerance = 0.25\n";

TEST_F(CfdCommandTest, ACoarseSphereEndToEndMeetsTheDragCurve) {
  write("sphere.toml", kCoarseSphere);
  const test::ChildResult r = cfd({"sphere.toml", "--out", "out", "-j", "1"});
  ASSERT_EQ(r.exit_status, 0) << r.out << r.err;
  const json report = json::parse(readFile((dir_ / "out" / "cfd.json").string()));
  ASSERT_EQ(report["checks"].size(), 1u);
  const json& check = report["checks"][0];
  EXPECT_TRUE(check["pass"].get<bool>()) << check.dump();
  EXPECT_NEAR(check["reference"].get<double>(), 0.40, 1e-12);
  EXPECT_LT(std::abs(check["relative_error"].get<double>()), 0.25);
  EXPECT_NE(report["openfoam_build"].get<std::string>().find("1912"), std::string::npos);
  // The case's own folder: the history, the residuals, the logs, and what it took.
  const fs::path c = dir_ / "out" / "runs" / "sphere-Re10000-g1";
  const json s = json::parse(readFile((c / "summary.json").string()));
  EXPECT_EQ(s["status"], "completed");
  EXPECT_GT(s["cells"].get<long>(), 1000);
  EXPECT_GT(s["iterations"].get<long>(), 50);
  EXPECT_GT(s["wall_s"].get<double>(), 0.0);
  EXPECT_TRUE(s.contains("y_plus"));
  EXPECT_EQ(s["case_sha256"].get<std::string>().size(), 64u);
  for (const char* f : {"forces.csv", "residuals.csv", "log.simpleFoam", "log.snappyHexMesh"})
    EXPECT_TRUE(fs::exists(c / f)) << f;
  EXPECT_FALSE(fs::exists(c / "foam"));  // the OpenFOAM case itself (mesh, fields) is not kept
  // Both folders are whole: every file is the one its summary records.
  EXPECT_EQ(runChild({CASTOR_BINARY, "check", c.string()}, dir_.string(), 30).exit_status, 0);
  EXPECT_EQ(runChild({CASTOR_BINARY, "check", (dir_ / "out").string()}, dir_.string(), 30).exit_status, 0);
  // Run again: the finished case is not redone; the report is written again.
  const std::string before = readFile((c / "summary.json").string());
  const test::ChildResult again = cfd({"sphere.toml", "--out", "out", "-j", "1"});
  ASSERT_EQ(again.exit_status, 0) << again.err;
  EXPECT_NE(again.out.find("1 already done"), std::string::npos) << again.out;
  EXPECT_EQ(readFile((c / "summary.json").string()), before);
}

// The web's plate (60 x 80 mm) heaved 1 mm normal to itself at 1 Hz on the coarsest grid that
// still carries its added mass within 25 % of the tabulated potential-flow value (DNV-RP-C205):
// about 5,000 cells and 64 time steps, seconds on an idle machine.
TEST_F(CfdCommandTest, ACoarsePlateHeavedNormalToItselfCarriesTheTabulatedAddedMass) {
  write("plate.toml", "scene = \"" CASTOR_SOURCE_DIR
                      "/scenes/beaver.toml\"\n[[plate_oscillation]]\nwidth = 0.06\nlength = 0.08\nthickness = 0.0025\n"
                      "amplitude_m = [0.001]\nfrequency_hz = [1.0]\nlevels = [0]\nsurface_cells_per_length = 24\n"
                      "prism_layers = 0\ncycles = 2.0\nramp_cycles = 0.0\nsteps_per_cycle = 32\n"
                      "reference = \"" CASTOR_SOURCE_DIR "/data/cfd/reference/plate_added_mass.csv\"\ntolerance = 0.25\n");
  const test::ChildResult r = cfd({"plate.toml", "--out", "out", "-j", "1"});
  ASSERT_EQ(r.exit_status, 0) << r.out << r.err;
  const json report = json::parse(readFile((dir_ / "out" / "cfd.json").string()));
  ASSERT_EQ(report["checks"].size(), 1u);
  const json& check = report["checks"][0];
  EXPECT_TRUE(check["pass"].get<bool>()) << check.dump();
  // The table's ca at b/a = 4/3, a third of the way from 1.25 (0.642) to 1.5 (0.690), times
  // rho (pi/4) a^2 b.
  EXPECT_NEAR(check["reference"].get<double>(), (0.642 + 0.048 / 3.0) * 1000.0 * M_PI / 4.0 * 0.06 * 0.06 * 0.08, 1e-9);
  const json& row = report["groups"][0]["runs"][0];
  EXPECT_NEAR(row["keulegan_carpenter"].get<double>(), 2.0 * M_PI * 0.001 / 0.06, 1e-12);
  EXPECT_NEAR(row["castor_law_kg"].get<double>(), 8.0 / 3.0 * 1000.0 * std::pow(0.0048 / M_PI, 1.5), 1e-12);
  // The water resists the motion: the out-of-phase force takes energy from the plate.
  EXPECT_GT(row["damping_Nspm"].get<double>(), 0.0);
  // The motion the solver was given is the prescribed one.
  const fs::path c = dir_ / "out" / "runs" / "plate-60x80x2.5mm-A1mm-f1-g0";
  const json s = json::parse(readFile((c / "summary.json").string()));
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["case"]["oscillation"]["dof"], "surge");
  EXPECT_EQ(runChild({CASTOR_BINARY, "check", (dir_ / "out").string()}, dir_.string(), 30).exit_status, 0);
}

// The web along the gait on a very coarse grid, two cycles of 40 steps, end to end: the motion
// table runs, the per-cycle thrust is read, castor's law is set beside the history on the same
// instants, and both histories are written for the figure. Seconds on an idle machine.
TEST_F(CfdCommandTest, AVeryCoarseWebAlongTheGaitRunsEndToEndBesideCastorsLaw) {
  write("web.toml", "scene = \"" CASTOR_SOURCE_DIR
                    "/scenes/alternate.toml\"\n[[web]]\nfoot = \"left_foot\"\nspeed = [0.11]\nlevels = [0]\n"
                    "surface_cells_per_length = 16\nprism_layers = 0\ncycles = 2.0\nsteps_per_cycle = 40\n");
  const test::ChildResult r = cfd({"web.toml", "--out", "out", "-j", "1"});
  ASSERT_EQ(r.exit_status, 0) << r.out << r.err;
  const json report = json::parse(readFile((dir_ / "out" / "cfd.json").string()));
  const json& run = report["groups"][0]["runs"][0];
  EXPECT_EQ(run["case"], "web-left_foot-u0.11-g0");
  ASSERT_EQ(run["per_cycle"].size(), 1u);  // the first cycle is the start-up
  EXPECT_EQ(run["per_cycle"][0]["samples"], 40);
  ASSERT_EQ(run["against_castor_law"].size(), 4u);
  for (const json& c : run["against_castor_law"]) {
    EXPECT_TRUE(std::isfinite(c["nrmse"].get<double>())) << c.dump();
    EXPECT_GT(c["cfd_peak"].get<double>(), 0.0) << c.dump();
  }
  // The stroke pushes the water: forces of the order of a newton on the web, not of zero or of a
  // runaway.
  EXPECT_GT(run["against_castor_law"][0]["cfd_peak"].get<double>(), 0.3);
  EXPECT_LT(run["against_castor_law"][0]["cfd_peak"].get<double>(), 30.0);
  const io::CsvTable h = io::readCsv((dir_ / "out" / "web_web-left_foot-u0.11-g0.csv").string());
  EXPECT_EQ(h.numRows(), 40u);
  EXPECT_EQ(runChild({CASTOR_BINARY, "check", (dir_ / "out").string()}, dir_.string(), 30).exit_status, 0);
}

// The convention rigid_motion.hpp states, checked against OpenFOAM itself: a one-cell box moved by
// moveDynamicMesh (solidBody, tabulated6DoFMotion) with a table castor writes for a general rigid
// motion (a turn about all three axes and a translation) lands where R R0^T (p - p0) + p1 says.
TEST_F(CfdCommandTest, OpenFoamMovesTheMeshWhereCastorsMotionTableSays) {
  const std::string h = "FoamFile { version 2.0; format ascii; class dictionary; object x; }\n";
  fs::create_directories(dir_ / "box" / "system");
  fs::create_directories(dir_ / "box" / "constant");
  write("box/system/blockMeshDict", h + "convertToMeters 1;\nvertices ((0 0 0) (0.1 0 0) (0.1 0.2 0) (0 0.2 0) (0 0 0.3) (0.1 0 "
                                        "0.3) (0.1 0.2 0.3) (0 0.2 0.3));\nblocks (hex (0 1 2 3 4 5 6 7) (1 1 1) simpleGrading "
                                        "(1 1 1));\nboundary (walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) "
                                        "(0 3 2 1) (4 5 6 7)); });\n");
  write("box/system/controlDict", h + "application moveDynamicMesh; startFrom startTime; startTime 0; stopAt endTime; endTime "
                                      "0.5; deltaT 0.1; writeControl timeStep; writeInterval 5; writeFormat ascii; "
                                      "writePrecision 15; timeFormat general; timePrecision 6; runTimeModifiable false;\n");
  write("box/system/fvSchemes", h + "ddtSchemes { default Euler; } gradSchemes { default Gauss linear; } divSchemes { default "
                                    "none; } laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { "
                                    "default linear; } snGradSchemes { default corrected; }\n");
  write("box/system/fvSolution", h + "solvers { } PIMPLE { correctPhi no; }\n");
  // A body in a general pose (p0, R0) at t = 0, carried to (p1, R1) at 0.5 s and on to 1 s.
  const Vec3 p0(0.05, 0.02, -0.01), p1(0.07, -0.01, 0.02);
  const Mat3 R0 = (Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized())).toRotationMatrix();
  const Mat3 R1 = (Eigen::AngleAxisd(1.1, Vec3(-2, 1, 0.5).normalized())).toRotationMatrix() * R0;
  const MotionSample m1 = motionBetween(0.5, p0, R0, p1, R1);
  const MotionSample m2 = motionBetween(1.0, p0, R0, p1, R1, m1.angles_xyz_deg);
  ASSERT_GT(m1.angles_xyz_deg.cwiseAbs().minCoeff(), 5.0);  // every axis turns
  write("box/constant/6DoF.dat", tabulated6DoFText({motionBetween(0.0, p0, R0, p0, R0), m1, m2}));
  write("box/constant/dynamicMeshDict",
        h +
            "dynamicFvMesh dynamicMotionSolverFvMesh; motionSolverLibs (fvMotionSolvers); motionSolver solidBody;\n"
            "solidBodyMotionFunction tabulated6DoFMotion; CofG " +
            foamVector(p0) + "; timeDataFileName \"<constant>/6DoF.dat\";\n");
  setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 0);
  ASSERT_EQ(runChild({"/usr/bin/blockMesh"}, (dir_ / "box").string(), 60).exit_status, 0);
  const test::ChildResult move = runChild({"/usr/bin/moveDynamicMesh"}, (dir_ / "box").string(), 60);
  ASSERT_EQ(move.exit_status, 0) << move.out << move.err;
  const auto points = [](const std::string& text) {
    std::vector<Vec3> out;
    const std::size_t start = text.find("8(");
    std::istringstream in(text.substr(start + 2));
    char c;
    double x, y, z;
    while (in >> c >> x >> y >> z >> c) out.emplace_back(x, y, z);
    return out;
  };
  const std::vector<Vec3> before = points(readFile((dir_ / "box" / "constant" / "polyMesh" / "points").string()));
  const std::vector<Vec3> after = points(readFile((dir_ / "box" / "0.5" / "polyMesh" / "points").string()));
  ASSERT_EQ(before.size(), 8u);
  ASSERT_EQ(after.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    const Vec3 expected = R1 * R0.transpose() * (before[i] - p0) + p1;
    EXPECT_LT((after[i] - expected).norm(), 1e-9) << i << ": " << after[i].transpose() << " against " << expected.transpose();
  }
}

// -j as castor sweep's: 1 to 8 per core (each case is an OpenFOAM process), refused before any case
// is written; the engine options are checked as sweep's are.
TEST_F(CfdCommandTest, JobsAndEngineOptionsOutOfRangeAreRefusedBeforeAnythingRuns) {
  write("sphere.toml", kCoarseSphere);
  for (const std::string j : {"-1", "100000"}) {
    const test::ChildResult r = cfd({"sphere.toml", "--out", "out", "-j", j}, 30.0);
    EXPECT_EQ(r.exit_status, 2) << r.err;
    EXPECT_NE(r.err.find("castor: -j " + j + ": expected 1 to " + std::to_string(app::maxPoolJobs()) + " cases at once"),
              std::string::npos)
        << r.err;
  }
  const test::ChildResult s = cfd({"sphere.toml", "--out", "out", "--scheduler", "tcp://127.0.0.1:1"}, 30.0);
  EXPECT_EQ(s.exit_status, 2) << s.err;
  EXPECT_NE(s.err.find("--scheduler: is only used with --engine dask"), std::string::npos) << s.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "runs"));
}

TEST_F(CfdCommandTest, WithoutOpenFoamExits2SayingHowToInstallIt) {
  write("sphere.toml", kCoarseSphere);
  fs::create_directories(dir_ / "emptybin");
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", (dir_ / "emptybin").c_str(), 1);
  const test::ChildResult r = cfd({"sphere.toml", "--out", "out"}, 30.0);
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_NE(r.err.find("OpenFOAM is not installed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("apt-get install openfoam"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "runs"));  // nothing ran
  // --plan needs no OpenFOAM.
  setenv("PATH", (dir_ / "emptybin").c_str(), 1);
  const test::ChildResult plan = cfd({"sphere.toml", "--plan"}, 30.0);
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(plan.exit_status, 0) << plan.err;
  EXPECT_NE(plan.out.find("sphere-Re10000-g1"), std::string::npos);
}

// The processes below `pid` (children, their children, ...).
std::vector<pid_t> descendants(pid_t pid) {
  std::vector<pid_t> out, todo = {pid};
  while (!todo.empty()) {
    const pid_t p = todo.back();
    todo.pop_back();
    std::ifstream in("/proc/" + std::to_string(p) + "/task/" + std::to_string(p) + "/children");
    for (pid_t c; in >> c;) out.push_back(c), todo.push_back(c);
  }
  return out;
}

std::string commOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/comm");
  std::string s;
  std::getline(in, s);
  return s;
}

TEST_F(CfdCommandTest, ADivergedCaseExits3NamingItsLog) {
  // OpenFOAM traps a floating-point exception (a NaN, an overflow: what a solution that runs away
  // produces) with a handler that prints the stack and raises SIGFPE again. castor's settings keep
  // the solvers stable on any case a study file can describe (a hull heaved 10 m at Courant
  // numbers of 190 still runs), so the trap is sprung here by sending the running solver SIGFPE
  // itself: the same handler, the same end, the same folder for castor to make sense of.
  write("heave.toml",
        "scene = \"" CASTOR_SOURCE_DIR
        "/scenes/beaver.toml\"\n[[hull_oscillation]]\ndof = [\"heave\"]\namplitude_m = [0.01]\nfrequency_hz = [1.0]\n"
        "cycles = 50\nlevels = [0]\nsurface_cells_per_length = 24\nprism_layers = 0\n");
  test::BackgroundChild run({CASTOR_BINARY, "cfd", "heave.toml", "--out", "out", "-j", "1"}, dir_.string(),
                            (dir_ / "out.txt").string(), (dir_ / "err.txt").string());
  pid_t solver = 0;
  const auto start = std::chrono::steady_clock::now();
  while (!solver && run.running() && std::chrono::steady_clock::now() - start < std::chrono::seconds(600)) {
    for (pid_t p : descendants(run.pid()))
      if (commOf(p) == "pimpleFoam") solver = p;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ASSERT_NE(solver, 0) << readFile((dir_ / "err.txt").string());
  std::this_thread::sleep_for(std::chrono::seconds(3));  // some time steps
  ASSERT_EQ(::kill(solver, SIGFPE), 0);
  const test::ChildResult r = run.wait(300.0);
  ASSERT_EQ(r.exit_status, 3) << readFile((dir_ / "out.txt").string()) << readFile((dir_ / "err.txt").string());
  const std::string err = readFile((dir_ / "err.txt").string());
  const fs::path c = dir_ / "out" / "runs" / "hull-heave-A10mm-f1-u0-g0";
  EXPECT_NE(err.find("diverged"), std::string::npos) << err;
  EXPECT_NE(err.find("floating-point exception"), std::string::npos) << err;
  EXPECT_NE(err.find((fs::path("out") / "runs" / "hull-heave-A10mm-f1-u0-g0" / "log.pimpleFoam").string()), std::string::npos)
      << err;
  EXPECT_TRUE(fs::exists(c / "log.pimpleFoam"));
  const json s = json::parse(readFile((c / "summary.json").string()));
  EXPECT_EQ(s["status"], "diverged");
  EXPECT_GT(s["iterations"].get<long>(), 0);  // the history up to there is kept
  EXPECT_TRUE(fs::exists(c / "forces.csv"));
  // A diverged case is a result: run again, it is not redone.
  const test::ChildResult again = cfd({"heave.toml", "--out", "out", "-j", "1"});
  EXPECT_EQ(again.exit_status, 3);
  EXPECT_NE(again.out.find("1 already done"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace castor::cfd
