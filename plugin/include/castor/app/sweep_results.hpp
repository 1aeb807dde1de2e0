#pragma once
// A sweep's run folders (OUT/runs/<id>/) and its results table. A run's folder holds its result
// when its summary.json says "completed" or "diverged" (a diverged run is a result) and every file
// the summary records matches it (castor check, io/run_folder.hpp); "interrupted", a missing or
// unreadable summary, or files that do not match mean it is still to do. A run that crashed twice
// gets OUT/runs/<id>/failed.json with the message instead. Each run folder also keeps the run's
// identity (identity.json, sweep_spec.hpp RunIdentity), so that a resume can say what changed for
// a run it redoes. results.csv is rebuilt from the folders alone, so `castor sweep --collect`
// after any engine gives the same table.

#include <cstddef>
#include <string>
#include <vector>

#include "castor/app/sweep_spec.hpp"

namespace castor::app {

std::string runDir(const std::string& out_dir, const SweepRun& run);
std::string runDir(const std::string& out_dir, const std::string& id);

/// What the run folder holds: "completed", "diverged", "interrupted", "failed" or "" (nothing yet).
std::string runFolderStatus(const std::string& run_dir);

/// True if the status is a result (completed or diverged).
inline bool isFinished(const std::string& status) { return status == "completed" || status == "diverged"; }

struct RunFolderVerdict {
  std::string status;   // runFolderStatus
  bool done = false;    // finished, and its files match its summary: not to be run again
  std::string problem;  // finished but not whole: the first file that does not match (castor check's words)
};

/// Whether a run need not run again: finished and whole (castor check's semantics).
RunFolderVerdict inspectRunFolder(const std::string& run_dir);

/// Records a run that failed twice (exit status, signal, the end of its log).
void writeFailed(const std::string& run_dir, const std::string& message);

/// Writes OUT/runs/<id>/identity.json (RunIdentity::record).
void writeIdentity(const std::string& run_dir, const std::string& record);

/// What changed between two identity records of the same run (its --set list): "castor's version
/// (0.1.0 -> 0.2.0)", "simulators (theory -> both)", "keep", "scenes/beaver.toml", "the scene
/// after extends and overrides"; "" if nothing.
std::string identityChange(const std::string& old_record, const std::string& new_record);

/// The header of results.csv: id, the parameters, status, message, the metrics, run_dir.
std::vector<std::string> resultColumns(const SweepSpec& spec);

struct ResultsTable {
  std::size_t rows = 0;     // runs with a result (any status)
  std::size_t missing = 0;  // runs of `runs` with nothing in their folder yet
};

/// Writes `path` (through a rename) with one row per run of `runs` that has a folder status.
ResultsTable writeResults(const SweepRunList& runs, const std::string& out_dir, const std::string& path);

}  // namespace castor::app
