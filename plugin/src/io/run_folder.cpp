#include "castor/io/run_folder.hpp"

#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"
#include "castor/io/csv_writer.hpp"
#include "castor/io/sha256.hpp"

namespace castor::io {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSummary = "summary.json";

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string newRunId() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  // getrandom(2) directly: std::random_device's first use in a process resolves its symbols
  // lazily through every loaded library, about a millisecond in each forked sweep run.
  unsigned random = 0;
  if (getrandom(&random, sizeof random, 0) != static_cast<ssize_t>(sizeof random))
    random = static_cast<unsigned>(now) ^ (static_cast<unsigned>(::getpid()) << 16);
  char tail[16];
  std::snprintf(tail, sizeof tail, "%08x", random);
  return std::string(stamp) + "-" + std::to_string(::getpid()) + "-" + tail;
}

// The files of a run in a folder, sorted: regular files castor wrote, not the summary, not the
// unfinished .partial ones.
std::vector<std::string> runFilesIn(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n == kSummary || endsWith(n, ".partial") || n.empty() || n[0] == '.') continue;
    if (e.is_regular_file(ec)) names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  return names;
}

json fileRecords(const std::string& dir, const std::vector<std::string>& names) {
  json files = json::object();
  for (const auto& n : names) {
    const FileDigest d = digestFile((fs::path(dir) / n).string());
    files[n] = {{"bytes", d.bytes}, {"sha256", d.sha256}};
  }
  return files;
}

struct Summary {
  json value;
  std::string problem;  // "" if read and parsed
};

Summary readSummary(const std::string& path) {
  Summary s;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    s.problem = std::string("cannot be read: ") + std::strerror(errno);
    return s;
  }
  try {
    s.value = json::parse(in);
  } catch (const json::exception& e) {
    s.problem = std::string("is not valid JSON (") + e.what() + ")";
  }
  if (s.problem.empty() && !s.value.is_object()) s.problem = "is not a JSON object";
  return s;
}

void writeSummaryFile(const std::string& path, const json& summary) {
  writeFileAtomically(path, summary.dump(2) + "\n", "the run's summary");
}

// A name a summary may record: a plain file name in the folder itself.
bool plainName(const std::string& n) {
  return !n.empty() && n != "." && n != ".." && n.find('/') == std::string::npos && n.find('\0') == std::string::npos;
}

void removeFile(const fs::path& p, const std::string& what) {
  if (std::remove(p.c_str()) != 0 && errno != ENOENT) throw WriteError(p.string(), what, std::strerror(errno));
}

void renameFile(const fs::path& from, const fs::path& to, const std::string& what) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    throw WriteError(to.string(), what + ", moved from '" + from.string() + "'", std::strerror(errno));
}

}  // namespace

const std::string& ensureOutputFolder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!ec && fs::is_directory(dir)) return dir;
  // A path that names a file, or runs through one, is the user's mistake; the system refusing
  // (no permission, a read-only or full disk) is a write that failed.
  const bool users = !ec || ec == std::errc::not_a_directory || ec == std::errc::file_exists ||
                     ec == std::errc::filename_too_long || ec == std::errc::invalid_argument;
  if (!users) throw WriteError(dir, "the output folder (--out)", ec.message());
  throw InputError(dir, "--out",
                   "cannot create the output folder (" + (ec ? ec.message() : std::string("not a folder")) +
                       "); expected a folder castor can write to");
}

namespace {
const std::string& ensureFolder(const std::string& dir) { return ensureOutputFolder(dir); }
}  // namespace

// Narrow on purpose: a run publishing into a folder of the user's (--out .) removes these names,
// and must leave the user's own pictures alone. Other files a run folder holds (a video rendered
// with --out DIR/clip.mp4) are known by the summary's record.
bool isRunOutputName(const std::string& n) {
  static const char* kNames[] = {"reference.csv",     "theory.csv",        "video.mp4",   "posture.png",
                                 "posture_error.png", "joint_torques.png", "sensors.png", "commands.png"};
  for (const char* k : kNames)
    if (n == k) return true;
  return n.rfind("video_t", 0) == 0 && endsWith(n, "s.png");  // stills of video.mp4: video_t12.50s.png
}

RunFolderCheck checkRunFolder(const std::string& dir) {
  RunFolderCheck c;
  if (const std::string why = whyNotDirectory(dir); !why.empty()) {
    c.not_run_folder_reason = "the folder " + why;
    return c;
  }
  std::error_code ec;
  std::vector<std::string> present;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(StagedRun::kStagingPrefix, 0) == 0 && e.is_directory(ec)) {
      const std::string id = n.substr(std::strlen(StagedRun::kStagingPrefix));
      if (fs::exists(e.path() / kSummary, ec))
        c.incomplete.push_back("run " + id +
                               " was stopped while moving its files into place (killed?): the folder may mix its "
                               "files with an earlier run's");
      else
        c.incomplete.push_back("run " + id + " stopped before it finished (killed, or a write failed); what it wrote is in " + n +
                               "/");
    } else if (endsWith(n, ".partial") && e.is_regular_file(ec)) {
      c.incomplete.push_back(n + ": a write that did not finish (killed, or a write failed)");
    } else if (n != kSummary && isRunOutputName(n) && e.is_regular_file(ec)) {
      present.push_back(n);
    }
  }
  std::sort(present.begin(), present.end());
  const std::string summary_path = (fs::path(dir) / kSummary).string();
  if (!whyNotRegularFile(summary_path).empty()) {
    if (c.incomplete.empty()) {
      c.not_run_folder_reason = "no summary.json (castor run SCENE --out DIR writes one)";
      return c;
    }
    c.mismatches.push_back("summary.json is missing: no run finished here since the one that stopped");
    c.verdict = RunFolderCheck::Verdict::inconsistent;
    return c;
  }
  const Summary s = readSummary(summary_path);
  if (!s.problem.empty()) {
    c.mismatches.push_back("summary.json " + s.problem);
    c.verdict = RunFolderCheck::Verdict::inconsistent;
    return c;
  }
  const json& j = s.value;
  if (!j.contains("run_id") || !j["run_id"].is_string() || !j.contains("files") || !j["files"].is_object()) {
    c.not_run_folder_reason =
        "summary.json has no \"run_id\" and \"files\" (written by a castor that did not record "
        "its files?); run the scene again";
    return c;
  }
  c.run_id = j["run_id"].get<std::string>();
  if (j.contains("status") && j["status"].is_string()) c.status = j["status"].get<std::string>();
  std::set<std::string> recorded;
  for (const auto& [name, rec] : j["files"].items()) {
    recorded.insert(name);
    if (!plainName(name)) {
      c.mismatches.push_back("summary.json records '" + name + "', which is not a file name in the folder");
      continue;
    }
    const fs::path p = fs::path(dir) / name;
    if (const std::string why = whyNotRegularFile(p.string()); !why.empty()) {
      c.mismatches.push_back(name + ": " + (why == "does not exist" ? "missing" : why));
      continue;
    }
    if (!rec.is_object() || !rec.contains("bytes") || !rec["bytes"].is_number_unsigned() || !rec.contains("sha256") ||
        !rec["sha256"].is_string()) {
      c.mismatches.push_back(name + ": summary.json's record of it has no \"bytes\" and \"sha256\"");
      continue;
    }
    FileDigest d;
    try {
      d = digestFile(p.string());
    } catch (const InputError& e) {
      c.mismatches.push_back(name + ": " + e.detail());
      continue;
    }
    const std::uintmax_t bytes = rec["bytes"].get<std::uintmax_t>();
    if (d.bytes != bytes) {
      c.mismatches.push_back(name + ": " + std::to_string(d.bytes) + " bytes, the run wrote " + std::to_string(bytes) +
                             (d.bytes < bytes ? " (truncated?)" : ""));
    } else if (d.sha256 != rec["sha256"].get<std::string>()) {
      c.mismatches.push_back(name + ": the content differs from what the run wrote (SHA-256 " + d.sha256.substr(0, 12) +
                             "..., expected " + rec["sha256"].get<std::string>().substr(0, 12) + "...)");
    } else {
      ++c.files_matching;
    }
  }
  for (const auto& n : present)
    if (!recorded.count(n))
      c.mismatches.push_back(n + ": not one of run " + c.run_id + "'s files (left by another run, or copied in)");
  c.verdict =
      c.mismatches.empty() && c.incomplete.empty() ? RunFolderCheck::Verdict::consistent : RunFolderCheck::Verdict::inconsistent;
  return c;
}

void requireMatchingRunFolder(const std::string& dir) {
  const RunFolderCheck c = checkRunFolder(dir);
  if (c.verdict == RunFolderCheck::Verdict::not_run_folder)
    throw InputError(dir, "", "not a run folder: " + c.not_run_folder_reason);
  if (c.mismatches.empty()) return;
  std::string list;
  for (const auto& m : c.mismatches) list += (list.empty() ? "" : "; ") + m;
  throw InputError(dir, "",
                   "its files do not match its summary.json" + (c.run_id.empty() ? "" : " (run " + c.run_id + ")") +
                       ", so it may mix two runs: " + list + " (castor check " + dir + ")");
}

void recordFilesInSummary(const std::string& dir, const std::vector<std::string>& file_names) {
  const std::string path = (fs::path(dir) / kSummary).string();
  Summary s = readSummary(path);
  if (!s.problem.empty()) throw InputError(path, "", "summary.json " + s.problem);
  if (!s.value.contains("files") || !s.value["files"].is_object()) s.value["files"] = json::object();
  for (const auto& n : file_names) {
    const FileDigest d = digestFile((fs::path(dir) / n).string());
    s.value["files"][n] = {{"bytes", d.bytes}, {"sha256", d.sha256}};
  }
  writeSummaryFile(path, s.value);
}

StagedRun::StagedRun(const std::string& dir, const std::string& holder)
    : dir_(ensureFolder(dir)), id_(newRunId()), lock_(dir_, FolderLock::Mode::exclusive, holder, "--out") {
  // We hold the lock: whatever runs left here is from processes that are gone.
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(kStagingPrefix, 0) == 0 && e.is_directory(ec)) {
      fs::remove_all(e.path(), ec);
      if (ec) throw WriteError(e.path().string(), "what a run that did not finish left, being removed", ec.message());
    } else if (endsWith(n, ".partial") && (isRunOutputName(n.substr(0, n.size() - 8)) || n == "summary.json.partial")) {
      removeFile(e.path(), "what a run that did not finish left, being removed");
    }
  }
  staging_ = (fs::path(dir_) / (kStagingPrefix + id_)).string();
  if (::mkdir(staging_.c_str(), 0755) != 0)
    throw WriteError(staging_, "the folder the run is written into first", std::strerror(errno));
}

void StagedRun::writeSummary(const std::string& summary_json) {
  json summary = json::parse(summary_json);
  summary["run_id"] = id_;
  summary["files"] = fileRecords(staging_, runFilesIn(staging_));
  writeSummaryFile((fs::path(staging_) / kSummary).string(), summary);
  summary_written_ = true;
}

void StagedRun::publish() {
  if (!summary_written_) throw std::logic_error("StagedRun::publish before writeSummary");
  if (published_) return;
  const fs::path staged_summary = fs::path(staging_) / kSummary;
  Summary s = readSummary(staged_summary.string());
  if (!s.problem.empty()) throw WriteError(staged_summary.string(), "the run's summary", "it " + s.problem);
  const std::vector<std::string> names = runFilesIn(staging_);
  s.value["files"] = fileRecords(staging_, names);
  writeSummaryFile(staged_summary.string(), s.value);
  const std::set<std::string> incoming(names.begin(), names.end());

  // The previous run's files: those its summary records and any castor output lying about.
  std::set<std::string> old;
  const fs::path summary = fs::path(dir_) / kSummary;
  const Summary previous = readSummary(summary.string());
  if (previous.problem.empty() && previous.value.contains("files") && previous.value["files"].is_object())
    for (const auto& [name, rec] : previous.value["files"].items())
      if (plainName(name)) old.insert(name);
  for (const auto& n : runFilesIn(dir_))
    if (isRunOutputName(n)) old.insert(n);

  removeFile(summary, "the previous run's summary, being replaced");
  for (const auto& n : old)
    if (!incoming.count(n)) removeFile(fs::path(dir_) / n, "a previous run's file, being removed");
  for (const auto& n : names) renameFile(fs::path(staging_) / n, fs::path(dir_) / n, "a file of run " + id_);
  renameFile(staged_summary, summary, "the summary of run " + id_);
  published_ = true;
  std::error_code ec;
  fs::remove_all(staging_, ec);  // empty now; a leftover here is harmless and cleared by the next run
}

}  // namespace castor::io
