// Tests plugin/src/io/run_folder.cpp on folders made by hand: publishing replaces the previous
// run whole (its files that the new run lacks go too), a run that did not finish is found and
// cleared by the next, and the check tells each kind of mismatch apart.
#include "castor/io/run_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/io/sha256.hpp"

using namespace castor;
namespace fs = std::filesystem;
using Verdict = io::RunFolderCheck::Verdict;

namespace {

fs::path freshFolder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("castor_runfolder_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

void put(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

std::string get(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One run into `dir` with these files; returns its id.
std::string publishRun(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  io::StagedRun run(dir.string(), "test");
  for (const auto& [name, bytes] : files) put(fs::path(run.stagingDir()) / name, bytes);
  run.writeSummary(R"({"status": "completed", "scene": {"gait": {"type": "alternate"}}})");
  if (fs::exists(dir / "summary.json"))  // the previous run's, until this one publishes
    EXPECT_NE(nlohmann::json::parse(get(dir / "summary.json")).at("run_id"), run.runId()) << "published before publish()";
  run.publish();
  EXPECT_FALSE(fs::exists(run.stagingDir()));
  return run.runId();
}

}  // namespace

TEST(RunFolder, PublishingRecordsEveryFileAndReplacesThePreviousRunWhole) {
  const fs::path d = freshFolder("publish");
  const std::string first = publishRun(d, {{"reference.csv", "t,x\n0,1\n"}, {"theory.csv", "t,x\n0,2\n"}, {"video.mp4", "mp4"}});
  io::RunFolderCheck c = io::checkRunFolder(d.string());
  EXPECT_EQ(c.verdict, Verdict::consistent);
  EXPECT_EQ(c.run_id, first);
  EXPECT_EQ(c.status, "completed");
  EXPECT_EQ(c.files_matching, 3u);
  const nlohmann::json s = nlohmann::json::parse(get(d / "summary.json"));
  EXPECT_EQ(s.at("files").at("theory.csv").at("sha256"), io::sha256Hex("t,x\n0,2\n"));
  EXPECT_EQ(s.at("files").at("theory.csv").at("bytes"), 8);
  EXPECT_EQ(s.at("scene").at("gait").at("type"), "alternate");  // the caller's summary kept

  // A run without theory and video: the previous run's theory.csv and video.mp4 must not stay
  // beside the new reference.csv; the user's own files stay.
  put(d / "holiday.png", "mine");
  const std::string second = publishRun(d, {{"reference.csv", "t,x\n0,3\n"}});
  EXPECT_NE(second, first);
  EXPECT_FALSE(fs::exists(d / "theory.csv"));
  EXPECT_FALSE(fs::exists(d / "video.mp4"));
  c = io::checkRunFolder(d.string());
  EXPECT_EQ(c.verdict, Verdict::consistent);
  EXPECT_EQ(c.files_matching, 1u);
  EXPECT_EQ(get(d / "reference.csv"), "t,x\n0,3\n");
  EXPECT_EQ(get(d / "holiday.png"), "mine");
  fs::remove_all(d);
}

TEST(RunFolder, TheCheckTellsMismatchesApart) {
  const fs::path d = freshFolder("check");
  publishRun(d, {{"reference.csv", "t,x\n0,1\n1,2\n"}, {"theory.csv", "t,x\n0,2\n1,3\n"}, {"video.mp4", "mp4"}});
  put(d / "theory.csv", "t,x\n0,9\n1,9\n");  // same size, other bytes
  fs::resize_file(d / "reference.csv", 6);
  fs::remove(d / "video.mp4");
  put(d / "posture.png", "png");  // not recorded
  put(d / "notes.txt", "mine");   // not castor's: ignored
  const io::RunFolderCheck c = io::checkRunFolder(d.string());
  EXPECT_EQ(c.verdict, Verdict::inconsistent);
  std::string all;
  for (const auto& m : c.mismatches) all += m + "\n";
  EXPECT_EQ(c.mismatches.size(), 4u) << all;
  EXPECT_NE(all.find("theory.csv: the content differs"), std::string::npos) << all;
  EXPECT_NE(all.find("reference.csv: 6 bytes, the run wrote 12 (truncated?)"), std::string::npos) << all;
  EXPECT_NE(all.find("video.mp4: missing"), std::string::npos) << all;
  EXPECT_NE(all.find("posture.png: not one of run"), std::string::npos) << all;
  EXPECT_EQ(all.find("notes.txt"), std::string::npos) << all;
  try {
    io::requireMatchingRunFolder(d.string());
    FAIL() << "a mixed folder was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not match its summary.json"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

TEST(RunFolder, NotARunFolderAndOneWithoutARecord) {
  const fs::path d = freshFolder("notrun");
  EXPECT_EQ(io::checkRunFolder(d.string()).verdict, Verdict::not_run_folder);  // missing
  fs::create_directories(d);
  io::RunFolderCheck c = io::checkRunFolder(d.string());
  EXPECT_EQ(c.verdict, Verdict::not_run_folder);
  EXPECT_NE(c.not_run_folder_reason.find("no summary.json"), std::string::npos);
  put(d / "summary.json", R"({"status": "completed"})");
  c = io::checkRunFolder(d.string());
  EXPECT_EQ(c.verdict, Verdict::not_run_folder);
  EXPECT_NE(c.not_run_folder_reason.find("\"files\""), std::string::npos) << c.not_run_folder_reason;
  put(d / "summary.json", "{ not json");
  EXPECT_EQ(io::checkRunFolder(d.string()).verdict, Verdict::inconsistent);
  fs::remove_all(d);
}

TEST(RunFolder, WhatADeadRunLeftIsReportedAndClearedByTheNextRun) {
  const fs::path d = freshFolder("dead");
  const std::string kept = publishRun(d, {{"reference.csv", "t\n0\n"}});
  // What a killed run leaves: its staging folder with a half-written file, and a half-written
  // video of a killed castor render.
  fs::create_directories(d / ".incoming-dead");
  put(d / ".incoming-dead" / "reference.csv.partial", "t\n0\n0.0");
  put(d / "video.mp4.partial", "mp");
  io::RunFolderCheck c = io::checkRunFolder(d.string());
  EXPECT_EQ(c.verdict, Verdict::inconsistent);
  EXPECT_TRUE(c.mismatches.empty());  // the run in place is still whole: readers may read it
  EXPECT_EQ(c.incomplete.size(), 2u);
  EXPECT_NO_THROW(io::requireMatchingRunFolder(d.string()));
  {
    io::StagedRun next(d.string(), "test");
    EXPECT_FALSE(fs::exists(d / ".incoming-dead"));
    EXPECT_FALSE(fs::exists(d / "video.mp4.partial"));
    EXPECT_EQ(get(d / "reference.csv"), "t\n0\n") << "the previous run was touched before the new one published";
    EXPECT_EQ(io::checkRunFolder(d.string()).run_id, kept);
    // A second run into the folder meanwhile is refused, naming this process.
    try {
      io::StagedRun second(d.string(), "second");
      FAIL() << "two runs in one folder";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("in use by process " + std::to_string(getpid()) + " (test)"), std::string::npos)
          << e.what();
    }
  }
  fs::remove_all(d);
}

TEST(RunFolder, RecordingAddedFilesKeepsTheFolderConsistent) {
  const fs::path d = freshFolder("record");
  publishRun(d, {{"reference.csv", "t\n0\n"}});
  put(d / "video_t0.50s.png", "png");
  EXPECT_EQ(io::checkRunFolder(d.string()).verdict, Verdict::inconsistent);
  io::recordFilesInSummary(d.string(), {"video_t0.50s.png"});
  const io::RunFolderCheck c = io::checkRunFolder(d.string());
  EXPECT_EQ(c.verdict, Verdict::consistent);
  EXPECT_EQ(c.files_matching, 2u);
  EXPECT_TRUE(io::isRunOutputName("posture.png"));
  EXPECT_TRUE(io::isRunOutputName("sensors.png"));   // plot_run.py's sensor traces
  EXPECT_TRUE(io::isRunOutputName("commands.png"));  // and its controller commands
  EXPECT_TRUE(io::isRunOutputName("theory.csv"));
  EXPECT_FALSE(io::isRunOutputName("notes.csv"));
  EXPECT_TRUE(io::isRunOutputName("video_t12.50s.png"));
  EXPECT_FALSE(io::isRunOutputName("holiday.png"));  // --out . must not touch the user's pictures
  EXPECT_FALSE(io::isRunOutputName("talk.mp4"));
  fs::remove_all(d);
}
