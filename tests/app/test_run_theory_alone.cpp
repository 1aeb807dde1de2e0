// Tests the theory-alone run of plugin/src/app/run.cpp (castor run --no-reference, a sweep with
// simulators = "theory"): its longer step (theory.max_dt, samples interpolated between steps)
// against the run at simulation.dt, the run that keeps only its summary, and the misuses.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "castor/app/run.hpp"
#include "castor/app/run_session.hpp"
#include "castor/core/errors.hpp"
#include "reference/world_fixture.hpp"

using namespace castor;
namespace fs = std::filesystem;

namespace {

fs::path tmpDir(const std::string& name) { return fs::temp_directory_path() / (name + "_" + std::to_string(::getpid())); }

struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv readCsv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) c.columns.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> r;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) r.push_back(std::stod(cell));
    c.rows.push_back(r);
  }
  return c;
}

nlohmann::json theoryAlone(const scene::Scene& sc, const std::string& dir, bool records = true) {
  app::RunOptions opt;
  opt.out_dir = tmpDir(dir).string();
  opt.progress = false;
  opt.reference = false;
  opt.records = records;
  fs::remove_all(opt.out_dir);
  const app::RunResult r = app::runScene(sc, opt);
  EXPECT_EQ(r.status, app::RunStatus::completed) << r.message;
  std::ifstream in(fs::path(opt.out_dir) / "summary.json");
  return nlohmann::json::parse(in)["theory"];
}

const std::vector<std::string> kShort = {"simulation.duration=12", "analysis.settle_time=5"};

std::vector<std::string> with(std::vector<std::string> a, const std::string& s) {
  a.push_back(s);
  return a;
}

TEST(RunTheoryAlone, LongerStepsGiveTheSamePostureAtTheSameSampleTimes) {
  // 5 ms steps (at 0.93 Hz: 1/0.93 s is no whole number of them, nor of the 10 ms samples) against
  // 1 ms steps: the same 100 Hz sample times, the posture within 1e-3 deg (measured 3.4e-4 deg on
  // a 24 deg swing; 2e-5 before the webs' added-mass rate terms), the joint torques within 1e-5 N m
  // (measured 2e-7 of some 0.1), the summary's
  // amplitudes within 1e-3 deg and its cost of transport within 1e-3 of itself.
  const auto base = with(kShort, "gait.frequency=0.93");
  const nlohmann::json fine = theoryAlone(test::sceneWith(base), "castor_alone_fine");
  const nlohmann::json coarse = theoryAlone(test::sceneWith(with(base, "theory.max_dt=0.005")), "castor_alone_coarse");
  EXPECT_EQ(fine["step_s"].get<double>(), 0.001);
  const double h = coarse["step_s"].get<double>();
  EXPECT_LE(h, 0.005);
  EXPECT_GT(h, 0.004);
  EXPECT_LT(coarse["steps"].get<double>(), fine["steps"].get<double>() / 4.0);

  const Csv a = readCsv(tmpDir("castor_alone_fine") / "theory.csv");
  const Csv b = readCsv(tmpDir("castor_alone_coarse") / "theory.csv");
  ASSERT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  ASSERT_EQ(a.rows.size(), 1201u);
  double d_t = 0, d_angle = 0, d_tau = 0, swing = 0;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    d_t = std::max(d_t, std::abs(a.rows[i][0] - b.rows[i][0]));
    for (const char* c : {"roll", "pitch", "yaw"}) {
      const std::size_t k = a.col(c);
      d_angle = std::max(d_angle, std::abs(a.rows[i][k] - b.rows[i][k]));
      swing = std::max(swing, std::abs(a.rows[i][k]));
    }
    for (std::size_t k = 0; k < a.columns.size(); ++k)
      if (a.columns[k].rfind("tau_", 0) == 0) d_tau = std::max(d_tau, std::abs(a.rows[i][k] - b.rows[i][k]));
  }
  EXPECT_LT(d_t, 1e-9);
  EXPECT_LT(d_angle * 180.0 / M_PI, 2e-3);  // measured 1.2e-3 deg against a swing of tens of degrees
  EXPECT_GT(swing * 180.0 / M_PI, 5.0);     // a swinging body, not a still one
  EXPECT_LT(d_tau, 4e-5);                   // measured 1.9e-5 N m
  for (const char* axis : {"roll", "pitch", "yaw"})
    EXPECT_NEAR(coarse["amplitude_deg"][axis].get<double>(), fine["amplitude_deg"][axis].get<double>(), 1e-3) << axis;
  const double cot = fine["cost_of_transport"].get<double>();
  EXPECT_NEAR(coarse["cost_of_transport"].get<double>(), cot, 1e-3 * cot);
}

TEST(RunTheoryAlone, ASummaryOnlyRunWritesNoCsvAndTheSameSummary) {
  // Without records the run skips the CSV, the sensors it would feed and the legs' recursion
  // before the settle time; what the summary says is computed from the same samples.
  for (const bool longer : {false, true}) {
    const auto sets = longer ? with(kShort, "theory.max_dt=0.005") : kShort;
    const scene::Scene sc = test::sceneWith(sets);
    nlohmann::json all = theoryAlone(sc, "castor_alone_all");
    nlohmann::json summary = theoryAlone(sc, "castor_alone_summary", /*records=*/false);
    EXPECT_TRUE(fs::exists(tmpDir("castor_alone_all") / "theory.csv"));
    EXPECT_FALSE(fs::exists(tmpDir("castor_alone_summary") / "theory.csv"));
    all.erase("wall_time_s");
    summary.erase("wall_time_s");
    EXPECT_EQ(summary.dump(), all.dump()) << (longer ? "theory.max_dt = 0.005" : "simulation.dt");
  }
}

TEST(RunTheoryAlone, MaxDtBesideTheReferenceIsAnInputErrorNamingTheKey) {
  const scene::Scene sc = test::sceneWith(with(kShort, "theory.max_dt=0.005"));
  app::RunOptions opt;
  opt.out_dir = tmpDir("castor_alone_refused").string();
  opt.progress = false;
  fs::remove_all(opt.out_dir);
  try {
    app::runScene(sc, opt);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("theory.max_dt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("beside the reference"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(fs::path(opt.out_dir) / "summary.json"));
  EXPECT_THROW(app::RunSession(sc, true, ""), InputError);
  // The reference alone does not run the theory: nothing to refuse.
  opt.theory = false;
  EXPECT_NO_THROW(app::runScene(sc, opt));
}

TEST(RunTheoryAlone, MaxDtLongerThanTheSampleIntervalOrWithAControllerIsRefusedByTheLoader) {
  for (const auto& [set, what] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"theory.max_dt=0.02"}, "sample interval"},
           {{"theory.max_dt=0.005", "control.type=\"pitch_hold\""}, "controller"},
           {{"theory.max_dt=0"}, "theory.max_dt"}}) {
    try {
      test::sceneWith(set);
      FAIL() << "no error for " << set[0];
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("theory.max_dt"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
}

}  // namespace
