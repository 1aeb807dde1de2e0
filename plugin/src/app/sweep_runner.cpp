#include "castor/app/sweep_runner.hpp"

#include <fcntl.h>
#include <malloc.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "castor/app/run.hpp"
#include "castor/app/sweep_results.hpp"
#include "castor/core/errors.hpp"
#include "castor/io/run_folder.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::app {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxInFlight = 1024;
// Pids of the runs in flight, read by stopRunsInFlight from a signal handler.
volatile sig_atomic_t g_in_flight[kMaxInFlight];

std::atomic<bool> g_child_stop{false};
extern "C" void onChildSignal(int) { g_child_stop.store(true); }

constexpr int kExitDiverged = 3;
constexpr int kExitInterrupted = 130;
constexpr int kExitInput = 2;

// One `castor run` of the scene with the run's overrides, in the pool's child. The run folder is
// locked before anything in it is touched, its log included: a folder another process holds is left
// as it is.
int runSceneChild(const SweepSpec& spec, const SweepRun& run, const std::string& dir, bool allow_long,
                  const std::atomic<bool>* stop, scene::LoadCache* cache) {
  std::unique_ptr<io::StagedRun> stage;
  try {
    stage = std::make_unique<io::StagedRun>(dir, "castor sweep " + spec.path + " (run " + run.id + ")");
  } catch (const InputError&) {
    return kExitFolderBusy;
  }
  sendOutputToLog(dir);
  std::error_code ec;
  fs::remove(fs::path(dir) / "failed.json", ec);  // an earlier attempt's
  std::vector<scene::Override> overrides;
  for (const auto& [k, v] : run.sets) overrides.push_back({k, v});
  std::printf("castor run %s --out %s %s%s%s\n", spec.scene_path.c_str(), dir.c_str(), run.setList().c_str(),
              spec.simulators == SweepSimulators::reference ? " --no-theory"
              : spec.simulators == SweepSimulators::theory  ? " --no-reference"
                                                            : "",
              allow_long ? " --allow-long" : "");
  // The scene with these overrides passed validateRuns (step stability included) before any
  // run started; loading it again is what the run needs.
  const scene::Scene sc =
      cache ? scene::loadScene(spec.scene_path, overrides, *cache) : scene::loadScene(spec.scene_path, overrides);
  RunOptions o;
  o.out_dir = dir;
  o.progress = false;
  o.stop = stop;
  o.theory = spec.simulators != SweepSimulators::reference;
  o.reference = spec.simulators != SweepSimulators::theory;
  o.records = spec.keep_all;
  o.allow_long = allow_long;
  o.staged = stage.get();
  const RunResult r = runScene(sc, o);
  if (!r.message.empty()) std::printf("%s\n", r.message.c_str());
  if (!r.theory_message.empty()) std::printf("%s\n", r.theory_message.c_str());
  const int code = r.status == RunStatus::completed ? 0 : r.status == RunStatus::diverged ? kExitDiverged : kExitInterrupted;
  // keep = "summary": the CSVs are dropped before the run is published, so its summary records
  // only what the folder keeps and castor check finds it whole.
  if (!spec.keep_all && code != kExitInterrupted) {
    fs::remove(fs::path(stage->stagingDir()) / "reference.csv", ec);
    fs::remove(fs::path(stage->stagingDir()) / "theory.csv", ec);
  }
  stage->publish();
  return code;
}

// The child: job `index` of the pool. Never returns.
[[noreturn]] void runChild(const PoolWork& work, std::size_t index) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() == 1) _exit(kExitInterrupted);  // the pool died before prctl took effect
  struct sigaction sa {};
  sa.sa_handler = onChildSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  int code = 1;
  try {
    code = work.run(index, &g_child_stop);
  } catch (const InputError& e) {
    std::fprintf(stderr, "castor: %s\n", e.what());
    code = kExitInput;
  } catch (const WriteError& e) {
    std::fprintf(stderr, "castor: %s\n", e.what());
    code = 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "castor: %s\n", e.what());
    code = 1;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  _exit(code);
}

std::string lastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string describeExit(int status, const std::string& dir, const std::string& echo) {
  std::string m;
  if (WIFSIGNALED(status)) {
    m = "killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  } else {
    m = "exited with status " + std::to_string(WEXITSTATUS(status));
  }
  const std::string last = lastLine((fs::path(dir) / "run.log").string());
  if (!last.empty() && last.rfind(echo, 0) != 0) m += ": " + last;
  return m;
}

std::string clock(double s) {
  if (!(s >= 0.0) || s > 1e7) return "?";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

class ProgressLine {
 public:
  ProgressLine(bool enabled, std::size_t total, std::size_t skipped, std::string label)
      : enabled_(enabled),
        tty_(isatty(2) != 0),
        total_(total),
        skipped_(skipped),
        label_(std::move(label)),
        start_(std::chrono::steady_clock::now()) {}

  void show(std::size_t done_now, std::size_t failed, std::size_t running, bool final = false) {
    if (!enabled_) return;
    const std::size_t done = skipped_ + done_now;
    const std::size_t to_do = total_ - skipped_;
    const std::size_t decile = to_do ? done_now * 10 / to_do : 10;
    if (!tty_ && !final && decile == last_decile_) return;
    last_decile_ = decile;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done_now ? elapsed / static_cast<double>(done_now) * static_cast<double>(to_do - done_now) : -1.0;
    constexpr int kWidth = 24;
    const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "%s%s [%s] %zu/%zu done (%zu skipped), %zu failed, %zu running, %s %s%s", tty_ ? "\r" : "",
                 label_.c_str(), bar.c_str(), done, total_, skipped_, failed, running, final ? "took" : "ETA",
                 clock(final ? elapsed : eta).c_str(), tty_ && !final ? "  " : "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_, tty_;
  std::size_t total_, skipped_;
  std::string label_;
  std::size_t last_decile_ = static_cast<std::size_t>(-1);
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

void sendOutputToLog(const std::string& dir) {
  const int log = ::open((fs::path(dir) / "run.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) return;  // the output stays where it was: the pool's own stderr
  std::fflush(stdout);
  std::fflush(stderr);
  dup2(log, 1);
  dup2(log, 2);
  ::close(log);
}

void stopRunsInFlight() {
  for (int i = 0; i < kMaxInFlight; ++i)
    if (g_in_flight[i] > 0) kill(static_cast<pid_t>(g_in_flight[i]), SIGTERM);
}

namespace {

// The --set list of an identity record, as one key: which run of the sweep it was.
std::string setsKey(const nlohmann::json& record) {
  std::string k;
  if (record.contains("sets") && record["sets"].is_array())
    for (const auto& s : record["sets"])
      if (s.is_string()) k += s.get<std::string>() + "\n";
  return k;
}

std::string setsKey(const SweepRun& r) {
  std::string k;
  for (const auto& [key, v] : r.sets) k += key + "=" + v + "\n";
  return k;
}

// The identity records of the run folders that are not this sweep's runs now, by --set list:
// earlier runs of the same combinations, whose scene or settings have changed since.
std::unordered_map<std::string, std::string> earlierRuns(const std::string& out_dir, const std::unordered_set<std::string>& ids) {
  std::unordered_map<std::string, std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(out_dir) / "runs", ec)) {
    const std::string id = e.path().filename().string();
    if (ids.count(id)) continue;
    std::ifstream in(e.path() / "identity.json");
    if (!in) continue;
    std::stringstream text;
    text << in.rdbuf();
    try {
      out[setsKey(nlohmann::json::parse(text.str()))] = text.str();
    } catch (const nlohmann::json::exception&) {
    }
  }
  return out;
}

}  // namespace

SweepOutcome runSweepLocally(const SweepRunList& runs, const SweepRunOptions& opt) {
  const SweepSpec& spec = runs.plan->spec();
  std::vector<char> done(runs.size(), 0);
  std::map<std::string, std::size_t> redone;
  std::optional<std::unordered_map<std::string, std::string>> earlier;  // read when first needed
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string dir = runDir(opt.out_dir, runs.ids[k]);
    const RunFolderVerdict v = inspectRunFolder(dir);
    if (v.done) {
      done[k] = 1;
      continue;
    }
    if (!v.problem.empty()) {
      ++redone["its files no longer match its summary (castor check: " + v.problem + ")"];
    } else if (v.status.empty() && !fs::exists(dir)) {
      if (!earlier) {
        std::unordered_set<std::string> ids(runs.ids.begin(), runs.ids.end());
        earlier = earlierRuns(opt.out_dir, ids);
      }
      if (earlier->empty()) continue;
      const auto it = earlier->find(setsKey(runs.plan->run(runs.indices[k])));
      if (it != earlier->end()) {
        const std::string what = identityChange(it->second, runs.identityRecord(k));
        ++redone["changed since it ran: " + (what.empty() ? std::string("its identity") : what)];
      }
    }
  }
  PoolWork work;
  work.jobs = runs.size();
  work.dir = [&](std::size_t k) { return runDir(opt.out_dir, runs.ids[k]); };
  work.finished = [&](std::size_t k) { return done[k] != 0; };
  work.first_attempt = [&](std::size_t k) { writeIdentity(runDir(opt.out_dir, runs.ids[k]), runs.identityRecord(k)); };
  work.run = [&](std::size_t k, const std::atomic<bool>* stop) {
    return runSceneChild(spec, runs.at(k), runDir(opt.out_dir, runs.ids[k]), opt.allow_long, stop, opt.cache);
  };
  SweepOutcome out = runPoolLocally(work, opt);
  out.redone.assign(redone.begin(), redone.end());
  return out;
}

SweepOutcome runPoolLocally(const PoolWork& work, const SweepRunOptions& opt) {
  SweepOutcome out;
  out.total = work.jobs;
  std::deque<std::pair<std::size_t, int>> queue;  // job index, attempts so far
  for (std::size_t i = 0; i < work.jobs; ++i) {
    if (work.finished(i))
      ++out.skipped;
    else
      queue.emplace_back(i, 0);
  }
  const std::size_t jobs = std::max<std::size_t>(1, std::min<std::size_t>(opt.jobs, kMaxInFlight));
  std::map<pid_t, std::pair<std::size_t, int>> running;  // pid -> run, attempts including this one
  auto stopping = [&] { return opt.stop && opt.stop->load(); };
  ProgressLine progress(opt.progress, out.total, out.skipped, work.label);
  std::size_t finished_now = 0;
  progress.show(0, 0, 0);

  while (!running.empty() || (!queue.empty() && !stopping())) {
    while (!stopping() && !queue.empty() && running.size() < jobs) {
      const auto [k, attempts] = queue.front();
      queue.pop_front();
      const std::string dir = work.dir(k);
      std::error_code ec;
      fs::create_directories(dir, ec);
      if (ec) throw WriteError(dir, "a run's folder", ec.message());
      if (attempts == 0 && work.first_attempt) work.first_attempt(k);
      std::fflush(stdout);
      std::fflush(stderr);
      // Validating every combination leaves free chunks over many heap pages. Handing them back
      // before the fork gives the run fewer pages to inherit: less page table to copy, fewer
      // copy-on-write faults, a shorter consolidation of the free lists on the child's first
      // large allocation (benchmarks/README.md, "Sweeps", measures the run's CPU with and without).
      malloc_trim(0);
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) runChild(work, k);
      running[pid] = {k, attempts + 1};
      for (int s = 0; s < kMaxInFlight; ++s)
        if (g_in_flight[s] == 0) {
          g_in_flight[s] = pid;
          break;
        }
      if (stopping()) kill(pid, SIGTERM);  // the signal came while it was being started
    }
    progress.show(finished_now, out.failed, running.size());
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;  // a stop request: the loop launches nothing more
      throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    for (int s = 0; s < kMaxInFlight; ++s)
      if (g_in_flight[s] == pid) g_in_flight[s] = 0;
    const auto [k, attempts] = it->second;
    running.erase(it);
    const std::string dir = work.dir(k);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    const std::string folder = runFolderStatus(dir);
    if ((code == 0 && folder == "completed") || (code == kExitDiverged && folder == "diverged")) {
      ++(code == 0 ? out.completed : out.diverged);
      ++finished_now;
    } else if (code == kExitFolderBusy) {
      ++out.busy;  // another process has the folder: its run, not ours
      ++finished_now;
    } else if (code == kExitInterrupted && stopping()) {
      ++out.interrupted;
    } else if (code != kExitInput && attempts < 2 && !stopping()) {
      ++out.retried;
      queue.emplace_front(k, attempts);
    } else if (stopping() && code != kExitInput) {
      ++out.interrupted;  // killed on the way out: still to do
    } else {
      writeFailed(dir, describeExit(status, dir, work.echo) + (attempts > 1 ? " (after a retry)" : ""));
      ++out.failed;
      ++finished_now;
    }
  }
  out.stopped = stopping();
  progress.show(finished_now, out.failed, 0, true);
  return out;
}

}  // namespace castor::app
