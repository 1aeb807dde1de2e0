#pragma once
// One CFD case from its description to a run folder, DIR (a study's OUT/runs/<case id>/), written
// as `castor run` writes its folders (io/run_folder.hpp: locked while the case runs, staged,
// published whole with summary.json recording each file's size and SHA-256):
//   1. the OpenFOAM case is written into the staging folder's foam/ (case_writer.hpp);
//   2. blockMesh, surfaceFeatureExtract, snappyHexMesh -overwrite, checkMesh and the solver run
//      there, one after the other (foam_runner.hpp);
//   3. the forces, residuals and y+ are read (force_history.hpp) and DIR gets forces.csv (the
//      history, body axes), residuals.csv, the tools' logs (log.<tool>) and summary.json: status
//      ("completed", "diverged" or "interrupted"), the case's hash, OpenFOAM's build, cells,
//      iterations, y+ range, wall and CPU time per tool, and the case's result: the converged
//      force and moment with their change over the last iterations (steady), or the first
//      harmonic of the force along the oscillated degree of freedom with the added mass and
//      damping it gives (oscillating);
//   4. the OpenFOAM case itself (mesh, fields) is removed with the staging folder when the run is
//      published: what is kept is small.
// A solver that stops on a floating-point trap, or a force history with a value that is not
// finite or beyond 10^4 times the dynamic pressure's force, is a diverged case: its history up to
// there is kept and the summary names the solver's log.

#include <atomic>
#include <string>

#include "castor/cfd/cfd_case.hpp"
#include "castor/cfd/foam_runner.hpp"

namespace castor::cfd {

enum class CaseStatus { completed, diverged, interrupted };

struct CaseOutcome {
  CaseStatus status = CaseStatus::completed;
  std::string message;  // for a diverged or interrupted case: what happened, naming the log
  std::string summary_path;
};

/// Runs the case into `dir`. InputError if the folder is locked by another process; WriteError if
/// a file cannot be written; std::runtime_error if a meshing tool fails (its log's last lines).
CaseOutcome runCase(const CfdCase& c, const OpenFoam& foam, const std::string& dir, const std::atomic<bool>* stop,
                    const std::string& holder);

/// True if `dir` holds a finished run (completed or diverged) of exactly this case: its summary's
/// case hash is the hash of the case as it would be written now. A case whose inputs changed (its
/// study, scene or hull) is therefore run again.
bool caseFinished(const std::string& dir, const std::string& case_hash);

/// The message a case folder's summary.json holds (a diverged case's, naming its log); "" if none.
std::string caseMessage(const std::string& dir);

/// The case's hash (caseHash(caseFiles(c))).
std::string hashOfCase(const CfdCase& c);

}  // namespace castor::cfd
