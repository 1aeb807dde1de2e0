#pragma once
// Test helper: a real run folder, made by the castor executable on a short paper scene, and
// small utilities to run the command line.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace castor::test {

namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

inline CommandResult runCommand(const std::string& args) {
  CommandResult r;
  const std::string cmd = std::string(CASTOR_BINARY) + " " + args + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

/// A fresh folder under the system's temporary folder, removed at the end of the test.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) {
    path = fs::temp_directory_path() / ("castor_render_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string str() const { return path.string(); }
};

/// `castor run scenes/alternate.toml` for `duration_s` into `dir/run` (absolute scene path, so
/// the run folder resolves its robot from any working folder); the reference only unless `theory`.
inline std::string makeRun(const TempDir& dir, double duration_s, bool theory = false) {
  const std::string run = (dir.path / "run").string();
  const CommandResult r = runCommand(
      "run " + std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml --set simulation.duration=" + std::to_string(duration_s) +
      " --set analysis.settle_time=" + std::to_string(0.5 * duration_s) + (theory ? "" : " --no-theory") + " --out " + run);
  if (r.status != 0) throw std::runtime_error("castor run failed: " + r.output);
  return run;
}

inline void writeText(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace castor::test
