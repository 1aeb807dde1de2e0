#include "castor/cfd/cfd_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "castor/app/pool_command.hpp"
#include "castor/app/shipped_tool.hpp"
#include "castor/app/sweep_results.hpp"
#include "castor/app/sweep_runner.hpp"
#include "castor/app/sweep_slurm.hpp"
#include "castor/app/sweep_spec.hpp"
#include "castor/cfd/case_run.hpp"
#include "castor/cfd/foam_runner.hpp"
#include "castor/cfd/study.hpp"
#include "castor/cfd/study_report.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/io/folder_lock.hpp"

namespace castor::cfd {

namespace fs = std::filesystem;

namespace {

constexpr int kExitFailed = 1, kExitDiverged = 3, kExitInterrupted = 130;

std::atomic<bool> g_stop{false};
extern "C" void onCfdSignal(int) {
  g_stop.store(true);
  app::stopRunsInFlight();
}

// One line of --plan: what the case is.
std::string describe(const CfdCase& c) {
  std::string s = c.body.kind == BodyKind::hull ? "hull" : c.body.kind == BodyKind::sphere ? "sphere" : "plate";
  if (c.tabulated)
    s = "web of " + c.tabulated->foot + " along the gait, " + numberText(c.tabulated->cycles) + " cycles of " +
        numberText(c.tabulated->period_s) + " s";
  else
    s += c.oscillation ? std::string(", ") + dofName(c.oscillation->dof) + " oscillation at " +
                             numberText(c.oscillation->frequency_hz) + " Hz"
                       : ", steady";
  s += ", V = " + numberText(c.speed_mps(), 4) + " m/s, Re = " + numberText(c.reynolds(), 3);
  s += std::string(", ") + (c.model == FlowModel::laminar ? "laminar" : "k-omega SST") + ", grid level " +
       std::to_string(c.grid.level);
  return s;
}

// The last message a case's folder holds (its summary's), for the diverged cases' lines.
int exitFor(const app::SweepOutcome& r, bool diverged_in_report) {
  if (r.stopped) return kExitInterrupted;
  if (r.diverged || diverged_in_report) return kExitDiverged;
  if (r.failed) return kExitFailed;
  return 0;
}

}  // namespace

int cfdCommand(const CfdArgs& a) {
  app::checkEngineOptions(
      {"castor cfd", int(a.plan) + int(a.collect) + int(!a.shard.empty()) + int(!a.only_cases.empty()) + int(a.engine != "local"),
       a.engine, a.scheduler, a.shards, a.max_running, a.sbatch_args});
  const unsigned jobs = app::checkedJobs(a.jobs, "cases");

  const Study study = loadStudy(a.study_path);
  if (study.viscosity_defaulted)
    std::cerr << "castor cfd: " << study.scene_path << " has no [fluid] kinematic_viscosity; using the default "
              << numberText(study.kinematic_viscosity_m2ps) << " m^2/s (fresh water at 20 C)\n";
  const std::string out = a.out_dir.empty() ? (fs::path("out") / "cfd" / study.name).string() : a.out_dir;

  std::vector<app::SweepRun> runs;
  for (const CfdCase& c : study.cases) {
    app::SweepRun r;
    r.id = c.id;
    runs.push_back(r);
  }
  auto caseOf = [&](const app::SweepRun& r) -> const CfdCase& {
    for (const CfdCase& c : study.cases)
      if (c.id == r.id) return c;
    throw std::logic_error("no case " + r.id);
  };
  if (!a.shard.empty()) {
    const auto [i, n] = app::parseShard(a.shard);
    runs = app::shardOf(runs, i, n);
  }
  if (!a.only_cases.empty()) {
    std::vector<app::SweepRun> picked;
    for (const std::string& id : a.only_cases) {
      auto it = std::find_if(runs.begin(), runs.end(), [&](const app::SweepRun& r) { return r.id == id; });
      if (it == runs.end())
        throw InputError(a.study_path, "--run " + id, "is not a case of this study (castor cfd --plan lists them)");
      picked.push_back(*it);
    }
    runs = picked;
  }

  if (a.plan) {
    for (const app::SweepRun& r : runs) std::cout << r.id << "\t" << describe(caseOf(r)) << "\n";
    std::cerr << "castor cfd: " << runs.size() << " cases of " << study.path << "\n";
    return 0;
  }
  if (a.collect) {
    const ReportOutcome rep = writeStudyReport(study, out, a.command_line);
    return rep.diverged ? kExitDiverged : rep.failed ? kExitFailed : 0;
  }

  const OpenFoam foam = findOpenFoam();
  std::vector<std::string> hashes;
  for (const app::SweepRun& r : runs) hashes.push_back(hashOfCase(caseOf(r)));
  auto finished = [&](std::size_t i) { return caseFinished(app::runDir(out, runs[i]), hashes[i]); };

  if (a.engine == "slurm") {
    app::SlurmOptions o;
    o.castor_exe = app::selfExe();
    o.spec_path = app::absolutePath(a.study_path);
    o.out_dir = app::absolutePath(out);
    o.shards = a.shards;
    o.max_running = a.max_running;
    o.sbatch_args = a.sbatch_args;
    o.subcommand = "cfd";
    std::vector<std::string> ids;
    for (const app::SweepRun& r : runs) ids.push_back(r.id);
    o.finished = [&](const std::string& id) {
      const auto it = std::find(ids.begin(), ids.end(), id);
      return finished(static_cast<std::size_t>(it - ids.begin()));
    };
    const app::SlurmSubmission s = app::submitToSlurm(ids, o);
    if (s.shards.empty())
      std::cout << "every case is finished; submitted only the collecting job " << s.collect_job << "\n";
    else
      std::cout << "submitted job array " << s.array_job << " (" << s.shards.size() << " of "
                << app::slurmShardCount(o, runs.size()) << " shards, " << s.array_script << ") and the collecting job "
                << s.collect_job << " (afterany)\n";
    std::cout << "report: " << (fs::path(o.out_dir) / "cfd.md").string() << " when job " << s.collect_job << " has run\n";
    return 0;
  }
  if (a.engine == "dask") {
    const std::string helper = app::sweepDaskHelper();
    const std::string exe = app::selfExe(), spec_abs = app::absolutePath(a.study_path), out_abs = app::absolutePath(out);
    std::vector<const char*> argv = {
        "/usr/bin/python3",  helper.c_str(), spec_abs.c_str(), "--out",     out_abs.c_str(), "--scheduler",
        a.scheduler.c_str(), "--castor",     exe.c_str(),      "--command", "cfd",           nullptr};
    std::cout.flush();
    execv(argv[0], const_cast<char* const*>(argv.data()));
    throw std::runtime_error("cannot run /usr/bin/python3 for the Dask helper: " + std::string(std::strerror(errno)));
  }

  // The whole study holds its folder exclusively while its cases run; a shard or a single case
  // (other shards and Dask's tasks run beside it) holds it shared. The report takes it exclusively.
  const bool whole = a.shard.empty() && a.only_cases.empty();
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
    throw InputError(out, "--out", "cannot create the output folder (" + (ec ? ec.message() : std::string("not a folder")) + ")");
  std::optional<io::FolderLock> lock;
  lock.emplace(out, whole ? io::FolderLock::Mode::exclusive : io::FolderLock::Mode::shared, a.command_line, "--out");

  app::installStopHandlers(onCfdSignal);
  app::PoolWork work;
  work.jobs = runs.size();
  work.dir = [&](std::size_t i) { return app::runDir(out, runs[i]); };
  work.finished = finished;
  work.label = "castor cfd";
  work.echo = "castor cfd case ";
  work.run = [&](std::size_t i, const std::atomic<bool>* stop) {
    const CfdCase& c = caseOf(runs[i]);
    // Finished by another castor cfd on this folder since the plan: its run.log stays its own
    // (runCase checks again with the folder locked).
    if (finished(i)) return 0;
    app::sendOutputToLog(app::runDir(out, runs[i]));
    std::printf("castor cfd case %s of %s: %s\n", c.id.c_str(), study.path.c_str(), describe(c).c_str());
    std::fflush(stdout);
    const CaseOutcome r = runCase(c, foam, app::runDir(out, runs[i]), stop, a.command_line + " (case " + c.id + ")");
    if (!r.message.empty()) std::printf("%s\n", r.message.c_str());
    return r.status == CaseStatus::completed ? 0 : r.status == CaseStatus::diverged ? kExitDiverged : kExitInterrupted;
  };
  app::SweepRunOptions o;
  o.out_dir = out;
  o.jobs = jobs;
  o.stop = &g_stop;
  const app::SweepOutcome r = app::runPoolLocally(work, o);
  std::cout << "castor cfd: " << r.total << " cases (" << r.skipped << " already done, " << r.completed << " completed, "
            << r.diverged << " diverged, " << r.failed << " failed, " << r.interrupted << " interrupted; " << r.retried
            << " retried)\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string dir = app::runDir(out, runs[i]);
    const std::string status = app::runFolderStatus(dir);
    if (status == "failed")
      std::cerr << "castor cfd: case " << runs[i].id << " failed: see " << dir << "/failed.json and " << dir << "/run.log\n";
    if (status == "diverged") std::cerr << "castor cfd: " << caseMessage(dir) << "\n";
  }
  if (r.stopped) {
    std::cerr << "castor cfd: interrupted; the finished cases are kept, run the same command again to resume\n";
    return kExitInterrupted;
  }
  bool diverged_in_report = false;
  if (whole) {
    lock.reset();
    const ReportOutcome rep = writeStudyReport(study, out, a.command_line);
    diverged_in_report = rep.diverged > 0;
  }
  return exitFor(r, diverged_in_report);
}

}  // namespace castor::cfd
