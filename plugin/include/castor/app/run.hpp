#pragma once
// `castor run` as a library call: runs a scene's reference simulation, streams reference.csv,
// and writes summary.json (data first, then the summary; both through write-then-rename). The
// folder is locked for the run and the files are published together at the end
// (io/run_folder.hpp): another run into the same folder gets castor::InputError naming the
// process that has it; a write the system refuses gets castor::WriteError.
// Unless options.theory is off, the theory (theory/theory_simulation.hpp) steps in lockstep with
// the reference at the same dt, streams theory.csv, and the two are compared online
// (analysis/comparison.hpp): summary.json gains "theory" and "comparison", and the result carries
// the comparison table for the command line to print.

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "castor/control/controller.hpp"
#include "castor/scene/scene.hpp"

namespace castor::io {
class StagedRun;
}

namespace castor::app {

/// Makes the controller of a scene whose [control] type is "external". Called once for each
/// simulator (the reference and the theory each run their own instance on their own sensors, so
/// the two still compare like with like); the scene's [control] table still sets the rate, the
/// readings (ideal_sensors) and the modulation's bounds and slew rates.
using ControllerFactory = std::function<std::unique_ptr<control::Controller>(const scene::Scene&)>;

struct RunOptions {
  std::string out_dir = "out";
  bool progress = true;                     // on a terminal only
  const std::atomic<bool>* stop = nullptr;  // set asynchronously (SIGINT/SIGTERM) to stop cleanly
  bool theory = true;                       // run the theory alongside and compare (--no-theory: off)
  /// A run already staged by the caller (who adds files, the video, before it publishes):
  /// out_dir is then ignored and nothing is published. nullptr: runScene locks out_dir, stages
  /// and publishes itself.
  io::StagedRun* staged = nullptr;
  bool reference = true;  // false: the theory alone, no reference.csv (--no-reference)
  /// false: the theory alone keeps no theory.csv, only the summary (a sweep with keep =
  /// "summary"). Runs with the reference write their CSVs whatever this says.
  bool records = true;
  /// Required when the scene's control.type is "external", refused otherwise.
  ControllerFactory controller;
  /// More than app::kMaxRunSteps steps allowed (castor run --allow-long; run_length.hpp).
  bool allow_long = false;
};

enum class RunStatus { completed, diverged, interrupted };

struct RunResult {
  RunStatus status = RunStatus::completed;
  std::string message;  // why it stopped early
  double simulated_s = 0.0;
  std::string summary_path;
  std::string comparison_table;  // empty without the theory
  std::string posture_table;     // the reference's p-p, peak and mean angles and speeds
  std::string theory_message;    // why the theory stopped early, if it did
};

/// Everything a run checks before it touches anything, InputError naming the key otherwise:
/// checkControllerSource, checkTheoryStep (with the reference and the theory) and, when the
/// reference runs, its time step (reference::checkStepStability). runScene and RunSession call
/// it first; a caller that prepares the run folder itself calls it before.
void checkRun(const scene::Scene& scene, const RunOptions& options);
/// InputError naming control.type unless the scene's [control] type is "external" exactly when the
/// program supplies a controller (part of checkRun).
void checkControllerSource(const scene::Scene& scene, const ControllerFactory& controller);
/// InputError naming theory.max_dt when the scene sets it and the theory runs beside the
/// reference (in step with it) (part of checkRun).
void checkTheoryStep(const scene::Scene& scene, bool with_reference);

/// Throws InputError if the output folder cannot be created (std::runtime_error if writing fails).
RunResult runScene(const scene::Scene& scene, const RunOptions& options);

/// Column names of reference.csv after the 13 posture columns.
std::vector<std::string> referenceExtraColumns(const scene::Scene& scene);

/// Column names of theory.csv after the 13 posture columns: joint torques, then each hip's
/// wrench on the body and their sum (body axes, moment about the body's centre of mass).
std::vector<std::string> theoryExtraColumns(const scene::Scene& scene);

}  // namespace castor::app
