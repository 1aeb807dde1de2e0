#include "castor/app/paper_figures.hpp"

namespace castor::app {

std::optional<io::PaperMaxError> paperFigures(gait::GaitType type, bool paper_scene) {
  if (!paper_scene) return std::nullopt;
  switch (type) {  // the names of the scene's gait.type
    case gait::GaitType::alternate: return io::paperMaxError("alternate");
    case gait::GaitType::synchronous: return io::paperMaxError("synchronous");
    case gait::GaitType::phase_offset: return io::paperMaxError("phase_offset");
    case gait::GaitType::per_leg: return io::paperMaxError("per_leg");
    case gait::GaitType::none: return io::paperMaxError("none");
  }
  return std::nullopt;
}

}  // namespace castor::app
