// Tests: run folders through the real binary (plugin/src/io/run_folder.cpp, io/folder_lock.cpp,
// app/check_run.cpp, the run, render and check commands in tools/castor_main.cpp, and
// tools/plot_run.py): one run per folder at a time, a folder that is one run or says it is not,
// and write errors that say why.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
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

constexpr int kExitInput = 2, kExitWriteFailed = 4;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("castor_folder_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

ChildResult check(const fs::path& dir) { return runChild({CASTOR_BINARY, "check", dir.string()}, "", 120.0); }

json readJson(const fs::path& path) { return json::parse(readFile(path.string())); }

// Largest |value| in one column of a castor CSV.
double maxAbsColumn(const fs::path& csv, const std::string& column) {
  std::stringstream ss(readFile(csv.string()));
  std::string line;
  std::getline(ss, line);
  std::stringstream hs(line);
  int index = -1, i = 0;
  for (std::string c; std::getline(hs, c, ','); ++i)
    if (c == column) index = i;
  if (index < 0) return NAN;
  double m = 0.0;
  while (std::getline(ss, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (int k = 0; k <= index; ++k) std::getline(ls, cell, ',');
    m = std::max(m, std::fabs(std::stod(cell)));
  }
  return m;
}

// The staging folder a run is writing (out/.incoming-<id>/), "" if none.
fs::path stagingDir(const fs::path& out) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec))
    if (e.path().filename().string().rfind(".incoming-", 0) == 0) return e.path();
  return {};
}

// Waits until the run has taken the folder's lock and written its first rows.
bool waitForRows(const fs::path& out, BackgroundChild& child) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline && child.running()) {
    const fs::path s = stagingDir(out);
    if (!s.empty() && fs::exists(s / "reference.csv.partial", ec) && fs::file_size(s / "reference.csv.partial", ec) > 100000)
      return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

const std::vector<std::string> kShort{"simulation.duration=1", "analysis.settle_time=0.5"};

// Two runs started at once into one folder, a different gait each: one takes the folder, the
// other is refused at once naming the folder and the process that has it. The folder is then
// wholly the winner's: synchronous paddling keeps roll at 0 by symmetry in both simulators,
// alternate paddling does not, so a file of the other run would show.
TEST(OneRunPerFolder, TwoConcurrentRunsOneProceedsTheOtherExits2NamingTheFolderAndTheHolder) {
  const fs::path out = freshDir("concurrent");
  const std::vector<std::string> sets{"simulation.duration=30", "analysis.settle_time=1"};
  BackgroundChild a(castorRun("alternate.toml", out, sets), "", out.string() + ".a.out", out.string() + ".a.err");
  BackgroundChild b(castorRun("synchronous.toml", out, sets), "", out.string() + ".b.out", out.string() + ".b.err");
  const ChildResult ra = a.wait(300.0), rb = b.wait(300.0);
  const std::string ea = readFile(out.string() + ".a.err"), eb = readFile(out.string() + ".b.err");
  ASSERT_TRUE((ra.exit_status == 0 && rb.exit_status == kExitInput) || (rb.exit_status == 0 && ra.exit_status == kExitInput))
      << "alternate: " << ra.exit_status << " " << ea << "\nsynchronous: " << rb.exit_status << " " << eb;
  const bool alternate_won = ra.exit_status == 0;
  const std::string& loser_err = alternate_won ? eb : ea;
  const pid_t winner = alternate_won ? a.pid() : b.pid();
  EXPECT_NE(loser_err.find(out.string()), std::string::npos) << loser_err;
  EXPECT_NE(loser_err.find("in use by process " + std::to_string(winner)), std::string::npos) << loser_err;
  EXPECT_NE(loser_err.find(alternate_won ? "alternate.toml" : "synchronous.toml"), std::string::npos) << loser_err;

  const ChildResult c = check(out);
  EXPECT_EQ(c.exit_status, 0) << c.out << c.err;
  const json summary = readJson(out / "summary.json");
  const std::string winner_scene = alternate_won ? "alternate.toml" : "synchronous.toml";
  EXPECT_NE(summary.at("scene_file").get<std::string>().find(winner_scene), std::string::npos);
  for (const char* f : {"reference.csv", "theory.csv"}) {
    const double roll = maxAbsColumn(out / f, "roll");
    if (alternate_won)
      EXPECT_GT(roll, 1e-3) << f << " is not the alternate run's";
    else
      EXPECT_LT(roll, 1e-9) << f << " is not the synchronous run's";
  }
  EXPECT_TRUE(stagingDir(out).empty());
}

// The kernel drops a flock when its holder dies: a run killed with SIGKILL while holding the
// folder does not keep the next one out, though its pid is still written in the lock file.
// Meanwhile the folder says it is incomplete, and the run before the killed one is still whole.
TEST(OneRunPerFolder, AStaleLockOfAKilledRunDoesNotBlockAndCheckSaysIncomplete) {
  const fs::path out = freshDir("stale");
  ASSERT_EQ(runChild(castorRun("alternate.toml", out, kShort), "", 300.0).exit_status, 0);
  const std::string previous_id = readJson(out / "summary.json").at("run_id");
  BackgroundChild killed(castorRun("alternate.toml", out, {"simulation.duration=3600"}), "", out.string() + ".out",
                         out.string() + ".err");
  ASSERT_TRUE(waitForRows(out, killed)) << readFile(out.string() + ".err");
  EXPECT_EQ(readFile((out / ".castor.lock").string()).rfind(std::to_string(killed.pid()) + "\n", 0), 0u);
  // While it runs, a second run is refused, and castor check says the folder is being written.
  const ChildResult refused = runChild(castorRun("alternate.toml", out, kShort), "", 300.0);
  EXPECT_EQ(refused.exit_status, kExitInput) << refused.err;
  EXPECT_NE(refused.err.find("in use by process " + std::to_string(killed.pid())), std::string::npos) << refused.err;
  const ChildResult busy = check(out);
  EXPECT_EQ(busy.exit_status, 1);
  EXPECT_NE(busy.out.find("in use by process " + std::to_string(killed.pid())), std::string::npos) << busy.out;

  killed.signal(SIGKILL);
  EXPECT_EQ(killed.wait(60.0).signal, SIGKILL);
  EXPECT_EQ(readFile((out / ".castor.lock").string()).rfind(std::to_string(killed.pid()) + "\n", 0), 0u)
      << "the stale record stays";
  const ChildResult incomplete = check(out);
  EXPECT_EQ(incomplete.exit_status, 1) << incomplete.out << incomplete.err;
  EXPECT_NE(incomplete.out.find("incomplete"), std::string::npos) << incomplete.out;
  EXPECT_NE(incomplete.out.find("the files in place are run " + previous_id + "'s and match"), std::string::npos)
      << incomplete.out;

  const ChildResult next = runChild(castorRun("alternate.toml", out, kShort), "", 300.0);
  EXPECT_EQ(next.exit_status, 0) << next.err;
  const ChildResult c = check(out);
  EXPECT_EQ(c.exit_status, 0) << c.out << c.err;
  EXPECT_TRUE(stagingDir(out).empty()) << "the killed run's leftovers were not cleared";
}

// SIGKILL in the middle of the first run into a folder: no summary, castor check says incomplete
// (not "not a run folder"), and the next run into the folder starts clean and succeeds.
TEST(OneRunPerFolder, SigkillMidRunLeavesAFolderCheckCallsIncompleteAndTheNextRunSucceeds) {
  const fs::path out = freshDir("sigkill");
  BackgroundChild killed(castorRun("synchronous.toml", out, {"simulation.duration=3600"}), "", out.string() + ".out",
                         out.string() + ".err");
  ASSERT_TRUE(waitForRows(out, killed)) << readFile(out.string() + ".err");
  killed.signal(SIGKILL);
  EXPECT_EQ(killed.wait(60.0).signal, SIGKILL);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const ChildResult c = check(out);
  EXPECT_EQ(c.exit_status, 1) << c.out << c.err;
  EXPECT_NE(c.out.find("incomplete"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("stopped before it finished"), std::string::npos) << c.out;

  const ChildResult next = runChild(castorRun("alternate.toml", out, kShort), "", 300.0);
  ASSERT_EQ(next.exit_status, 0) << next.err;
  const ChildResult after = check(out);
  EXPECT_EQ(after.exit_status, 0) << after.out << after.err;
  EXPECT_TRUE(stagingDir(out).empty());
}

void writeBytes(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

// The run and what castor render and the plot script add to it stay one run; then castor check,
// the renderer and the plot script on a folder whose files are not all its run's.
TEST(FolderIsOneRun, CheckFindsASwappedTheoryATruncatedReferenceAndAMissingVideoAndReadersRefuse) {
  const fs::path run = freshDir("whole"), other = freshDir("other"), elsewhere = freshDir("elsewhere");
  fs::create_directories(elsewhere);
  std::vector<std::string> args = castorRun(
      "alternate.toml", run,
      {"simulation.duration=0.4", "analysis.settle_time=0.2", "render.width=64", "render.height=48", "render.stills=[0.2]"});
  args.push_back("--video");
  const ChildResult made = runChild(args, "", 300.0);
  ASSERT_EQ(made.exit_status, 0) << made.err;
  const json recorded = readJson(run / "summary.json").at("files");
  for (const char* f : {"reference.csv", "theory.csv", "video.mp4", "video_t0.20s.png"}) {
    ASSERT_TRUE(recorded.contains(f)) << f;
    EXPECT_EQ(recorded[f].at("bytes").get<std::uintmax_t>(), fs::file_size(run / f)) << f;
    EXPECT_EQ(recorded[f].at("sha256").get<std::string>().size(), 64u) << f;
  }
  ChildResult c = check(run);
  ASSERT_EQ(c.exit_status, 0) << c.out << c.err;
  EXPECT_NE(c.out.find("4 files match"), std::string::npos) << c.out;
  // What the main job adds, a still from castor render and the figures, joins the record.
  const ChildResult still = runChild(
      {CASTOR_BINARY, "render", run.string(), "--no-video", "--width", "64", "--height", "48", "--still", "0.3"}, "", 300.0);
  ASSERT_EQ(still.exit_status, 0) << still.err;
  const ChildResult plotted = runChild({"/usr/bin/python3", CASTOR_SOURCE_DIR "/tools/plot_run.py", run.string()}, "", 300.0);
  ASSERT_EQ(plotted.exit_status, 0) << plotted.err;
  c = check(run);
  ASSERT_EQ(c.exit_status, 0) << c.out << c.err;
  // Its 4 files, the still, and the 4 figures (sensors.png: the shipped scenes mount sensors).
  EXPECT_NE(c.out.find("9 files match"), std::string::npos) << c.out;
  EXPECT_TRUE(fs::exists(run / "sensors.png"));

  ASSERT_EQ(runChild(castorRun("synchronous.toml", other, {"simulation.duration=0.4", "analysis.settle_time=0.2"}), "", 300.0)
                .exit_status,
            0);
  const std::string theory = readFile((run / "theory.csv").string()), reference = readFile((run / "reference.csv").string());

  // Another run's theory.csv (the same columns and rows, other numbers).
  fs::copy_file(other / "theory.csv", run / "theory.csv", fs::copy_options::overwrite_existing);
  c = check(run);
  EXPECT_EQ(c.exit_status, 1) << c.out << c.err;
  EXPECT_NE(c.out.find("summary.json: theory.csv: "), std::string::npos) << c.out;
  EXPECT_EQ(c.out.find("reference.csv"), std::string::npos) << c.out;
  const ChildResult render =
      runChild({CASTOR_BINARY, "render", run.string(), "--no-video", "--still", "0.2", "--out", (elsewhere / "v.mp4").string()},
               "", 300.0);
  EXPECT_EQ(render.exit_status, kExitInput) << render.err;
  EXPECT_NE(render.err.find("do not match its summary.json"), std::string::npos) << render.err;
  EXPECT_NE(render.err.find("theory.csv"), std::string::npos) << render.err;
  EXPECT_FALSE(fs::exists(elsewhere / "v_t0.20s.png"));
  const ChildResult plot = runChild({"/usr/bin/python3", CASTOR_SOURCE_DIR "/tools/plot_run.py", run.string()}, "", 300.0);
  EXPECT_EQ(plot.exit_status, kExitInput) << plot.err;
  EXPECT_NE(plot.err.find("do not match its summary.json"), std::string::npos) << plot.err;
  EXPECT_NE(plot.err.find("theory.csv"), std::string::npos) << plot.err;
  writeBytes(run / "theory.csv", theory);
  ASSERT_EQ(check(run).exit_status, 0);

  fs::resize_file(run / "reference.csv", reference.size() / 2);
  c = check(run);
  EXPECT_EQ(c.exit_status, 1) << c.out << c.err;
  EXPECT_NE(c.out.find("reference.csv: " + std::to_string(reference.size() / 2) + " bytes, the run wrote " +
                       std::to_string(reference.size()) + " (truncated?)"),
            std::string::npos)
      << c.out;
  writeBytes(run / "reference.csv", reference);
  ASSERT_EQ(check(run).exit_status, 0);

  fs::remove(run / "video.mp4");
  c = check(run);
  EXPECT_EQ(c.exit_status, 1) << c.out << c.err;
  EXPECT_NE(c.out.find("video.mp4: missing"), std::string::npos) << c.out;

  // Not a run folder at all.
  c = check(elsewhere);
  EXPECT_EQ(c.exit_status, kExitInput) << c.out << c.err;
  EXPECT_NE(c.out.find("not a run folder"), std::string::npos) << c.out;
}

// Past a file-size limit (`ulimit -f`, SIGXFSZ ignored) the write fails: the message names the
// file and the system's reason, the exit status is the I/O one, the rows written so far stay as
// .partial, and the previous run in the folder is exactly as it was.
TEST(WriteErrors, AFileSizeLimitGivesTheReasonAndExit4AndThePreviousRunStaysWhole) {
  const fs::path out = freshDir("fsize");
  ASSERT_EQ(runChild(castorRun("alternate.toml", out, kShort), "", 300.0).exit_status, 0);
  const std::string previous_id = readJson(out / "summary.json").at("run_id");
  std::map<std::string, std::string> before;
  for (const char* f : {"reference.csv", "theory.csv", "summary.json"}) before[f] = readFile((out / f).string());
  ASSERT_LT(before["reference.csv"].size(), 256u * 1024u);

  const ChildResult r =
      runChild(castorRun("alternate.toml", out, {"simulation.duration=20", "analysis.settle_time=1"}), "", 300.0, 256 * 1024);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_status, kExitWriteFailed) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(".csv.partial"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("samples"), std::string::npos) << r.err;  // what was being written
  EXPECT_NE(r.err.find("what was written so far is kept"), std::string::npos) << r.err;
  for (const auto& [f, bytes] : before) EXPECT_TRUE(readFile((out / f).string()) == bytes) << f << " of the previous run changed";
  const fs::path staging = stagingDir(out);
  ASSERT_FALSE(staging.empty());
  std::uintmax_t kept = 0;
  for (const auto& e : fs::directory_iterator(staging))
    if (e.path().extension() == ".partial") kept = std::max(kept, fs::file_size(e.path()));
  EXPECT_GT(kept, 100000u);
  EXPECT_LE(kept, 256u * 1024u);
  const ChildResult c = check(out);
  EXPECT_EQ(c.exit_status, 1) << c.out;
  EXPECT_NE(c.out.find("the files in place are run " + previous_id + "'s and match"), std::string::npos) << c.out;

  const ChildResult next = runChild(castorRun("alternate.toml", out, kShort), "", 300.0);
  EXPECT_EQ(next.exit_status, 0) << next.err;
  EXPECT_EQ(check(out).exit_status, 0);
}

}  // namespace
