#pragma once
// castor view's window (GLFW): steps the host's simulation in real time (times a speed) and
// shows each frame the off-screen renderer draws, copied to the window unchanged, so the window
// shows exactly the picture castor.Renderer and castor render draw. Inside the live module.
//
// Keys: space pause/run, right arrow or '.' one internal step (pauses), '+'/'-' (or up/down)
// speed x2 / x0.5 within x0.25..x4, r the scene's camera again, s a screenshot (PNG in the
// current folder), q or Esc close. Mouse: left drag orbits about the body, right (or middle)
// drag pans, the wheel zooms.

#include "live_module_abi.hpp"

namespace castor::render::live {

/// Returns when the window is closed. InputError (castor view exits 2) if no window can be opened
/// (no display); std::runtime_error for a GL failure.
void runViewer(const Scenery& scenery, const ViewOptions& options, Source& source);

}  // namespace castor::render::live
