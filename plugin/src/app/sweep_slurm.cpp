#include "castor/app/sweep_slurm.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "castor/app/sweep_results.hpp"
#include "castor/core/errors.hpp"
#include "castor/io/csv_writer.hpp"

namespace castor::app {

namespace fs = std::filesystem;

namespace {

std::string sq(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string header(const SlurmOptions& o, const std::string& name, const std::string& log) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by castor " << o.subcommand << " --engine slurm for " << o.spec_path << "\n"
    << "#SBATCH --job-name=" << name << "\n"
    << "#SBATCH --output=" << (fs::path(o.out_dir) / "slurm" / log).string() << "\n";
  return s.str();
}

// Runs sbatch with the script and returns its job id (--parsable prints "id[;cluster]").
std::string sbatch(const std::vector<std::string>& args, const std::string& script) {
  std::string cmd = "sbatch --parsable";
  for (const auto& a : args) cmd += " " + sq(a);
  cmd += " " + sq(script) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot start sbatch");
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) text += buf;
  const int status = pclose(p);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (status != 0 || text.empty() || text.find_first_not_of("0123456789;_-abcdefghijklmnopqrstuvwxyz") != std::string::npos) {
    // Most often this machine is no Slurm client: say so, with sbatch's own words after it.
    std::string why;
    const char* conf = std::getenv("SLURM_CONF");
    std::error_code ec;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      why = "sbatch is not installed here (Debian: slurm-wlm, or slurm-client on a submit host)";
    else if (!(conf && fs::exists(conf, ec)) && !fs::exists("/etc/slurm/slurm.conf", ec))
      why = std::string("this machine has no Slurm configuration (no ") + (conf ? conf : "$SLURM_CONF") +
            ", no /etc/slurm/slurm.conf, and no configless DNS record answered); run the sweep on a submit host of the cluster";
    else
      why = "sbatch refused the job";
    std::string first = text.substr(0, text.find('\n'));
    throw InputError("", "--engine slurm", why + " (" + cmd.substr(0, cmd.size() - 5) + ": " + first + ")");
  }
  return text.substr(0, text.find(';'));
}

}  // namespace

std::size_t slurmShardCount(const SlurmOptions& o, std::size_t runs) {
  const std::size_t n = o.shards ? o.shards : (runs + 99) / 100;
  return std::max<std::size_t>(1, std::min(n, runs));
}

std::string slurmArrayScript(const SlurmOptions& o, std::size_t shard_count) {
  std::ostringstream s;
  s << header(o, "castor-" + o.subcommand, "shard-%a.log")
    << "# One task per shard; each runs its runs with the local pool on the task's CPUs and skips\n"
    << "# the finished ones. N = " << shard_count << " is written out: a resubmitted array lists only\n"
    << "# the shards still to do, and $SLURM_ARRAY_TASK_COUNT would count those.\n"
    << "set -u\n"
    << "exec " << sq(o.castor_exe) << " " << o.subcommand << " " << sq(o.spec_path) << " --out " << sq(o.out_dir)
    << " --shard \"$SLURM_ARRAY_TASK_ID/" << shard_count << "\" -j \"${SLURM_CPUS_PER_TASK:-1}\""
    << (o.allow_long ? " --allow-long" : "") << "\n";
  return s.str();
}

std::string slurmCollectScript(const SlurmOptions& o) {
  std::ostringstream s;
  s << header(o, "castor-" + o.subcommand + "-collect", "collect.log") << "set -u\n"
    << "exec " << sq(o.castor_exe) << " " << o.subcommand << " " << sq(o.spec_path) << " --out " << sq(o.out_dir)
    << " --collect\n";
  return s.str();
}

std::string slurmArraySpec(const std::vector<std::size_t>& shards, std::size_t max_running) {
  std::string s;
  for (std::size_t i = 0; i < shards.size();) {
    std::size_t j = i;
    while (j + 1 < shards.size() && shards[j + 1] == shards[j] + 1) ++j;
    s += (s.empty() ? "" : ",") + std::to_string(shards[i]);
    if (j > i) s += "-" + std::to_string(shards[j]);
    i = j + 1;
  }
  if (max_running) s += "%" + std::to_string(max_running);
  return s;
}

SlurmSubmission submitToSlurm(const std::vector<std::string>& ids, const SlurmOptions& o) {
  SlurmSubmission sub;
  const std::size_t n = slurmShardCount(o, ids.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = i; k < ids.size(); k += n)
      if (!(o.finished ? o.finished(ids[k]) : inspectRunFolder(runDir(o.out_dir, ids[k])).done)) {
        sub.shards.push_back(i);
        break;
      }
  const fs::path dir = fs::path(o.out_dir) / "slurm";
  fs::create_directories(dir);
  sub.array_script = (dir / "array.sbatch").string();
  sub.collect_script = (dir / "collect.sbatch").string();
  io::writeFileAtomically(sub.array_script, slurmArrayScript(o, n));
  io::writeFileAtomically(sub.collect_script, slurmCollectScript(o));
  std::vector<std::string> args = o.sbatch_args;
  if (!sub.shards.empty()) {
    std::vector<std::string> a = args;
    a.push_back("--array=" + slurmArraySpec(sub.shards, o.max_running));
    sub.array_job = sbatch(a, sub.array_script);
    args.push_back("--dependency=afterany:" + sub.array_job);
  }
  sub.collect_job = sbatch(args, sub.collect_script);
  return sub;
}

}  // namespace castor::app
