#pragma once
// `castor sweep --engine slurm`: the sweep as one Slurm job array of shards plus a collecting job.
// Each array task runs `castor sweep SPEC --shard I/N -j $SLURM_CPUS_PER_TASK` (the local pool on
// the task's CPUs); the collecting job (`--dependency=afterany` on the array) runs
// `castor sweep SPEC --collect`. Shards, because a Slurm task costs more to schedule than a run
// takes. Nothing here needs Slurm accounting: what is done is read from the run folders, so a
// resubmission submits only the shards that still have unfinished runs, and those skip their
// finished runs. Assumes castor at the same path on every node and a shared output folder.

#include <functional>
#include <string>
#include <vector>

#include "castor/app/sweep_spec.hpp"

namespace castor::app {

struct SlurmOptions {
  std::string castor_exe;                // absolute
  std::string spec_path;                 // absolute
  std::string out_dir;                   // absolute, shared by the nodes
  std::size_t shards = 0;                // 0: one shard per 100 runs
  std::size_t max_running = 0;           // 0: no limit (the array's %M)
  std::vector<std::string> sbatch_args;  // passed to both sbatch calls, e.g. --partition=short
  bool allow_long = false;               // the shards pass --allow-long
  std::string subcommand = "sweep";      // the tasks run `castor <subcommand> SPEC --shard I/N` (castor cfd's cases too)
  /// Whether the run of this id needs no task; empty: its folder holds its result (inspectRunFolder).
  std::function<bool(const std::string& id)> finished;
};

/// The number of shards: options.shards, or ceil(runs / 100); never more than the runs.
std::size_t slurmShardCount(const SlurmOptions& options, std::size_t runs);

/// The array's batch script (one task per shard); N is written out because a resubmitted array
/// lists only some indexes, and $SLURM_ARRAY_TASK_COUNT counts those, not the shards.
std::string slurmArrayScript(const SlurmOptions& options, std::size_t shard_count);
std::string slurmCollectScript(const SlurmOptions& options);

/// "0-7", "1,4,6", with "%M" for max_running; the shards that have unfinished runs.
std::string slurmArraySpec(const std::vector<std::size_t>& shards, std::size_t max_running);

struct SlurmSubmission {
  std::vector<std::size_t> shards;  // submitted (empty: every run was finished, nothing submitted)
  std::string array_job, collect_job;
  std::string array_script, collect_script;
};

/// Writes OUT/slurm/{array,collect}.sbatch and submits them with sbatch (from $PATH).
/// std::runtime_error with sbatch's message if a submission fails.
SlurmSubmission submitToSlurm(const std::vector<std::string>& ids, const SlurmOptions& options);

}  // namespace castor::app
