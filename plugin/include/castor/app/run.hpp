#pragma once
// `castor run` as a library call: runs a scene's reference simulation, streams reference.csv,
// and writes summary.json (data first, then the summary; both through write-then-rename).

#include <atomic>
#include <string>

#include "castor/scene/scene.hpp"

namespace castor::app {

struct RunOptions {
  std::string out_dir = "out";
  bool progress = true;                       // on a terminal only
  const std::atomic<bool>* stop = nullptr;    // set asynchronously (SIGINT/SIGTERM) to stop cleanly
};

enum class RunStatus { completed, diverged, interrupted };

struct RunResult {
  RunStatus status = RunStatus::completed;
  std::string message;      // why it stopped early
  double simulated_s = 0.0;
  std::string summary_path;
};

/// Throws InputError if the output folder cannot be created (std::runtime_error if writing fails).
RunResult runScene(const scene::Scene& scene, const RunOptions& options);

/// Column names of reference.csv after the 13 posture columns.
std::vector<std::string> referenceExtraColumns(const scene::Scene& scene);

}  // namespace castor::app
