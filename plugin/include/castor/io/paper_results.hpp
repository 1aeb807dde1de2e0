#pragma once
// The paper's published figures that castor shows beside its own, read from one data file,
// data/paper/published_results.json, which tools/plot_run.py reads too: per gait, the largest
// |ADAMS - MATLAB| posture error after the transient (Chen et al., sec. 6, conclusion 1;
// physics.md 7).

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace castor::io {

struct PaperMaxError {
  std::string gait;                          // as a scene's gait.type names it: "alternate"
  std::array<double, 3> roll_pitch_yaw_deg;  // deg
};

/// castor's copy of the file: dataDir()/data/paper/published_results.json.
std::string paperResultsPath();

/// Every gait's figures in the file, in the file's order. InputError naming the file and the key
/// for a file that is missing or not JSON, or a figure that is absent or not a finite number.
std::vector<PaperMaxError> readPaperMaxErrors(const std::string& path);

/// The figures for the gait named `gait` in castor's copy; nullopt if the paper gives none.
std::optional<PaperMaxError> paperMaxError(const std::string& gait);

}  // namespace castor::io
