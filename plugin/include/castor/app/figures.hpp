#pragma once
// `castor run --figures`: the run's figures (posture, posture error, joint torques, sensors) made
// by tools/plot_run.py, the same script a user runs by hand, on a run folder castor has just
// written. The script is found installed (<datadir>/castor/plot_run.py) or in the source tree
// castor was built from, and run with Debian's /usr/bin/python3 (numpy and matplotlib).

#include <string>

namespace castor::app {

/// The plotting script castor would run; "" if neither the installed nor the source tree's is there.
std::string plotScriptPath();

/// Runs the plotting script on `run_dir` (which must hold a consistent run: its summary.json and
/// the files it records); the script's output goes to castor's, naming the figures as they will
/// be in `shown_dir` when it is given (a staged run's published folder). Returns "" on success,
/// otherwise what went wrong (the script missing, the interpreter missing, its exit status).
std::string writeFigures(const std::string& run_dir, const std::string& shown_dir = "");

}  // namespace castor::app
