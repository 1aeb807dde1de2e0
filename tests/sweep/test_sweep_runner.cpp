// Tests for plugin/src/app/sweep_runner.cpp, through the real `castor sweep`: the runs are
// `castor run`s, resume after kill -9, SIGTERM, retries of crashed runs, diverged runs, shards,
// --collect and --plan.
#include "castor/app/sweep_runner.hpp"

#include "castor/app/sweep_command.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "sweep_fixture.hpp"

namespace castor::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::BackgroundChild;
using test::readFile;
using test::runChild;

class SweepRunnerTest : public test::SweepFixture {
 protected:
  test::ChildResult sweep(const std::vector<std::string>& args, double timeout_s = 120.0) {
    std::vector<std::string> argv = {CASTOR_BINARY, "sweep"};
    argv.insert(argv.end(), args.begin(), args.end());
    return runChild(argv, dir_.string(), timeout_s);
  }
  std::vector<std::map<std::string, std::string>> results(const std::string& file = "out/results.csv") {
    std::ifstream in(path(file));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> head;
    std::stringstream hs(line);
    for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
      std::map<std::string, std::string> row;
      std::stringstream ls(line);
      std::size_t i = 0;
      for (std::string c; std::getline(ls, c, ',') && i < head.size(); ++i) row[head[i]] = c;
      rows.push_back(row);
    }
    return rows;
  }
  json summary(const std::string& id) { return json::parse(readFile(path("out/runs/" + id + "/summary.json"))); }
  static std::vector<pid_t> childrenOf(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
    std::vector<pid_t> c;
    for (pid_t p; in >> p;) c.push_back(p);
    return c;
  }
  static bool waitFor(const std::function<bool()>& f, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      if (f()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
};

TEST_F(SweepRunnerTest, EachRunIsACastorRunOfTheSceneWithItsSets) {
  write("s.toml", "scene = \"short.toml\"\nkeep = \"all\"\n[grid]\n\"gait.frequency\" = [0.8, 1.2]\n");
  const auto r = sweep({"s.toml", "--out", "out", "-j", "2"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto rows = results();
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) EXPECT_EQ(row.at("status"), "completed");
  EXPECT_EQ(rows[1].at("gait.frequency"), "1.2");
  // The same run by hand: byte-identical data, the same summary but for wall times.
  const auto bare =
      runChild({CASTOR_BINARY, "run", "short.toml", "--out", "bare", "--set", "gait.frequency=1.2"}, dir_.string(), 60);
  ASSERT_EQ(bare.exit_status, 0) << bare.err;
  const std::string id = rows[1].at("id");
  for (const char* f : {"reference.csv", "theory.csv"})
    EXPECT_EQ(readFile(path("out/runs/" + id + "/" + f)), readFile(path(std::string("bare/") + f))) << f;
  json a = summary(id), b = json::parse(readFile(path("bare/summary.json")));
  for (json* j : {&a, &b}) j->erase("run_id");  // each run has its own
  for (json* j : {&a, &b})
    for (const char* k : {"reference", "theory"})
      for (const char* w : {"wall_time_s", "steps_per_second", "real_time_factor"}) (*j)[k].erase(w);
  EXPECT_EQ(a, b);
  EXPECT_EQ(rows[1].at("ref_pitch_pp_deg"), tomlNumber(b["reference"]["amplitude_deg"]["pitch"].get<double>()));
  EXPECT_EQ(rows[1].at("run_dir"), "out/runs/" + id);
}

TEST_F(SweepRunnerTest, KeepSummaryDropsTheCsvsAndTheoryOnlyRunsNoReference) {
  write("s.toml", "scene = \"short.toml\"\nsimulators = \"theory\"\n[grid]\n\"gait.frequency\" = [1.0]\n");
  ASSERT_EQ(sweep({"s.toml", "--out", "out"}).exit_status, 0);
  const auto rows = results();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_FALSE(fs::exists(path("out/runs/" + rows[0].at("id") + "/theory.csv")));
  EXPECT_FALSE(fs::exists(path("out/runs/" + rows[0].at("id") + "/reference.csv")));
  EXPECT_TRUE(fs::exists(path("out/runs/" + rows[0].at("id") + "/summary.json")));
  EXPECT_EQ(rows[0].at("ref_pitch_pp_deg"), "");
  EXPECT_NE(rows[0].at("theory_pitch_pp_deg"), "");
  EXPECT_FALSE(summary(rows[0].at("id")).contains("reference"));
}

TEST_F(SweepRunnerTest, ResumeAfterKill9RedoesOnlyTheUnfinishedRuns) {
  duration_ = "4.0";
  SetUp();
  write("s.toml", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4]\n");
  const auto plan = sweep({"s.toml", "--out", "out", "--plan"});
  std::vector<std::string> ids;
  std::stringstream ps(plan.out);
  for (std::string line; std::getline(ps, line);) ids.push_back(line.substr(0, 32));
  ASSERT_EQ(ids.size(), 8u);
  auto finished = [&] {
    std::vector<std::string> f;
    for (const auto& id : ids) {
      std::ifstream in(path("out/runs/" + id + "/summary.json"));
      if (in && json::parse(in).value("status", "") == "completed") f.push_back(id);
    }
    return f;
  };
  {
    BackgroundChild c({CASTOR_BINARY, "sweep", "s.toml", "--out", "out", "-j", "1"}, dir_.string(), path("o1"), path("e1"));
    ASSERT_TRUE(waitFor([&] { return finished().size() >= 2; }, 90)) << readFile(path("e1"));
    c.signal(SIGKILL);
    c.wait(10);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the run in flight dies with the sweep
  const auto done = finished();
  ASSERT_LT(done.size(), 8u) << "the sweep finished before it was killed; make the runs longer";
  std::map<std::string, fs::file_time_type> stamp;
  for (const auto& id : done) stamp[id] = fs::last_write_time(path("out/runs/" + id + "/summary.json"));
  const auto r = sweep({"s.toml", "--out", "out", "-j", "2"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("(" + std::to_string(done.size()) + " already done, " + std::to_string(8 - done.size()) + " completed"),
            std::string::npos)
      << r.out;
  std::size_t redone = 0;
  for (const auto& id : ids) {
    if (stamp.count(id))
      EXPECT_EQ(fs::last_write_time(path("out/runs/" + id + "/summary.json")), stamp[id]) << id << " was run again";
    else
      ++redone;
  }
  EXPECT_EQ(redone, 8 - done.size());
  EXPECT_EQ(finished().size(), 8u);
  EXPECT_EQ(results().size(), 8u);
}

TEST_F(SweepRunnerTest, SigtermStopsTheRunsInFlightCleanlyAndKeepsATable) {
  duration_ = "300.0";
  SetUp();
  write("s.toml", "scene = \"short.toml\"\nkeep = \"all\"\n[grid]\n\"gait.frequency\" = [0.8, 1.0, 1.2]\n");
  BackgroundChild c({CASTOR_BINARY, "sweep", "s.toml", "--out", "out", "-j", "2"}, dir_.string(), path("o"), path("e"));
  ASSERT_TRUE(waitFor([&] { return childrenOf(c.pid()).size() == 2; }, 30));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  c.signal(SIGTERM);
  const auto r = c.wait(30);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_status, 130) << readFile(path("e"));
  const auto rows = results();
  ASSERT_EQ(rows.size(), 2u);  // the third never started
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "interrupted");
    EXPECT_NE(row.at("message").find("interrupted at t ="), std::string::npos);
    EXPECT_TRUE(fs::exists(path(row.at("run_dir") + "/reference.csv")));  // complete files, as castor run leaves them
  }
}

TEST_F(SweepRunnerTest, ADivergedRunIsAResultNotRetried) {
  write("s.toml", "scene = \"short.toml\"\n[grid]\n\"limits.max_speed\" = [0.001, 10.0]\n");
  const auto r = sweep({"s.toml", "--out", "out"});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("1 completed, 1 diverged, 0 failed, 0 interrupted; 0 retried"), std::string::npos) << r.out;
  const auto rows = results();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("status"), "diverged");
  EXPECT_NE(rows[0].at("message").find("diverged at t ="), std::string::npos);
  EXPECT_EQ(sweep({"s.toml", "--out", "out"}).out.find("2 already done") != std::string::npos, true);
}

TEST_F(SweepRunnerTest, AKilledRunIsRetriedOnceThenFailedWithItsMessage) {
  duration_ = "300.0";
  SetUp();
  write("s.toml", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0]\n");
  BackgroundChild c({CASTOR_BINARY, "sweep", "s.toml", "--out", "out", "-j", "1"}, dir_.string(), path("o"), path("e"));
  pid_t first = 0;
  ASSERT_TRUE(waitFor(
      [&] {
        auto k = childrenOf(c.pid());
        return !k.empty() && (first = k[0]) > 0;
      },
      30));
  kill(first, SIGKILL);
  pid_t second = 0;
  ASSERT_TRUE(waitFor(
      [&] {
        auto k = childrenOf(c.pid());
        return !k.empty() && k[0] != first && (second = k[0]) > 0;
      },
      30));
  kill(second, SIGKILL);
  const auto r = c.wait(30);
  EXPECT_EQ(r.exit_status, kExitSweepRunsFailed);  // "some runs failed", not an internal error
  EXPECT_NE(readFile(path("e")).find("1 run failed (runs/<id>/failed.json and results.csv say why); exit status 6"),
            std::string::npos)
      << readFile(path("e"));
  const std::string out = readFile(path("o"));
  EXPECT_NE(out.find("1 failed, 0 interrupted; 1 retried"), std::string::npos) << out;
  const auto rows = results();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("status"), "failed");
  EXPECT_NE(rows[0].at("message").find("killed by signal 9"), std::string::npos) << rows[0].at("message");
  EXPECT_NE(rows[0].at("message").find("after a retry"), std::string::npos);
}

TEST_F(SweepRunnerTest, ARunKilledOnceIsRetriedAndCompletes) {
  duration_ = "20.0";
  SetUp();
  write("s.toml", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0]\n");
  BackgroundChild c({CASTOR_BINARY, "sweep", "s.toml", "--out", "out", "-j", "1"}, dir_.string(), path("o"), path("e"));
  pid_t first = 0;
  ASSERT_TRUE(waitFor(
      [&] {
        auto k = childrenOf(c.pid());
        return !k.empty() && (first = k[0]) > 0;
      },
      30));
  kill(first, SIGKILL);
  const auto r = c.wait(120);
  EXPECT_EQ(r.exit_status, 0) << readFile(path("e"));
  EXPECT_NE(readFile(path("o")).find("1 completed, 0 diverged, 0 failed, 0 interrupted; 1 retried"), std::string::npos)
      << readFile(path("o"));
}

TEST_F(SweepRunnerTest, ShardsRunDisjointPartsAndCollectRebuildsTheTable) {
  write("s.toml",
        "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [0.8, 1.0, 1.2]\n\"gait.power_stroke_fraction\" = [0.4, 0.5]\n");
  ASSERT_EQ(sweep({"s.toml", "--out", "out", "--shard", "0/2"}).exit_status, 0);
  EXPECT_EQ(results("out/results.shard-0-of-2.csv").size(), 3u);
  EXPECT_EQ(fs::exists(path("out/results.csv")), false);
  const auto partial = sweep({"s.toml", "--out", "out", "--collect"});
  EXPECT_NE(partial.out.find("(3 runs; 3 without a result yet)"), std::string::npos) << partial.out;
  const auto second = sweep({"s.toml", "--out", "out", "--shard", "1/2"});
  ASSERT_EQ(second.exit_status, 0);
  EXPECT_NE(second.out.find("(0 already done, 3 completed"), std::string::npos) << second.out;  // none of shard 0's runs
  ASSERT_EQ(sweep({"s.toml", "--out", "out", "--collect"}).exit_status, 0);
  const auto rows = results();
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& row : rows) EXPECT_EQ(row.at("status"), "completed");
  // A local sweep over the same folder finds everything done and writes the same table.
  const std::string collected = readFile(path("out/results.csv"));
  const auto again = sweep({"s.toml", "--out", "out"});
  EXPECT_NE(again.out.find("(6 already done, 0 completed"), std::string::npos) << again.out;
  EXPECT_EQ(readFile(path("out/results.csv")), collected);
}

TEST_F(SweepRunnerTest, PlanValidatesAndPrintsEveryRunWithoutRunningAny) {
  write("s.toml",
        "scene = \"short.toml\"\nsimulators = \"reference\"\n[grid]\n\"gait.frequency\" = [0.8, 1.2]\n\"fluid.current\" = [[0.1, "
        "0.0, 0.0]]\n");
  const auto r = sweep({"s.toml", "--out", "out", "--plan"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  std::stringstream ps(r.out);
  std::vector<std::string> lines;
  for (std::string l; std::getline(ps, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("\tcastor run short.toml --out out/runs/" + lines[0].substr(0, 32) +
                          " --set 'fluid.current=[0.1,0.0,0.0]' --set gait.frequency=0.8 --no-theory"),
            std::string::npos)
      << lines[0];
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(SweepRunnerTest, ABadSweepFileExits2NamingFileAndKeyBeforeAnythingRuns) {
  write("s.toml", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0, 0.0]\n");
  const auto r = sweep({"s.toml", "--out", "out"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("castor: s.toml: run "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gait.frequency = 0.0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
  const auto shard = sweep({"s.toml", "--shard", "2/2"});
  EXPECT_EQ(shard.exit_status, 2);
  EXPECT_NE(shard.err.find("--shard 2/2"), std::string::npos) << shard.err;
}

// A resume redoes the runs whose result no longer answers the sweep, says how many and why, and
// keeps the others.
class SweepResumeTest : public SweepRunnerTest {
 protected:
  std::map<std::string, std::string> speeds(const char* column) {
    std::map<std::string, std::string> s;
    for (const auto& row : results()) s[row.at("gait.frequency")] = row.at(column);
    return s;
  }
};

TEST_F(SweepResumeTest, AfterTheSceneChangesEveryRunIsRedone) {
  write("s.toml", "scene = \"short.toml\"\nsimulators = \"theory\"\n[grid]\n\"gait.frequency\" = [0.8, 1.0, 1.2]\n");
  ASSERT_EQ(sweep({"s.toml", "--out", "out"}).exit_status, 0);
  const auto still = speeds("theory_mean_speed_mps");
  write("short.toml", readFile(path("short.toml")) + "[fluid]\ncurrent = [0.3, 0.0, 0.0]\n");
  const auto r = sweep({"s.toml", "--out", "out"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("(0 already done, 3 completed"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("castor sweep: redid 3 runs whose folder were not a result any more: changed since it ran: short.toml"),
            std::string::npos)
      << r.err;
  // The same as a fresh folder gives.
  ASSERT_EQ(sweep({"s.toml", "--out", "fresh"}).exit_status, 0);
  const auto now = speeds("theory_mean_speed_mps");
  for (const auto& [f, v] : now) EXPECT_NE(v, still.at(f)) << f;
  std::map<std::string, std::string> fresh;
  {
    const auto rows = results("fresh/results.csv");
    for (const auto& row : rows) fresh[row.at("gait.frequency")] = row.at("theory_mean_speed_mps");
  }
  EXPECT_EQ(now, fresh);
  // And again: nothing to redo.
  EXPECT_NE(sweep({"s.toml", "--out", "out"}).out.find("(3 already done, 0 completed"), std::string::npos);
}

TEST_F(SweepResumeTest, AfterTheSimulatorsChangeEveryRunIsRedoneWithTheReference) {
  write("s.toml", "scene = \"short.toml\"\nsimulators = \"theory\"\n[grid]\n\"gait.frequency\" = [0.8, 1.0, 1.2]\n");
  ASSERT_EQ(sweep({"s.toml", "--out", "out"}).exit_status, 0);
  write("s.toml", "scene = \"short.toml\"\nsimulators = \"both\"\n[grid]\n\"gait.frequency\" = [0.8, 1.0, 1.2]\n");
  const auto r = sweep({"s.toml", "--out", "out"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("(0 already done, 3 completed"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("changed since it ran: simulators (theory -> both)"), std::string::npos) << r.err;
  for (const auto& [f, v] : speeds("ref_mean_speed_mps")) EXPECT_NE(v, "") << f;
}

TEST_F(SweepResumeTest, ARunWhoseFileWasTruncatedIsRedoneAndTheOthersAreNot) {
  write("s.toml", "scene = \"short.toml\"\nkeep = \"all\"\n[grid]\n\"gait.frequency\" = [0.8, 1.0, 1.2]\n");
  ASSERT_EQ(sweep({"s.toml", "--out", "out", "-j", "2"}).exit_status, 0);
  const auto rows = results();
  ASSERT_EQ(rows.size(), 3u);
  const std::string cut = path(rows[1].at("run_dir") + "/reference.csv");
  const std::string text = readFile(cut);
  std::ofstream(cut, std::ios::trunc) << text.substr(0, text.size() / 2);
  std::map<std::string, fs::file_time_type> stamp;
  for (const auto& row : rows) stamp[row.at("id")] = fs::last_write_time(path(row.at("run_dir") + "/summary.json"));
  const auto r = sweep({"s.toml", "--out", "out"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("(2 already done, 1 completed"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("redid 1 run whose folder was not a result any more: its files no longer match its summary (castor "
                       "check: reference.csv: "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("(truncated?))"), std::string::npos) << r.err;
  for (const auto& row : rows)
    if (row.at("id") == rows[1].at("id"))
      EXPECT_NE(fs::last_write_time(path(row.at("run_dir") + "/summary.json")), stamp[row.at("id")]);
    else
      EXPECT_EQ(fs::last_write_time(path(row.at("run_dir") + "/summary.json")), stamp[row.at("id")]) << row.at("id");
  EXPECT_EQ(readFile(cut), text);  // the same run again: the same data, whole
  const auto check = runChild({CASTOR_BINARY, "check", rows[1].at("run_dir")}, dir_.string(), 30);
  EXPECT_EQ(check.exit_status, 0) << check.out;
}

TEST_F(SweepResumeTest, KeepSummaryLeavesFoldersThatCastorCheckFindsWhole) {
  write("s.toml", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0]\n");
  ASSERT_EQ(sweep({"s.toml", "--out", "out"}).exit_status, 0);
  const auto rows = results();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_FALSE(fs::exists(path(rows[0].at("run_dir") + "/reference.csv")));
  const auto check = runChild({CASTOR_BINARY, "check", rows[0].at("run_dir")}, dir_.string(), 30);
  EXPECT_EQ(check.exit_status, 0) << check.out;
  EXPECT_TRUE(fs::exists(path(rows[0].at("run_dir") + "/identity.json")));
}

// A second sweep into a folder a sweep is using is refused naming it, and touches no run.
TEST_F(SweepRunnerTest, ASecondSweepIntoTheSameFolderIsRefused) {
  duration_ = "300.0";
  SetUp();
  write("s.toml", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [0.8, 1.0]\n");
  fs::create_directories(path("out"));
  BackgroundChild c({CASTOR_BINARY, "sweep", "s.toml", "--out", "out", "-j", "1"}, dir_.string(), path("o"), path("e"));
  ASSERT_TRUE(waitFor([&] { return childrenOf(c.pid()).size() == 1; }, 60)) << readFile(path("e"));
  const auto second = sweep({"s.toml", "--out", "out", "-j", "1"});
  EXPECT_EQ(second.exit_status, 2);
  EXPECT_NE(second.err.find("castor: out: --out: the folder is in use by process " + std::to_string(c.pid()) +
                            " (castor sweep s.toml); wait for it to finish or choose another folder"),
            std::string::npos)
      << second.err;
  c.signal(SIGTERM);
  const auto r = c.wait(30);
  EXPECT_EQ(r.exit_status, 130);
  for (const auto& e : fs::directory_iterator(path("out/runs"))) EXPECT_FALSE(fs::exists(e.path() / "failed.json")) << e.path();
}

TEST_F(SweepRunnerTest, JobsOutsideTheirBoundsAreRefused) {
  write("s.toml", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0]\n");
  for (const char* j : {"-1", "100000"}) {
    const auto r = sweep({"s.toml", "--out", "out", "-j", j});
    EXPECT_EQ(r.exit_status, 2) << j;
    EXPECT_NE(r.err.find(std::string("castor: -j ") + j + ": expected 1 to " + std::to_string(maxSweepJobs()) + " runs at once"),
              std::string::npos)
        << r.err;
  }
  EXPECT_FALSE(fs::exists(path("out")));
}

}  // namespace
}  // namespace castor::app
