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
};

struct SweepOutcome {
  std::size_t total = 0, skipped = 0, completed = 0, diverged = 0, interrupted = 0, failed = 0, retried = 0, busy = 0;
  /// Runs redone although their folder had something: why, and how many for each reason.
  std::vector<std::pair<std::string, std::size_t>> redone;
  bool stopped = false;
};

SweepOutcome runSweepLocally(const SweepRunList& runs, const SweepRunOptions& options);

/// Sends SIGTERM to every run in flight (from a signal handler: async-signal-safe).
void stopRunsInFlight();

}  // namespace castor::app
