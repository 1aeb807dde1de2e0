#pragma once
// The paper's published figures for a run of a scene (io/paper_results.hpp): for one of the
// paper's scenes ([analysis] paper_scene) on a gait the paper ran, its maximum ADAMS-vs-MATLAB
// posture errors; for any other scene none.

#include <optional>

#include "castor/gait/gait.hpp"
#include "castor/io/paper_results.hpp"

namespace castor::app {

/// InputError naming the data file if castor's copy of it is missing or malformed.
std::optional<io::PaperMaxError> paperFigures(gait::GaitType type, bool paper_scene);

}  // namespace castor::app
