#pragma once
// `castor sweep SPEC [--out DIR] [-j N] [--plan] [--shard I/N] [--collect] [--engine ...]` as a
// library call: loads and validates the sweep file and every combination before anything runs,
// then plans, runs locally (sweep_runner.hpp), collects, or hands the sweep to Slurm or Dask.
// The output folder is locked like a run folder (io/folder_lock.hpp): a whole sweep holds it
// exclusively, so a second sweep into it is refused naming the first; a shard, a --run and
// --collect hold it shared, so the shards of one sweep run side by side.
// Returns the exit status: 0 every run has its result (completed or diverged), 2 bad input (or
// the folder is in use), 4 a write failed, 6 some runs failed (each recorded in
// runs/<id>/failed.json and results.csv) or were held by another process, 130 interrupted.

#include <atomic>
#include <string>
#include <vector>

namespace castor::app {

struct SweepArgs {
  std::string spec_path;
  std::string out_dir;  // default: out/sweeps/<sweep file's stem>
  long jobs = 0;        // 0: the number of cores; else 1 ... maxSweepJobs()
  bool plan = false;
  std::string shard;  // "I/N" or ""
  bool collect = false;
  std::vector<std::string> only_runs;  // --run ID: just these runs, no results table (the Dask helper's tasks)
  std::string engine = "local";        // local, slurm, dask
  std::size_t shards = 0, max_running = 0;
  std::vector<std::string> sbatch_args;
  std::string scheduler;  // dask: tcp://host:port
  long run_index = -1;    // with one --run: its place in --plan's list (0-based), so only its scene is loaded
  bool allow_long = false;
};

/// The exit status of a sweep some of whose runs failed.
constexpr int kExitSweepRunsFailed = 6;

/// The most runs at once: 8 per core (runs are CPU-bound: more at once only costs memory), at
/// most 1024.
std::size_t maxSweepJobs();

/// Installs its own SIGINT/SIGTERM handling for the local pool (stops it cleanly).
int sweepCommand(const SweepArgs& args);

}  // namespace castor::app
