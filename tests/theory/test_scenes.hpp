#pragma once
// Scenes for the theory tests: the shipped paper scenes with overrides, so the tests exercise the
// parameters the runs use.

#include <string>
#include <vector>

#include "castor/scene/scene_loader.hpp"

namespace castor::test {

inline scene::Scene paperScene(const std::string& name, std::vector<scene::Override> overrides) {
  return scene::loadScene(std::string(CASTOR_SOURCE_DIR) + "/scenes/" + name, overrides);
}

/// Every fluid force off (the reference's gravity stays on).
inline std::vector<scene::Override> fluidOff() {
  return {{"hydro.feet", "false"},       {"hydro.body", "false"},      {"hydro.buoyancy", "false"},
          {"hydro.added_mass", "false"}, {"hydro.limb_drag", "false"}, {"hydro.foot_added_mass", "false"}};
}

inline std::vector<scene::Override> concat(std::vector<scene::Override> a, const std::vector<scene::Override>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace castor::test
