#pragma once
// Running OpenFOAM's tools on a case folder: finding the installation, one tool at a time in its
// own process (the case folder as its working directory, its output in log.<tool> there), the
// wall and CPU time it took, and a clean stop. The tool dies with the process that started it
// (PR_SET_PDEATHSIG), so a castor killed with SIGKILL leaves no solver writing into a case.

#include <atomic>
#include <string>
#include <vector>

#include "castor/core/errors.hpp"

namespace castor::cfd {

struct OpenFoam {
  std::string bin_dir;      // the folder the tools were found in (on PATH)
  std::string project_dir;  // WM_PROJECT_DIR given to every tool
};

/// The tools castor runs (blockMesh, surfaceFeatureExtract, snappyHexMesh, checkMesh, simpleFoam,
/// pimpleFoam) on PATH, and WM_PROJECT_DIR from the environment or Debian's /usr/share/openfoam
/// (without it every tool stops with "Could not find mandatory etc entry 'controlDict'").
/// InputError (exit status 2) saying what is missing and how to install OpenFOAM otherwise.
OpenFoam findOpenFoam();

struct ToolRun {
  std::string tool, log_path;
  int exit_status = 0;   // when it exited
  int signal = 0;        // when a signal ended it (SIGFPE: OpenFOAM's floating-point trap)
  bool stopped = false;  // the stop flag ended it
  double wall_s = 0.0, cpu_s = 0.0;
  bool ok() const { return !stopped && signal == 0 && exit_status == 0; }
};

/// Runs `tool args...` in `case_dir`, stdout and stderr to case_dir/log.<tool>. While it runs,
/// `stop` (if set) is polled; once true the tool gets SIGTERM, and SIGKILL 5 s later.
/// std::runtime_error if the process cannot be started.
ToolRun runTool(const OpenFoam& foam, const std::string& case_dir, const std::string& tool,
                const std::vector<std::string>& args = {}, const std::atomic<bool>* stop = nullptr);

/// The last lines of a log that say why a tool stopped ("--> FOAM FATAL ERROR" and what follows,
/// or the last non-empty line), for messages.
std::string logTail(const std::string& log_path, int max_lines = 6);

/// OpenFOAM's build as a tool's log header gives it, e.g. "OPENFOAM=1912 patch=200626"; "" if absent.
std::string foamBuild(const std::string& log_path);

}  // namespace castor::cfd
