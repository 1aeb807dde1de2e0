#pragma once
// The run pipeline behind runScene (app/run.hpp), advanced a few steps at a time: the reference,
// the theory in lockstep (or the theory alone), the sampled rows, the statistics, the online
// comparison and the summary. runScene drives one to its end while streaming the rows to the run
// folder; the Python module (python/) keeps the rows in memory, steps it between callbacks and
// writes the same files afterwards, byte for byte (wall times aside).

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "castor/app/run.hpp"
#include "castor/io/posture.hpp"
#include "castor/scene/scene.hpp"

namespace castor::reference {
class ReferenceSimulation;
}
namespace castor::theory {
class TheorySimulation;
}
namespace castor::sensors {
class SensorSet;
}

namespace castor::app {

/// Sampled rows of one output file: its columns and the values row after row.
struct RowTable {
  std::vector<std::string> columns;
  std::vector<double> values;  // row-major, rows() x columns.size(); empty when streamed to a file
  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
};

/// Which simulators a session runs, and whether the theory alone keeps its rows.
struct SessionOptions {
  bool reference = true;  // false: the theory alone (castor run --no-reference)
  bool theory = true;     // beside the reference, or alone
  bool records = true;    // the theory alone without its rows (a sweep's summaries only)
};

class RunSession {
 public:
  /// The scene must outlive the session. stream_dir: a prepared folder the rows are streamed to
  /// as reference.csv and theory.csv; "" keeps them in memory for write(). The t = 0 row is
  /// recorded here. controller: as RunOptions::controller. The scene must pass checkRun.
  RunSession(const scene::Scene& scene, const SessionOptions& options, const std::string& stream_dir = "",
             const ControllerFactory& controller = {});
  /// The reference, and the theory beside it if `theory`.
  RunSession(const scene::Scene& scene, bool theory, const std::string& stream_dir, const ControllerFactory& controller = {});
  ~RunSession();
  RunSession(const RunSession&) = delete;
  RunSession& operator=(const RunSession&) = delete;

  /// Steps of the whole run (of scene.dt, or of the theory's own step when it runs alone).
  std::size_t totalSteps() const;
  std::size_t stepsDone() const;
  /// Completed, diverged or interrupted: no more steps.
  bool finished() const;
  RunStatus status() const;
  /// Why the run stopped early ("" while running or when completed).
  const std::string& message() const;

  /// Up to n steps of scene.dt; fewer at the end of the scene or at a divergence. If *stop is
  /// set before a step the run is interrupted there (interrupt()). Returns the steps taken.
  std::size_t advance(std::size_t n, const std::atomic<bool>* stop = nullptr);
  /// Stops the run here, as a signal stops `castor run`: the last state computed is kept as a row.
  void interrupt();
  /// Simulated time now: the reference's, or the theory's when it runs alone, s.
  double time() const;
  /// Ends the run (interrupting it if it has not finished), closes streamed files and builds the
  /// summary (without run_id and the files' record, which publishing adds); idempotent. The
  /// result's summary_path is set by runScene and write().
  const RunResult& finish();
  /// summary.json's text; finish() first.
  const std::string& summaryJson() const;
  /// Publishes reference.csv, theory.csv and summary.json of an in-memory session as one run
  /// into a folder, locked and staged as `castor run` does (io/run_folder.hpp); finish() first.
  /// Returns summary.json's path.
  std::string write(const std::string& out_dir) const;

  const scene::Scene& scene() const;
  /// False for the theory alone; reference(), referencePosture() and referenceRows() then throw
  /// std::logic_error.
  bool hasReference() const;
  reference::ReferenceSimulation& reference();
  const reference::ReferenceSimulation& reference() const;
  /// Null without the theory (not asked for, or the scene is not one it models).
  theory::TheorySimulation* theory();
  /// Why the theory was skipped ("" if it runs or was not asked for).
  const std::string& theoryUnsupported() const;
  bool theoryRunning() const;
  /// Reference posture now (unwrapped against the last recorded sample).
  io::PostureSample referencePosture() const;
  io::PostureSample theoryPosture() const;
  /// The reference's sensors with their held readings (physics.md 4.8); null if the scene mounts none.
  const sensors::SensorSet* referenceSensors() const;
  const RowTable& referenceRows() const;
  /// Null without the theory or, alone, without its rows.
  const RowTable* theoryRows() const;

 private:
  friend RunResult runScene(const scene::Scene& scene, const RunOptions& options);
  struct Checked {};  // runScene has run checkRun before it prepared the folder
  RunSession(const scene::Scene& scene, const SessionOptions& options, const std::string& stream_dir,
             const ControllerFactory& controller, Checked);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace castor::app
