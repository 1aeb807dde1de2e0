#pragma once
// The local engine of `castor sweep`: a pool of at most `jobs` child processes, one per run.
// Each child is a fork of this process that runs the scene with its overrides through the same
// library call as `castor run` (scene::loadScene, app::runScene) into OUT/runs/<id>/, its
// output in run.log there. Forking the already-loaded program, rather than exec'ing castor again,
// saves the dynamic loading of the libraries per run; a run that crashes still takes only its own
// process down. Children die with the sweep (PR_SET_PDEATHSIG), so a sweep killed with SIGKILL
// leaves no orphan writing into a folder the next sweep is about to redo.
//
// Runs whose folder holds their result (completed or diverged, and every file matching its
// summary, as castor check says) are skipped; the others are redone, and the outcome says how
// many were redone and why: their files no longer match (a truncated CSV), or the run's identity
// changed since a run of the same --set list was made (its scene, a file it reads, the simulators,
// the keep policy or castor's version: the run has a new id, and the old folder stays). Each child
// locks its run folder before it writes anything there (a run folder another process holds is
// left alone and counted as busy). A run that crashes, is killed or exits with an unexpected
// status is retried once, then recorded as failed with its message. A stop request (the `stop` flag, set by SIGINT/SIGTERM)
// launches nothing more and asks the runs in flight to stop as `castor run` does (they write their data and an "interrupted"
// summary).

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "castor/app/sweep_spec.hpp"

namespace castor::app {

struct SweepRunOptions {
  std::string out_dir;
  std::size_t jobs = 1;
  const std::atomic<bool>* stop = nullptr;
  bool progress = true;     // a progress line on stderr (redrawn on a terminal, every 10 % otherwise)
  bool allow_long = false;  // runs of more than kMaxRunSteps steps (validated so already)
  /// The cache the runs were validated with (ValidateOptions::cache): each run's process is forked
  /// from this one and loads its scene from what the cache holds. Null: each run loads afresh.
  scene::LoadCache* cache = nullptr;
};

struct SweepOutcome {
  std::size_t total = 0, skipped = 0, completed = 0, diverged = 0, interrupted = 0, failed = 0, retried = 0, busy = 0;
  /// Runs redone although their folder had something: why, and how many for each reason.
  std::vector<std::pair<std::string, std::size_t>> redone;
  bool stopped = false;
};

SweepOutcome runSweepLocally(const SweepRunList& runs, const SweepRunOptions& options);

/// The pool itself, for any independent jobs that each leave a run folder (a sweep's runs,
/// castor cfd's cases): job i's folder is dir(i); finished(i) says it need not run (skipped);
/// first_attempt(i), if set, is called in this process before job i's first try;
/// run(i, stop) is called in the forked child and returns the child's exit status (0 completed,
/// 3 diverged, 2 bad input, 75 its folder is held by another process, 130 stopped: `stop` became
/// true); it sends its output to dir(i)/run.log with sendOutputToLog once its folder is its own.
/// A child's exit is judged with the folder's summary.json status as for runs.
struct PoolWork {
  std::size_t jobs = 0;
  std::function<std::string(std::size_t)> dir;
  std::function<bool(std::size_t)> finished;
  std::function<void(std::size_t)> first_attempt;
  std::function<int(std::size_t, const std::atomic<bool>* stop)> run;
  std::string label = "castor sweep";  // the progress line's name
  std::string echo = "castor run ";    // how the child's first line (its command) starts, left out of messages
};
SweepOutcome runPoolLocally(const PoolWork& work, const SweepRunOptions& options);

/// In a pool's child: stdout and stderr from now on into DIR/run.log (truncated).
void sendOutputToLog(const std::string& dir);

/// The exit status a pool's child returns when its folder is locked by another process.
inline constexpr int kExitFolderBusy = 75;  // EX_TEMPFAIL

/// Sends SIGTERM to every run in flight (from a signal handler: async-signal-safe).
void stopRunsInFlight();

}  // namespace castor::app
