#pragma once
// `castor sweep SPEC [--out DIR] [-j N] [--plan] [--shard I/N] [--collect] [--engine ...]` as a
// library call: loads and validates the sweep file and every combination before anything runs,
// then plans, runs locally (sweep_runner.hpp), collects, or hands the sweep to Slurm or Dask.
// Returns the exit status: 0 done, 2 bad input, 1 some runs failed, 130 interrupted.

#include <atomic>
#include <string>
#include <vector>

namespace castor::app {

struct SweepArgs {
  std::string spec_path;
  std::string out_dir;   // default: out/sweeps/<sweep file's stem>
  std::size_t jobs = 0;  // 0: the number of cores
  bool plan = false;
  std::string shard;  // "I/N" or ""
  bool collect = false;
  std::vector<std::string> only_runs;  // --run ID: just these runs, no results table (the Dask helper's tasks)
  std::string engine = "local";        // local, slurm, dask
  std::size_t shards = 0, max_running = 0;
  std::vector<std::string> sbatch_args;
  std::string scheduler;  // dask: tcp://host:port
};

/// Installs its own SIGINT/SIGTERM handling for the local pool (stops it cleanly).
int sweepCommand(const SweepArgs& args);

}  // namespace castor::app
