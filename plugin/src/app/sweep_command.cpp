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
#include <optional>

#include "castor/app/pool_command.hpp"
#include "castor/app/sweep_results.hpp"
#include "castor/app/sweep_runner.hpp"
#include "castor/app/sweep_slurm.hpp"
#include "castor/app/sweep_spec.hpp"
#include "castor/core/errors.hpp"
#include "castor/io/folder_lock.hpp"
#include "castor/io/run_folder.hpp"
#include "castor/app/shipped_tool.hpp"

namespace castor::app {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_sweep_stop{false};
extern "C" void onSweepSignal(int) {
  g_sweep_stop.store(true);
  stopRunsInFlight();
}

}  // namespace

std::size_t maxSweepJobs() { return maxPoolJobs(); }

int sweepCommand(const SweepArgs& a) {
  checkEngineOptions({"castor sweep",
                      int(a.plan) + int(a.collect) + int(!a.shard.empty()) + int(!a.only_runs.empty()) + int(a.engine != "local"),
                      a.engine, a.scheduler, a.shards, a.max_running, a.sbatch_args});
  if (a.run_index >= 0 && a.only_runs.size() != 1) throw InputError("", "--run-index", "is used with exactly one --run ID");
  const unsigned jobs = checkedJobs(a.jobs, "runs");

  const SweepSpec spec = loadSweepSpec(a.spec_path);
  const SweepPlan plan(spec);
  const std::string out = a.out_dir.empty() ? (fs::path("out") / "sweeps" / fs::path(a.spec_path).stem()).string() : a.out_dir;

  // The output folder is locked like a run folder. A folder that exists is locked before the runs
  // are validated, so a second sweep into it is told at once; one that does not is made only once
  // the runs are valid (bad input writes nothing).
  std::optional<io::FolderLock> lock;
  auto lockOut = [&] {
    if (lock || a.plan || a.engine == "dask") return;
    io::ensureOutputFolder(out);
    const bool whole = a.shard.empty() && a.only_runs.empty() && !a.collect;
    lock.emplace(out, whole ? io::FolderLock::Mode::exclusive : io::FolderLock::Mode::shared, "castor sweep " + a.spec_path,
                 "--out");
  };
  if (fs::exists(out)) lockOut();

  std::vector<std::size_t> indices = allIndices(plan.size());
  if (!a.shard.empty()) {
    const auto [i, n] = parseShard(a.shard);
    indices = shardIndices(plan.size(), i, n);
  }
  // One cache for the sweep: the validation's threads share it, and the runs, forked after it,
  // inherit what it holds.
  scene::LoadCache cache;
  ValidateOptions vo;
  vo.cache = &cache;
  vo.threads = jobs;
  vo.allow_long = a.allow_long;
  vo.progress = plan.size() >= 2000;  // a long validation says how far it is
  const std::vector<std::string> names = parameterNames(spec);

  if (a.plan) {
    const char* sim = spec.simulators == SweepSimulators::reference ? " --no-theory"
                      : spec.simulators == SweepSimulators::theory  ? " --no-reference"
                                                                    : "";
    // Streamed: each chunk is printed as soon as it is validated.
    validateRuns(plan, indices, vo, [&](const SweepRun& r, const RunIdentity&) {
      std::cout << r.id << "\tcastor run " << spec.scene_path << " --out " << runDir(out, r) << " " << r.setList() << sim
                << (a.allow_long ? " --allow-long" : "") << "\n";
    });
    std::cout.flush();
    std::cerr << "castor sweep: " << indices.size() << " runs of " << spec.scene_path << " (" << names.size()
              << " parameters), all valid\n";
    return 0;
  }
  if (a.engine == "dask") {
    // The helper beside castor's data (shipped_tool.hpp), or where CASTOR_SWEEP_DASK_HELPER says. It
    // plans the sweep (castor sweep --plan, which validates every run) and runs each run as its own task
    // (castor sweep --run ID --run-index I).
    const std::string helper = sweepDaskHelper();
    const std::string exe = selfExe(), spec_abs = absolutePath(a.spec_path), out_abs = absolutePath(out);
    std::vector<const char*> argv = {"/usr/bin/python3", helper.c_str(),      spec_abs.c_str(), "--out",     out_abs.c_str(),
                                     "--scheduler",      a.scheduler.c_str(), "--castor",       exe.c_str(), nullptr};
    std::cout.flush();
    execv(argv[0], const_cast<char* const*>(argv.data()));
    throw std::runtime_error("cannot run /usr/bin/python3 for the Dask helper: " + std::string(std::strerror(errno)));
  }

  SweepRunList runs;
  if (!a.only_runs.empty()) {
    // --run ID: the run with that id. Its place in the plan, if given, spares loading the others.
    std::vector<std::size_t> picked;
    if (a.run_index >= 0) {
      if (static_cast<std::size_t>(a.run_index) >= plan.size())
        throw InputError(a.spec_path, "--run-index " + std::to_string(a.run_index),
                         "is not a run of this sweep (it has " + std::to_string(plan.size()) + ")");
      picked.push_back(static_cast<std::size_t>(a.run_index));
      runs = validatedRuns(plan, picked, vo);
      if (runs.ids[0] != a.only_runs[0])
        throw InputError(a.spec_path, "--run " + a.only_runs[0],
                         "is not run " + std::to_string(a.run_index) + " of this sweep (that run is now " + runs.ids[0] +
                             ": the scene, its files or the sweep changed since it was planned); plan the sweep again");
    } else {
      const SweepRunList all = validatedRuns(plan, indices, vo);
      SweepRunList chosen;
      chosen.plan = &plan;
      chosen.file_groups = all.file_groups;
      for (const std::string& id : a.only_runs) {
        const auto it = std::find(all.ids.begin(), all.ids.end(), id);
        if (it == all.ids.end())
          throw InputError(a.spec_path, "--run " + id, "is not a run of this sweep (castor sweep --plan lists them)");
        const std::size_t k = static_cast<std::size_t>(it - all.ids.begin());
        chosen.indices.push_back(all.indices[k]);
        chosen.ids.push_back(all.ids[k]);
        chosen.scene_sha256.push_back(all.scene_sha256[k]);
        chosen.file_group.push_back(all.file_group[k]);
      }
      runs = std::move(chosen);
    }
  } else {
    // Every combination through the scene loader before anything runs (a shard checks its own).
    runs = validatedRuns(plan, indices, vo);
  }

  lockOut();
  if (a.collect) {
    const std::string path = (fs::path(out) / "results.csv").string();
    const ResultsTable t = writeResults(runs, out, path);
    std::cout << "wrote " << path << " (" << t.rows << " runs";
    if (t.missing) std::cout << "; " << t.missing << " without a result yet";
    std::cout << ")\n";
    return 0;
  }
  if (a.engine == "slurm") {
    SlurmOptions o;
    o.castor_exe = selfExe();
    o.spec_path = absolutePath(a.spec_path);
    o.out_dir = absolutePath(out);
    o.shards = a.shards;
    o.max_running = a.max_running;
    o.sbatch_args = a.sbatch_args;
    o.allow_long = a.allow_long;
    lock.reset();  // the shards take it shared
    const SlurmSubmission s = submitToSlurm(runs.ids, o);
    if (s.shards.empty())
      std::cout << "every run is finished; submitted only the collecting job " << s.collect_job << "\n";
    else
      std::cout << "submitted job array " << s.array_job << " (" << s.shards.size() << " of " << slurmShardCount(o, runs.size())
                << " shards, " << s.array_script << ") and the collecting job " << s.collect_job << " (afterany)\n";
    std::cout << "results: " << (fs::path(o.out_dir) / "results.csv").string() << " when job " << s.collect_job << " has run\n";
    return 0;
  }

  installStopHandlers(onSweepSignal);
  SweepRunOptions o;
  o.out_dir = out;
  o.jobs = jobs;
  o.stop = &g_sweep_stop;
  o.allow_long = a.allow_long;
  o.cache = &cache;
  const SweepOutcome r = runSweepLocally(runs, o);
  for (const auto& [why, n] : r.redone)
    std::cerr << "castor sweep: redid " << n << (n == 1 ? " run whose " : " runs whose ") << "folder "
              << (n == 1 ? "was" : "were") << " not a result any more: " << why << "\n";
  int status = r.stopped ? 130 : (r.failed || r.busy) ? kExitSweepRunsFailed : 0;
  if (a.only_runs.empty()) {
    std::string file = "results.csv";
    if (!a.shard.empty()) {
      const auto [i, n] = parseShard(a.shard);
      file = "results.shard-" + std::to_string(i) + "-of-" + std::to_string(n) + ".csv";
    }
    const std::string path = (fs::path(out) / file).string();
    const ResultsTable t = writeResults(runs, out, path);
    std::size_t redone = 0;
    for (const auto& [why, n] : r.redone) redone += n;
    std::cout << "wrote " << path << ": " << t.rows << " of " << runs.size() << " runs (" << r.skipped << " already done, "
              << r.completed << " completed, " << r.diverged << " diverged, " << r.failed << " failed, " << r.interrupted
              << " interrupted; " << r.retried << " retried, " << redone << " redone)\n";
  }
  if (r.busy)
    std::cerr << "castor sweep: " << r.busy << (r.busy == 1 ? " run was" : " runs were")
              << " in use by another process and left to it; run the same command again when it is done\n";
  if (r.failed)
    std::cerr << "castor sweep: " << r.failed << (r.failed == 1 ? " run" : " runs")
              << " failed (runs/<id>/failed.json and results.csv say why); exit status " << kExitSweepRunsFailed << "\n";
  if (r.stopped) std::cerr << "castor sweep: interrupted; the finished runs are kept, run the same command again to resume\n";
  return status;
}

}  // namespace castor::app
