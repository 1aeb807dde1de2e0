#include "castor/app/sweep_command.hpp"

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>
#include <algorithm>
#include <cerrno>
#include <cstring>

#include "castor/app/sweep_results.hpp"
#include "castor/app/sweep_runner.hpp"
#include "castor/app/sweep_slurm.hpp"
#include "castor/app/sweep_spec.hpp"
#include "castor/core/errors.hpp"
#include "shipped_tool.hpp"

namespace castor::app {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_sweep_stop{false};
extern "C" void onSweepSignal(int) {
  g_sweep_stop.store(true);
  stopRunsInFlight();
}

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSweepSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: waitpid returns at once
  struct sigaction old {};
  sigaction(SIGINT, nullptr, &old);
  if (old.sa_handler != SIG_IGN) sigaction(SIGINT, &sa, nullptr);  // an ignored SIGINT (nohup, &) stays ignored
  sigaction(SIGTERM, &sa, nullptr);
}

std::string selfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the castor executable (/proc/self/exe): " + ec.message());
  return p.string();
}

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

}  // namespace

int sweepCommand(const SweepArgs& a) {
  const int modes = int(a.plan) + int(a.collect) + int(!a.shard.empty()) + int(!a.only_runs.empty()) + int(a.engine != "local");
  if (modes > 1) throw InputError("", "castor sweep", "--plan, --collect, --shard, --run and --engine are used one at a time");
  if (a.engine != "local" && a.engine != "slurm" && a.engine != "dask")
    throw InputError("", "--engine " + a.engine, "expected local, slurm or dask");
  if (a.engine == "dask" && a.scheduler.empty())
    throw InputError("", "--engine dask", "needs --scheduler ADDRESS (e.g. tcp://10.0.0.1:8786)");
  if (a.engine != "dask" && !a.scheduler.empty()) throw InputError("", "--scheduler", "is only used with --engine dask");
  if (a.engine != "slurm" && (a.shards || a.max_running || !a.sbatch_args.empty()))
    throw InputError("", "--shards/--max-running/--sbatch-arg", "are only used with --engine slurm");

  const SweepSpec spec = loadSweepSpec(a.spec_path);
  const std::string out = a.out_dir.empty() ? (fs::path("out") / "sweeps" / fs::path(a.spec_path).stem()).string() : a.out_dir;
  std::vector<SweepRun> runs = expandRuns(spec);

  if (!a.shard.empty()) {
    const auto [i, n] = parseShard(a.shard);
    runs = shardOf(runs, i, n);
  }
  if (!a.only_runs.empty()) {
    std::vector<SweepRun> picked;
    for (const std::string& id : a.only_runs) {
      auto it = std::find_if(runs.begin(), runs.end(), [&](const SweepRun& r) { return r.id == id; });
      if (it == runs.end())
        throw InputError(a.spec_path, "--run " + id, "is not a run of this sweep (castor sweep --plan lists them)");
      picked.push_back(*it);
    }
    runs = picked;
  }
  // Every combination through the scene loader before anything runs (a shard or --run checks its own).
  const unsigned jobs = a.jobs ? static_cast<unsigned>(a.jobs) : std::max(1u, std::thread::hardware_concurrency());
  if (!a.collect) validateRuns(spec, runs, jobs);
  const std::vector<std::string> names = parameterNames(spec);

  if (a.plan) {
    const char* sim = spec.simulators == SweepSimulators::reference ? " --no-theory"
                      : spec.simulators == SweepSimulators::theory  ? " --no-reference"
                                                                    : "";
    for (const SweepRun& r : runs)
      std::cout << r.id << "\tcastor run " << spec.scene_path << " --out " << runDir(out, r) << " " << r.setList() << sim << "\n";
    std::cerr << "castor sweep: " << runs.size() << " runs of " << spec.scene_path << " (" << names.size()
              << " parameters), all valid\n";
    return 0;
  }
  if (a.collect) {
    const std::string path = (fs::path(out) / "results.csv").string();
    fs::create_directories(out);
    const ResultsTable t = writeResults(spec, runs, out, path);
    std::cout << "wrote " << path << " (" << t.rows << " runs";
    if (t.missing) std::cout << "; " << t.missing << " without a result yet";
    std::cout << ")\n";
    return 0;
  }
  if (a.engine == "slurm") {
    SlurmOptions o;
    o.castor_exe = selfExe();
    o.spec_path = absolute(a.spec_path);
    o.out_dir = absolute(out);
    o.shards = a.shards;
    o.max_running = a.max_running;
    o.sbatch_args = a.sbatch_args;
    const SlurmSubmission s = submitToSlurm(spec, runs, o);
    if (s.shards.empty())
      std::cout << "every run is finished; submitted only the collecting job " << s.collect_job << "\n";
    else
      std::cout << "submitted job array " << s.array_job << " (" << s.shards.size() << " of " << slurmShardCount(o, runs.size())
                << " shards, " << s.array_script << ") and the collecting job " << s.collect_job << " (afterany)\n";
    std::cout << "results: " << (fs::path(o.out_dir) / "results.csv").string() << " when job " << s.collect_job << " has run\n";
    return 0;
  }
  if (a.engine == "dask") {
    // The helper beside castor's data (shipped_tool.hpp), or where CASTOR_SWEEP_DASK_HELPER says.
    const char* env = std::getenv("CASTOR_SWEEP_DASK_HELPER");
    std::string helper;
    if (env && *env) {
      helper = env;
      std::error_code ec;
      if (!fs::is_regular_file(helper, ec))
        throw InputError(helper, "CASTOR_SWEEP_DASK_HELPER", "no such file; expected the path of castor's sweep_dask.py");
    } else {
      helper = shippedToolPath("sweep_dask.py");
      if (helper.empty())
        throw InputError("", "--engine dask",
                         "the Dask helper sweep_dask.py is not at " + shippedToolPlacesText("sweep_dask.py") +
                             "; set CASTOR_SWEEP_DASK_HELPER to its path");
    }
    const std::string exe = selfExe(), spec_abs = absolute(a.spec_path), out_abs = absolute(out);
    std::vector<const char*> argv = {"/usr/bin/python3", helper.c_str(),      spec_abs.c_str(), "--out",     out_abs.c_str(),
                                     "--scheduler",      a.scheduler.c_str(), "--castor",       exe.c_str(), nullptr};
    std::cout.flush();
    execv(argv[0], const_cast<char* const*>(argv.data()));
    throw std::runtime_error("cannot run /usr/bin/python3 for the Dask helper: " + std::string(std::strerror(errno)));
  }

  installStopHandlers();
  SweepRunOptions o;
  o.out_dir = out;
  o.jobs = jobs;
  o.stop = &g_sweep_stop;
  const SweepOutcome r = runSweepLocally(spec, runs, o);
  int status = r.stopped ? 130 : r.failed ? 1 : 0;
  if (a.only_runs.empty()) {
    std::string file = "results.csv";
    if (!a.shard.empty()) {
      const auto [i, n] = parseShard(a.shard);
      file = "results.shard-" + std::to_string(i) + "-of-" + std::to_string(n) + ".csv";
    }
    const std::string path = (fs::path(out) / file).string();
    const ResultsTable t = writeResults(spec, runs, out, path);
    std::cout << "wrote " << path << ": " << t.rows << " of " << runs.size() << " runs (" << r.skipped << " already done, "
              << r.completed << " completed, " << r.diverged << " diverged, " << r.failed << " failed, " << r.interrupted
              << " interrupted; " << r.retried << " retried)\n";
  }
  if (r.stopped) std::cerr << "castor sweep: interrupted; the finished runs are kept, run the same command again to resume\n";
  return status;
}

}  // namespace castor::app
