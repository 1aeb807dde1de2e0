#pragma once
// What castor sweep and castor cfd share as commands over the pool's engines (local, Slurm,
// Dask): the checks of their engine options, the bound on -j, this executable's path for the
// engines' scripts, and the stop handlers.

#include <cstddef>
#include <string>
#include <vector>

namespace castor::app {

/// The engine options as typed; `modes` counts --plan, --collect, --shard, --run and a non-local
/// --engine given together.
struct EngineOptions {
  std::string command;  // "castor sweep", "castor cfd"
  int modes = 0;
  std::string engine;
  std::string scheduler;
  std::size_t shards = 0, max_running = 0;
  std::vector<std::string> sbatch_args;
};

/// InputError naming the option if the options do not go together (one mode at a time, a known
/// engine, --scheduler with dask only and always there, the Slurm options with slurm only).
void checkEngineOptions(const EngineOptions& options);

/// The most jobs at once: 8 per core (the jobs are CPU-bound: more at once only costs memory), at
/// most 1024.
std::size_t maxPoolJobs();

/// -j as typed (0: the number of cores) as a count of jobs; InputError outside 1 ... maxPoolJobs().
unsigned checkedJobs(long jobs, const std::string& what);

/// This executable's absolute path (/proc/self/exe), for the scripts the engines run.
std::string selfExe();

/// `path` absolute and normalised.
std::string absolutePath(const std::string& path);

/// SIGINT (unless it is ignored, as under nohup or &) and SIGTERM call `handler`, without
/// SA_RESTART so that a waitpid in progress returns at once.
void installStopHandlers(void (*handler)(int));

}  // namespace castor::app
