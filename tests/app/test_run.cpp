// Tests plugin/src/app/run.cpp: outputs of a run, determinism, divergence, and the paper's
// qualitative findings on the shipped scenes (docs/physics.md).
#include "castor/app/run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include <unistd.h>

#include "reference/world_fixture.hpp"

using namespace castor;
namespace fs = std::filesystem;

namespace {

// Per process, so that two test runs on one machine (two build trees) never share a folder.
fs::path tmpDir(const std::string& name) { return fs::temp_directory_path() / (name + "_" + std::to_string(::getpid())); }

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json runAndSummarise(const scene::Scene& sc, const std::string& dir) {
  app::RunOptions opt;
  opt.out_dir = tmpDir(dir).string();
  opt.progress = false;
  fs::remove_all(opt.out_dir);
  app::runScene(sc, opt);
  return nlohmann::json::parse(readAll(fs::path(opt.out_dir) / "summary.json"));
}

}  // namespace

TEST(Run, WritesTheDocumentedColumnsAndSummary) {
  const scene::Scene sc = test::sceneWith({"simulation.duration=3", "analysis.settle_time=1"});
  const nlohmann::json s = runAndSummarise(sc, "castor_run_columns");
  const std::string csv = readAll(tmpDir("castor_run_columns") / "reference.csv");
  EXPECT_EQ(csv.rfind("t,x,y,z,roll,pitch,yaw,u,v,w,p,q,r,q_", 0), 0u);
  EXPECT_NE(csv.find(",q_left_hip_rad,"), std::string::npos);
  EXPECT_NE(csv.find("tau_left_ankle_Nm"), std::string::npos);
  EXPECT_NE(csv.find("left_foot_drag_x_W_N"), std::string::npos);
  const auto lines = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_EQ(lines, 1 + 301);  // header + t = 0 ... 3 s at 100 Hz
  EXPECT_EQ(s["status"], "completed");
  for (const char* k : {"roll", "pitch", "yaw"}) EXPECT_TRUE(s["reference"]["amplitude_deg"].contains(k));
  EXPECT_TRUE(s["reference"].contains("mean_speed_mps"));
  EXPECT_TRUE(s["reference"].contains("max_tracking_error_rad"));
  EXPECT_GT(s["reference"]["steps_per_second"].get<double>(), 0.0);
  EXPECT_EQ(s["scene"]["simulation"]["duration"], 3);
  EXPECT_FALSE(fs::exists(tmpDir("castor_run_columns") / "reference.csv.partial"));
}

TEST(Run, SameSceneTwiceGivesByteIdenticalData) {
  const scene::Scene sc = test::sceneWith({"simulation.duration=4", "analysis.settle_time=1"});
  runAndSummarise(sc, "castor_run_det_a");
  runAndSummarise(sc, "castor_run_det_b");
  const std::string a = readAll(tmpDir("castor_run_det_a") / "reference.csv");
  const std::string b = readAll(tmpDir("castor_run_det_b") / "reference.csv");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b);
}

TEST(Run, ADivergingRunStopsAndKeepsItsData) {
  const scene::Scene sc =
      test::sceneWith({"simulation.duration=5", "analysis.settle_time=1", "body.tow_force=[200, 0, 0]", "limits.max_speed=1.5"});
  const nlohmann::json s = runAndSummarise(sc, "castor_run_div");
  EXPECT_EQ(s["status"], "diverged");
  EXPECT_NE(s["message"].get<std::string>().find("speed"), std::string::npos) << s["message"];
  const double t_stop = s["simulated_time_s"];
  EXPECT_GT(t_stop, 0.0);
  EXPECT_LT(t_stop, 5.0);
  const std::string csv = readAll(tmpDir("castor_run_div") / "reference.csv");
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 2);
}

TEST(Run, ShippedScenesSwimLevelForwardAndTracked) {
  // The shipped scenes carry their trim ballast: level after the settle time (physics.md 4.7),
  // forward at a few hundredths to tenths of a metre per second (synchronous 0.04 m/s), the
  // joints on their gait.
  // Synchronous swims most in pitch (roll and yaw cancel by symmetry). Whether alternate swims
  // most in yaw on the realizable body depends on the gait (README, "What the shipped scenes
  // show"); the paper's inertia gives the paper's findings (next test).
  const nlohmann::json alt = runAndSummarise(test::sceneWith({}, "alternate.toml"), "castor_run_alt")["reference"];
  const nlohmann::json syn = runAndSummarise(test::sceneWith({}, "synchronous.toml"), "castor_run_syn")["reference"];
  const auto amp = [](const nlohmann::json& r, const char* k) { return r["amplitude_deg"][k].get<double>(); };
  EXPECT_GT(amp(syn, "pitch"), amp(syn, "roll"));
  EXPECT_GT(amp(syn, "pitch"), amp(syn, "yaw"));
  for (const nlohmann::json* r : {&alt, &syn}) {
    for (const char* k : {"roll", "pitch", "yaw"}) {
      EXPECT_LT(amp(*r, k), 60.0) << k;  // measured 52.4 deg at most (alternate's roll, at resonance)
      // Largest |angle| is at least half the peak-to-peak, at most all of it.
      EXPECT_GE((*r)["peak_deg"][k].get<double>(), 0.5 * amp(*r, k) - 1e-9) << k;
      EXPECT_LE((*r)["peak_deg"][k].get<double>(), amp(*r, k) + std::abs((*r)["mean_deg"][k].get<double>()) + 1e-9) << k;
    }
    EXPECT_LE(std::abs((*r)["mean_vertical_speed_mps"].get<double>()), 0.01);
    EXPECT_LE(std::abs((*r)["mean_deg"]["pitch"].get<double>()), 1.0);
    EXPECT_EQ((*r)["whole_cycles"].get<int>(), 29);  // from the first sample after t = 10 s
    EXPECT_GT((*r)["mean_speed_mps"].get<double>(), 0.03);
    EXPECT_LT((*r)["mean_speed_mps"].get<double>(), 0.8);
    EXPECT_LT((*r)["max_tracking_error_rad"].get<double>(), 0.01);
  }
}

TEST(Run, ShippedScenesAgreeWithTheTheoryAndWithHalfTheTimeStep) {
  // Reference against theory within 0.1 deg after the settle time, and the reference's
  // peak-to-peak swings at dt = 0.5 ms within 0.05 deg of those at 1 ms (docs/physics.md 4.6:
  // the webs' lagged added mass converges at first order in dt). Measured: 0.065 deg and
  // 0.024 deg at most.
  for (const char* file : {"alternate.toml", "synchronous.toml"}) {
    const nlohmann::json s = runAndSummarise(test::sceneWith({}, file), std::string("castor_run_dt1_") + file);
    const nlohmann::json fine =
        runAndSummarise(test::sceneWith({"simulation.dt=0.0005"}, file), std::string("castor_run_dt05_") + file);
    for (const char* k : {"roll", "pitch", "yaw"}) {
      EXPECT_LT(s["comparison"]["max_abs_error_deg"][k].get<double>(), 0.1) << file << " " << k;
      const double pp_1ms = s["reference"]["amplitude_deg"][k], pp_05ms = fine["reference"]["amplitude_deg"][k];
      EXPECT_LT(std::abs(pp_1ms - pp_05ms), 0.05) << file << " " << k << ": " << pp_1ms << " vs " << pp_05ms;
    }
  }
}

TEST(Run, PaperInertiaCalibrationShowsThePapersFindings) {
  // With the paper's M_RB (3-32): alternate swings most in yaw, synchronous most in pitch, posture
  // bounded to a few degrees.
  const nlohmann::json alt = runAndSummarise(test::sceneWith({}, "paper_inertia.toml"), "castor_run_palt")["reference"];
  const nlohmann::json syn =
      runAndSummarise(test::sceneWith({"gait.type=synchronous"}, "paper_inertia.toml"), "castor_run_psyn")["reference"];
  const auto amp = [](const nlohmann::json& r, const char* k) { return r["amplitude_deg"][k].get<double>(); };
  EXPECT_GT(amp(alt, "yaw"), amp(alt, "roll"));
  EXPECT_GT(amp(alt, "yaw"), amp(alt, "pitch"));
  EXPECT_GT(amp(syn, "pitch"), amp(syn, "roll"));
  EXPECT_GT(amp(syn, "pitch"), amp(syn, "yaw"));
  for (const nlohmann::json* r : {&alt, &syn}) {
    for (const char* k : {"roll", "pitch", "yaw"}) EXPECT_LT(amp(*r, k), 20.0) << k;  // measured 16.5 deg at most
    EXPECT_GT((*r)["mean_speed_mps"].get<double>(), 0.05);
    EXPECT_LT((*r)["max_tracking_error_rad"].get<double>(), 0.01);
  }
}

TEST(Run, ClearsWhatAnEarlierRunLeftInTheFolder) {
  // A stale theory.csv would pass for this run's theory (and become the video's ghost).
  const fs::path dir = tmpDir("castor_run_stale");
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"theory.csv", "video.mp4", "video_t3.00s.png", "posture.png"}) std::ofstream(dir / f) << "old";
  std::ofstream(dir / "notes.txt") << "mine";
  app::RunOptions opt;
  opt.out_dir = dir.string();
  opt.progress = false;
  opt.theory = false;
  app::runScene(test::sceneWith({"simulation.duration=2", "analysis.settle_time=1"}), opt);
  for (const char* f : {"theory.csv", "video.mp4", "video_t3.00s.png", "posture.png"}) EXPECT_FALSE(fs::exists(dir / f)) << f;
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "reference.csv"));
}
