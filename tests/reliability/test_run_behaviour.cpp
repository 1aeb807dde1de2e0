// Tests: how a run ends (plugin/src/app/run.cpp, tools/castor_main.cpp, io/csv_writer.cpp), through
// the real binary: determinism, divergence, SIGINT/SIGTERM, and write-then-rename under SIGKILL.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "child_process.hpp"

namespace fs = std::filesystem;
using castor::test::BackgroundChild;
using castor::test::castorRun;
using castor::test::ChildResult;
using castor::test::readFile;
using castor::test::runChild;
using nlohmann::json;

namespace {

constexpr int kExitDiverged = 3, kExitInterrupted = 130;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("castor_run_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  return d;
}

// reference.csv read back strictly: a header, then rows of exactly as many numbers, each parsed
// completely, each line ended by a newline.
struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::string problem;  // empty if the file is complete and readable
  std::size_t col(const std::string& name) const {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  }
};

Csv readCsv(const fs::path& path) {
  Csv csv;
  const std::string text = readFile(path.string());
  if (text.empty() || text.back() != '\n') {
    csv.problem = "empty or not ended by a newline";
    return csv;
  }
  std::stringstream ss(text);
  std::string line;
  std::getline(ss, line);
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) csv.columns.push_back(c);
  for (int n = 2; std::getline(ss, line); ++n) {
    std::vector<double> row;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) {
      char* end = nullptr;
      row.push_back(std::strtod(cell.c_str(), &end));
      if (cell.empty() || *end != '\0') csv.problem = "line " + std::to_string(n) + ": '" + cell + "' is not a number";
    }
    if (row.size() != csv.columns.size())
      csv.problem = "line " + std::to_string(n) + " has " + std::to_string(row.size()) + " fields, expected " +
                    std::to_string(csv.columns.size());
    csv.rows.push_back(row);
  }
  return csv;
}

json readJson(const fs::path& path) { return json::parse(readFile(path.string())); }

// The number after "t = " in a message.
double timeIn(const std::string& message) {
  const auto at = message.find("t = ");
  return at == std::string::npos ? NAN : std::stod(message.substr(at + 4));
}

// Every row strictly later than the one before: nothing was written twice or out of order.
void expectIncreasingTime(const Csv& csv) {
  for (std::size_t i = 1; i < csv.rows.size(); ++i) ASSERT_GT(csv.rows[i][0], csv.rows[i - 1][0]) << "row " << i;
}

TEST(Determinism, SameSceneTwiceGivesByteIdenticalOutputs) {
  const std::vector<std::string> sets{"simulation.duration=2", "analysis.settle_time=1"};
  const fs::path a = freshDir("det_a"), b = freshDir("det_b");
  for (const fs::path& out : {a, b}) {
    const ChildResult r = runChild(castorRun("alternate.toml", out, sets), "", 300.0);
    ASSERT_EQ(r.exit_status, 0) << r.err;
  }
  const std::string csv_a = readFile((a / "reference.csv").string());
  ASSERT_GT(csv_a.size(), 10000u);
  EXPECT_TRUE(csv_a == readFile((b / "reference.csv").string())) << "reference.csv differs between two runs of one scene";
  EXPECT_TRUE(readFile((a / "theory.csv").string()) == readFile((b / "theory.csv").string()))
      << "theory.csv differs between two runs of one scene";
  // The summary too, but for what the wall clock measures.
  json sa = readJson(a / "summary.json"), sb = readJson(b / "summary.json");
  for (json* s : {&sa, &sb})
    for (const char* part : {"reference", "theory"})
      for (const char* k : {"wall_time_s", "steps_per_second", "real_time_factor"}) s->at(part).erase(k);
  EXPECT_NE(sa.at("run_id"), sb.at("run_id"));  // two runs; the files they record are the same bytes
  sa.erase("run_id");
  sb.erase("run_id");
  EXPECT_EQ(sa, sb);
}

// Diverged runs: exit status 3, a message naming the quantity and the time, the data up to that
// step kept and complete, summary.json saying so.
struct DivergenceCase {
  const char* name;
  std::vector<std::string> sets;
  const char* quantity;  // what the message must name
};

void PrintTo(const DivergenceCase& c, std::ostream* os) { *os << c.name; }

class Divergence : public testing::TestWithParam<DivergenceCase> {};

TEST_P(Divergence, StopsAtTheStepAndKeepsTheData) {
  const DivergenceCase& c = GetParam();
  const fs::path out = freshDir(std::string("div_") + c.name);
  std::vector<std::string> sets = c.sets;
  sets.insert(sets.end(), {"simulation.duration=20", "analysis.settle_time=1", "output.sample_rate=1000"});
  const ChildResult r = runChild(castorRun("alternate.toml", out, sets), "", 300.0);
  ASSERT_EQ(r.exit_status, kExitDiverged) << r.err;
  EXPECT_NE(r.err.find("diverged at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.quantity), std::string::npos) << r.err;

  const json summary = readJson(out / "summary.json");
  EXPECT_EQ(summary.at("status"), "diverged");
  const std::string message = summary.at("message");
  EXPECT_NE(message.find(c.quantity), std::string::npos) << message;
  const double t_stop = summary.at("simulated_time_s");
  EXPECT_NEAR(timeIn(message), t_stop, 1e-3 * std::max(1.0, t_stop));
  EXPECT_LT(t_stop, 20.0);

  const Csv csv = readCsv(out / "reference.csv");
  ASSERT_EQ(csv.problem, "");
  ASSERT_GE(csv.rows.size(), 2u);
  expectIncreasingTime(csv);
  // One row per step (sample_rate = 1/dt) up to and including the step that diverged.
  EXPECT_DOUBLE_EQ(csv.rows.back()[0], t_stop);
  EXPECT_EQ(csv.rows.size(), static_cast<std::size_t>(std::llround(t_stop / 1e-3)) + 1);
}

// The body's speed is |(u, v, w)|; with a speed limit, every row but the last is below it.
TEST(Divergence, SpeedLimitStopsAtTheFirstStepAboveIt) {
  const fs::path out = freshDir("div_first_step");
  const double limit_mps = 0.05;
  const ChildResult r = runChild(castorRun("alternate.toml", out,
                                           {"limits.max_speed=" + std::to_string(limit_mps), "simulation.duration=20",
                                            "analysis.settle_time=1", "output.sample_rate=1000"}),
                                 "", 300.0);
  ASSERT_EQ(r.exit_status, kExitDiverged) << r.err;
  const Csv csv = readCsv(out / "reference.csv");
  ASSERT_EQ(csv.problem, "");
  const std::size_t u = csv.col("u"), v = csv.col("v"), w = csv.col("w");
  ASSERT_LT(w, csv.columns.size());
  auto speed = [&](const std::vector<double>& row) { return std::sqrt(row[u] * row[u] + row[v] * row[v] + row[w] * row[w]); };
  for (std::size_t i = 0; i + 1 < csv.rows.size(); ++i) ASSERT_LE(speed(csv.rows[i]), limit_mps) << "row " << i;
  EXPECT_GT(speed(csv.rows.back()), limit_mps);
}

INSTANTIATE_TEST_SUITE_P(
    Runs, Divergence,
    testing::Values(DivergenceCase{"absurd_tow_force",
                                   {"body.tow_force=[10000.0, 0.0, 0.0]", "limits.max_tracking_error=3.0"},
                                   "the body's speed"},
                    DivergenceCase{"tiny_speed_limit", {"limits.max_speed=0.05"}, "limits.max_speed"},
                    DivergenceCase{"tiny_tracking_limit", {"limits.max_tracking_error=1.0e-6"}, "tracking error"},
                    DivergenceCase{"tiny_angular_limit", {"limits.max_angular_speed=0.01"}, "angular speed"}),
    [](const testing::TestParamInfo<DivergenceCase>& i) { return std::string(i.param.name); });

// The reference.csv.partial a run is writing in its staging folder, out/.incoming-<run id>/; ""
// if there is none.
fs::path stagedPartial(const fs::path& out) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec))
    if (e.path().filename().string().rfind(".incoming-", 0) == 0 && fs::exists(e.path() / "reference.csv.partial", ec))
      return e.path() / "reference.csv.partial";
  return {};
}

// Starts a long run and waits until it has written rows (under the .partial name, staged).
std::unique_ptr<BackgroundChild> startLongRun(const fs::path& out, bool ignore_sigint = false) {
  fs::create_directories(out.parent_path());
  auto child = std::make_unique<BackgroundChild>(castorRun("alternate.toml", out, {"simulation.duration=3600"}), "",
                                                 (out.string() + ".stdout"), (out.string() + ".stderr"), ignore_sigint);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline) {
    const fs::path partial = stagedPartial(out);
    if (!partial.empty() && fs::file_size(partial, ec) > 200000 && !ec) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return child;
}

class Interrupt : public testing::TestWithParam<int> {};

TEST_P(Interrupt, StopsCleanlyWithCompleteDataAndSaysWhen) {
  const int sig = GetParam();
  const fs::path out = freshDir(std::string("sig_") + strsignal(sig));
  auto child = startLongRun(out);
  ASSERT_FALSE(stagedPartial(out).empty()) << "the run did not start writing: " << readFile(out.string() + ".stderr");
  // Write then rename: while running, nothing is under the final names.
  EXPECT_FALSE(fs::exists(out / "reference.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  child->signal(sig);
  const ChildResult r = child->wait(60.0);
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.signal, 0) << "killed by the signal instead of stopping cleanly";
  EXPECT_EQ(r.exit_status, kExitInterrupted) << readFile(out.string() + ".stderr");
  EXPECT_NE(readFile(out.string() + ".stderr").find("interrupted at t = "), std::string::npos);

  EXPECT_TRUE(stagedPartial(out).empty());
  EXPECT_FALSE(fs::exists(out / "summary.json.partial"));
  const Csv csv = readCsv(out / "reference.csv");
  ASSERT_EQ(csv.problem, "");
  ASSERT_GT(csv.rows.size(), 100u);
  expectIncreasingTime(csv);
  const json summary = readJson(out / "summary.json");
  EXPECT_EQ(summary.at("status"), "interrupted");
  // Each simulator's own status is as honest as the run's: the theory did not complete either.
  EXPECT_EQ(summary.at("theory").at("status"), "interrupted");
  const double t_stop = summary.at("simulated_time_s");
  EXPECT_GT(t_stop, 0.0);
  EXPECT_LT(t_stop, 3600.0);
  EXPECT_NEAR(timeIn(summary.at("message")), t_stop, 1e-3 * std::max(1.0, t_stop));
  // The last state computed is the last row.
  EXPECT_DOUBLE_EQ(csv.rows.back()[0], t_stop);
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, testing::Values(SIGINT, SIGTERM), [](const testing::TestParamInfo<int>& i) {
  return std::string(i.param == SIGINT ? "SIGINT" : "SIGTERM");
});

// A SIGINT ignored when castor started (a script's background job, nohup) stays ignored, as the
// shell meant; SIGTERM still stops the run cleanly.
TEST(InterruptIgnored, InheritedIgnoredSigintIsRespectedSigtermStillStops) {
  const fs::path out = freshDir("sigint_ignored");
  auto child = startLongRun(out, true);
  ASSERT_FALSE(stagedPartial(out).empty());
  child->signal(SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_TRUE(child->running()) << "stopped by a SIGINT it was started ignoring";
  child->signal(SIGTERM);
  const ChildResult r = child->wait(60.0);
  EXPECT_EQ(r.exit_status, kExitInterrupted) << readFile(out.string() + ".stderr");
  EXPECT_EQ(readJson(out / "summary.json").at("status"), "interrupted");
}

// A run that is killed outright (no chance to clean up) leaves no file of its own under a final
// name, and the previous run's files are still there, whole and unchanged (the run writes into
// its staging folder; test_run_folder.cpp has what castor check and the next run make of it).
TEST(WriteThenRename, KilledRunLeavesNoFileUnderAFinalName) {
  const fs::path out = freshDir("sigkill");
  ASSERT_EQ(
      runChild(castorRun("alternate.toml", out, {"simulation.duration=0.5", "analysis.settle_time=0"}), "", 300.0).exit_status,
      0);
  const std::string reference = readFile((out / "reference.csv").string()), summary = readFile((out / "summary.json").string());
  ASSERT_FALSE(reference.empty());
  auto child = startLongRun(out);
  ASSERT_FALSE(stagedPartial(out).empty());
  child->signal(SIGKILL);
  const ChildResult r = child->wait(60.0);
  EXPECT_EQ(r.signal, SIGKILL);
  EXPECT_TRUE(readFile((out / "reference.csv").string()) == reference) << "the previous run's reference.csv changed";
  EXPECT_TRUE(readFile((out / "summary.json").string()) == summary) << "the previous run's summary.json changed";
  EXPECT_FALSE(fs::exists(out / "reference.csv.partial"));
  EXPECT_FALSE(stagedPartial(out).empty());
}

}  // namespace
