#include "castor/app/pool_command.hpp"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "castor/core/errors.hpp"

namespace castor::app {

namespace fs = std::filesystem;

void checkEngineOptions(const EngineOptions& o) {
  if (o.modes > 1) throw InputError("", o.command, "--plan, --collect, --shard, --run and --engine are used one at a time");
  if (o.engine != "local" && o.engine != "slurm" && o.engine != "dask")
    throw InputError("", "--engine " + o.engine, "expected local, slurm or dask");
  if (o.engine == "dask" && o.scheduler.empty())
    throw InputError("", "--engine dask", "needs --scheduler ADDRESS (e.g. tcp://10.0.0.1:8786)");
  if (o.engine != "dask" && !o.scheduler.empty()) throw InputError("", "--scheduler", "is only used with --engine dask");
  if (o.engine != "slurm" && (o.shards || o.max_running || !o.sbatch_args.empty()))
    throw InputError("", "--shards/--max-running/--sbatch-arg", "are only used with --engine slurm");
}

std::size_t maxPoolJobs() { return std::min<std::size_t>(1024, 8 * std::max(1u, std::thread::hardware_concurrency())); }

unsigned checkedJobs(long jobs, const std::string& what) {
  const std::size_t max_jobs = maxPoolJobs();
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (jobs < 0 || jobs > static_cast<long>(max_jobs))
    throw InputError("", "-j " + std::to_string(jobs),
                     "expected 1 to " + std::to_string(max_jobs) + " " + what + " at once (8 per core on this machine's " +
                         std::to_string(cores) + ": they are CPU-bound, and more at once only costs memory)");
  return jobs ? static_cast<unsigned>(jobs) : cores;
}

std::string selfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the castor executable (/proc/self/exe): " + ec.message());
  return p.string();
}

std::string absolutePath(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

void installStopHandlers(void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: waitpid returns at once
  struct sigaction old {};
  sigaction(SIGINT, nullptr, &old);
  if (old.sa_handler != SIG_IGN) sigaction(SIGINT, &sa, nullptr);  // an ignored SIGINT (nohup, &) stays ignored
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace castor::app
