#include "castor/cfd/foam_runner.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace castor::cfd {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTools[] = {"blockMesh", "surfaceFeatureExtract", "snappyHexMesh", "checkMesh", "simpleFoam", "pimpleFoam"};
constexpr const char* kInstall =
    "castor cfd runs OpenFOAM (Debian 12: `sudo apt-get install openfoam`, OpenFOAM v1912; or `tools/install_deps.sh "
    "--cfd`)";

std::string findOnPath(const std::string& tool) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string p = path;
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = p.find(':', start);
    const std::string dir = p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty()) {
      const fs::path candidate = fs::path(dir) / tool;
      if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return dir;
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

}  // namespace

OpenFoam findOpenFoam() {
  OpenFoam f;
  for (const char* tool : kTools) {
    const std::string dir = findOnPath(tool);
    if (dir.empty())
      throw InputError("", "castor cfd", std::string("OpenFOAM is not installed: '") + tool + "' is not on PATH. " + kInstall);
    if (f.bin_dir.empty()) f.bin_dir = dir;
  }
  const char* env = std::getenv("WM_PROJECT_DIR");
  f.project_dir = env && *env ? env : "/usr/share/openfoam";
  if (!fs::is_regular_file(fs::path(f.project_dir) / "etc" / "controlDict"))
    throw InputError(f.project_dir, "WM_PROJECT_DIR",
                     "has no etc/controlDict, so OpenFOAM's tools cannot start; set WM_PROJECT_DIR to OpenFOAM's folder "
                     "(Debian: /usr/share/openfoam). " +
                         std::string(kInstall));
  return f;
}

ToolRun runTool(const OpenFoam& foam, const std::string& case_dir, const std::string& tool, const std::vector<std::string>& args,
                const std::atomic<bool>* stop) {
  ToolRun r;
  r.tool = tool;
  const std::string dir = fs::absolute(case_dir).lexically_normal().string();  // the child changes into it
  r.log_path = (fs::path(dir) / ("log." + tool)).string();
  const std::string exe = (fs::path(foam.bin_dir) / tool).string();
  std::vector<std::string> argv_s = {exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  const auto start = std::chrono::steady_clock::now();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start " + tool + ": " + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) _exit(127);
    if (::chdir(dir.c_str()) != 0) _exit(126);
    const int log = ::open(r.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log < 0) _exit(125);
    ::dup2(log, 1);
    ::dup2(log, 2);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, 0);
    ::setenv("WM_PROJECT_DIR", foam.project_dir.c_str(), 1);
    ::setenv("PWD", dir.c_str(), 1);  // OpenFOAM warns at every line otherwise
    // The signals castor catches are reset by exec; an ignored SIGINT (a background job) would
    // stay ignored, which is what the shell meant.
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    std::fprintf(stderr, "castor: cannot run %s: %s\n", exe.c_str(), std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  struct rusage usage {};
  bool term_sent = false;
  std::chrono::steady_clock::time_point term_at;
  for (;;) {
    const pid_t w = ::wait4(pid, &status, WNOHANG, &usage);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) throw std::runtime_error("waiting for " + tool + ": " + std::strerror(errno));
    if (stop && stop->load()) {
      if (!term_sent) {
        ::kill(pid, SIGTERM);
        term_sent = true;
        term_at = std::chrono::steady_clock::now();
        r.stopped = true;
      } else if (std::chrono::steady_clock::now() - term_at > std::chrono::seconds(5)) {
        ::kill(pid, SIGKILL);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.cpu_s = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

std::string logTail(const std::string& log_path, int max_lines) {
  std::ifstream in(log_path);
  std::deque<std::string> last;
  std::string line, fatal;
  bool in_fatal = false;
  int fatal_lines = 0;
  while (std::getline(in, line)) {
    if (line.find("FOAM FATAL") != std::string::npos) {
      in_fatal = true;
      fatal.clear();
      fatal_lines = 0;
    }
    const bool blank = line.find_first_not_of(" \t\r") == std::string::npos;
    if (in_fatal && !blank && fatal_lines < max_lines) {
      fatal += (fatal.empty() ? "" : " ") + line.substr(line.find_first_not_of(" \t"));
      ++fatal_lines;
    }
    if (!blank) {
      last.push_back(line);
      if (static_cast<int>(last.size()) > max_lines) last.pop_front();
    }
  }
  if (!fatal.empty()) return fatal;
  std::string s;
  for (const auto& l : last) s += (s.empty() ? "" : " | ") + l;
  return s;
}

std::string foamBuild(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line;
  for (int i = 0; i < 40 && std::getline(in, line); ++i)
    if (line.rfind("Build", 0) == 0) {
      const auto colon = line.find(':');
      if (colon == std::string::npos) return "";
      std::string v = line.substr(colon + 1);
      v.erase(0, v.find_first_not_of(' '));
      while (!v.empty() && (v.back() == ' ' || v.back() == '\r')) v.pop_back();
      return v;
    }
  return "";
}

}  // namespace castor::cfd
