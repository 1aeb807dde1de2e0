#pragma once
// A run folder holds one run or says it does not.
//
// summary.json records the run's id ("run_id") and, for each data file of the run
// (reference.csv, theory.csv, the video, its stills, the figures), its size and SHA-256
// ("files": {"reference.csv": {"bytes": N, "sha256": "..."}, ...}). A reader compares the
// folder with that record (checkRunFolder, castor check) and refuses a folder that does not
// match (requireMatchingRunFolder: the renderer; tools/plot_run.py does the same in Python).
//
// How a run publishes (StagedRun), so that a previous complete run is never destroyed before the
// new one has all its files, and a run that dies leaves a folder that says so:
//   1. lock the folder (folder_lock.hpp); remove what runs that died left (their .incoming-*
//      folders and *.partial files): nobody else can own them while the lock is held;
//   2. write every file into DIR/.incoming-<run id>/ (each through <name>.partial and a rename),
//      the video and stills too, and last that folder's summary.json, with the files' record;
//   3. remove DIR/summary.json (from here on the folder has no summary: nothing reads it as the
//      old run, and castor check calls it incomplete), then the previous run's files that the
//      new run does not replace, then rename each new file into DIR, then summary.json, the
//      last: once it is there the folder is the new run, whole;
//   4. remove the empty .incoming-<run id>/.
// A run killed in 2 leaves the previous run untouched beside its .incoming folder; one killed
// in 3 (a few renames long) leaves no summary.json. Either way castor check says incomplete and
// the next run into the folder starts clean. A write that fails stops the run in 2, keeping
// what it wrote as .incoming-<run id>/<name>.partial. (No fsync: after a power loss a renamed
// file can, on some file systems, be empty; castor check then finds it does not match.)

#include <string>
#include <vector>

#include "castor/io/folder_lock.hpp"

namespace castor::io {

/// Names castor writes into a run folder: reference.csv, theory.csv, video.mp4, its stills
/// video_t<T>s.png, and the figures posture.png, posture_error.png, joint_torques.png,
/// sensors.png and commands.png. In a
/// checked folder each must be one the summary records; a new run removes the previous run's.
bool isRunOutputName(const std::string& file_name);

struct RunFolderCheck {
  enum class Verdict { consistent, inconsistent, not_run_folder };
  Verdict verdict = Verdict::not_run_folder;
  std::string not_run_folder_reason;  // with not_run_folder
  std::string run_id, status;         // from summary.json
  std::size_t files_matching = 0;
  std::vector<std::string> mismatches;  // published files that are not the run's, one line each
  std::vector<std::string> incomplete;  // what runs that did not finish left, one line each
};

/// Compares the folder with its summary.json. Takes no lock (the caller holds one).
RunFolderCheck checkRunFolder(const std::string& dir);

/// For readers: castor::InputError naming the folder and each file that does not match its
/// summary.json, or saying it is not a run folder. Leftovers of a run that did not finish do
/// not stop a reader from reading the run that did.
void requireMatchingRunFolder(const std::string& dir);

/// Records (or refreshes) these files of `dir` in its summary.json (castor render into a run
/// folder adds its video and stills). castor::WriteError if summary.json cannot be rewritten.
void recordFilesInSummary(const std::string& dir, const std::vector<std::string>& file_names);

/// Creates `dir` and its parents if needed. castor::InputError (key "--out") if the path names a
/// file or runs through one; castor::WriteError if the system refuses (no permission, a read-only
/// or full disk: exit status 4, as for any write that fails).
const std::string& ensureOutputFolder(const std::string& dir);

/// A run being written into a folder; see the steps above. Holds the folder's lock from
/// construction to destruction.
class StagedRun {
 public:
  /// Creates `dir` if needed (ensureOutputFolder), locks it
  /// (castor::InputError naming the folder and the holder if another process has it), clears
  /// what dead runs left, and makes the staging folder. holder: the command, for others' messages.
  StagedRun(const std::string& dir, const std::string& holder);

  const std::string& dir() const { return dir_; }
  const std::string& stagingDir() const { return staging_; }
  const std::string& runId() const { return id_; }

  /// Writes summary.json into the staging folder: `summary_json` (an object) with "run_id" and
  /// the record of every file now in the staging folder. Readers of the staging folder (the
  /// renderer making the video) see a consistent run.
  void writeSummary(const std::string& summary_json);

  /// Records the files again (the video and stills made since writeSummary) and moves the run
  /// into the folder, summary.json last. castor::WriteError if the system refuses a step.
  void publish();
  bool published() const { return published_; }

  static constexpr const char* kStagingPrefix = ".incoming-";

 private:
  std::string dir_, staging_, id_;
  FolderLock lock_;
  bool summary_written_ = false, published_ = false;
};

}  // namespace castor::io
