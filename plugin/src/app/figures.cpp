#include "castor/app/figures.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "castor/app/shipped_tool.hpp"

extern char** environ;

namespace castor::app {

namespace fs = std::filesystem;

namespace {
constexpr const char* kPython = "/usr/bin/python3";  // Debian's, where python3-matplotlib installs
}

std::string plotScriptPath() { return shippedToolPath("plot_run.py"); }

std::string writeFigures(const std::string& run_dir, const std::string& shown_dir) {
  const std::string script = plotScriptPath();
  if (script.empty()) return "the plotting script is not at " + shippedToolPlacesText("plot_run.py");
  std::string python = kPython, dir = run_dir, script_arg = script, shown_flag = "--shown-as", shown = shown_dir;
  char* argv[] = {python.data(), script_arg.data(), dir.data(), shown.empty() ? nullptr : shown_flag.data(), shown.data(),
                  nullptr};
  pid_t pid = 0;
  const int err = posix_spawn(&pid, kPython, nullptr, nullptr, argv, environ);
  if (err != 0) return std::string("cannot start ") + kPython + ": " + std::strerror(err);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return std::string("waiting for ") + script + ": " + std::strerror(errno);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFSIGNALED(status)) return script + " was killed by signal " + std::to_string(WTERMSIG(status));
  return script + " exited with status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace castor::app
