// Tests plugin/src/app/run.cpp's RunSession (app/run_session.hpp): stepped in pieces and kept in
// memory it writes the bytes runScene streams; interrupting and diverging end it as runScene does.
#include "castor/app/run_session.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <unistd.h>

#include "castor/core/errors.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "reference/world_fixture.hpp"

using namespace castor;
namespace fs = std::filesystem;

namespace {

fs::path tmpDir(const std::string& name) { return fs::temp_directory_path() / (name + "_" + std::to_string(::getpid())); }

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Wall times and the run id are a run's own; everything else must match.
nlohmann::json withoutWallTimes(nlohmann::json j) {
  j.erase("run_id");
  for (const char* part : {"reference", "theory"})
    if (j.contains(part))
      for (const char* k : {"wall_time_s", "steps_per_second", "real_time_factor"}) j[part].erase(k);
  return j;
}

}  // namespace

TEST(RunSession, SteppedInMemoryWritesWhatRunSceneStreams) {
  const scene::Scene sc = test::sceneWith({"simulation.duration=3", "analysis.settle_time=1"}, "synchronous.toml");
  app::RunOptions opt;
  opt.out_dir = tmpDir("castor_session_stream").string();
  opt.progress = false;
  app::runScene(sc, opt);

  app::RunSession s(sc, true, "");
  std::size_t taken = 0;
  for (std::size_t n : {1u, 9u, 333u, 1000u, 5000u}) taken += s.advance(n);
  EXPECT_EQ(taken, 3000u);
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.referenceRows().rows(), 301u);
  ASSERT_NE(s.theoryRows(), nullptr);
  EXPECT_EQ(s.theoryRows()->rows(), 301u);
  EXPECT_EQ(s.finish().status, app::RunStatus::completed);
  const fs::path dir = tmpDir("castor_session_memory");
  s.write(dir.string());
  for (const char* f : {"reference.csv", "theory.csv"}) EXPECT_EQ(readAll(dir / f), readAll(fs::path(opt.out_dir) / f)) << f;
  EXPECT_EQ(withoutWallTimes(nlohmann::json::parse(readAll(dir / "summary.json"))),
            withoutWallTimes(nlohmann::json::parse(readAll(fs::path(opt.out_dir) / "summary.json"))));
  fs::remove_all(dir);
  fs::remove_all(opt.out_dir);
}

TEST(RunSession, InterruptKeepsTheLastStateAndEndsTheRun) {
  const scene::Scene sc = test::sceneWith({"simulation.duration=3", "analysis.settle_time=1"});
  app::RunSession s(sc, false, "");
  std::atomic<bool> stop{false};
  EXPECT_EQ(s.advance(1234, &stop), 1234u);
  stop = true;
  EXPECT_EQ(s.advance(10, &stop), 0u);
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.status(), app::RunStatus::interrupted);
  EXPECT_EQ(s.message(), "interrupted at t = 1.234 s");
  const app::RowTable& rows = s.referenceRows();
  EXPECT_EQ(rows.rows(), 125u);  // t = 0 ... 1.23 at 100 Hz, then the off-grid 1.234
  EXPECT_NEAR(rows.values[(rows.rows() - 1) * rows.columns.size()], 1.234, 1e-9);  // t is a sum of dt
  EXPECT_EQ(s.advance(10), 0u);
  s.finish();
  EXPECT_EQ(nlohmann::json::parse(s.summaryJson())["status"], "interrupted");
}

TEST(RunSession, FinishBeforeTheEndIsAnInterruptedRun) {
  const scene::Scene sc = test::sceneWith({"simulation.duration=3", "analysis.settle_time=1"});
  app::RunSession s(sc, true, "");
  s.advance(500);
  const app::RunResult& r = s.finish();
  EXPECT_EQ(r.status, app::RunStatus::interrupted);
  EXPECT_DOUBLE_EQ(r.simulated_s, 0.5);
  EXPECT_FALSE(r.comparison_table.empty());
  EXPECT_EQ(s.referenceRows().rows(), 51u);  // on the grid: no extra row
}

// The theory alone is a session too: stepped in pieces and kept in memory, with steps longer than
// simulation.dt (theory.max_dt), it writes the bytes runScene streams with --no-reference.
TEST(RunSession, TheTheoryAloneSteppedInMemoryWritesWhatRunSceneStreams) {
  const scene::Scene sc =
      test::sceneWith({"simulation.duration=3", "analysis.settle_time=1", "theory.max_dt=0.004"}, "synchronous.toml");
  app::RunOptions opt;
  opt.out_dir = tmpDir("castor_session_alone_stream").string();
  opt.progress = false;
  opt.reference = false;
  app::runScene(sc, opt);

  app::RunSession s(sc, app::SessionOptions{false, true, true});
  EXPECT_FALSE(s.hasReference());
  EXPECT_THROW(s.reference(), std::logic_error);
  for (std::size_t n : {1u, 9u, 333u, 5000u}) s.advance(n);
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.totalSteps(), 750u);  // 3 s in 4 ms steps
  ASSERT_NE(s.theoryRows(), nullptr);
  EXPECT_EQ(s.theoryRows()->rows(), 301u);  // the samples at 100 Hz, between the steps
  EXPECT_EQ(s.finish().status, app::RunStatus::completed);
  EXPECT_NEAR(s.time(), 3.0, 1e-12);  // a sum of 4 ms steps
  const fs::path dir = tmpDir("castor_session_alone_memory");
  s.write(dir.string());
  EXPECT_FALSE(fs::exists(dir / "reference.csv"));
  EXPECT_EQ(readAll(dir / "theory.csv"), readAll(fs::path(opt.out_dir) / "theory.csv"));
  EXPECT_EQ(withoutWallTimes(nlohmann::json::parse(readAll(dir / "summary.json"))),
            withoutWallTimes(nlohmann::json::parse(readAll(fs::path(opt.out_dir) / "summary.json"))));
  fs::remove_all(dir);
  fs::remove_all(opt.out_dir);
}

// runScene checks the scene before it touches the folder: a step the reference cannot take is
// refused and no folder is made.
TEST(RunSession, RunSceneChecksTheStepBeforeTheFolder) {
  const scene::Scene sc = test::sceneWith({"simulation.dt=0.01"});
  app::RunOptions opt;
  opt.out_dir = tmpDir("castor_session_refused").string();
  opt.progress = false;
  try {
    app::runScene(sc, opt);
    FAIL() << "a 10 ms step passed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "simulation.dt");
  }
  EXPECT_FALSE(fs::exists(opt.out_dir));
  EXPECT_THROW(app::RunSession(sc, true, ""), InputError);
}
