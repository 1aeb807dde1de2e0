#pragma once
// The --set list of one run of sweeps/default_gait.toml (its [set] and one point of its ranges),
// shared by the benchmarks of what such a run costs.

#include <string>
#include <vector>

#include "castor/scene/scene_loader.hpp"

namespace castor::bench {

inline std::vector<scene::Override> defaultGaitRunSets() {
  std::vector<scene::Override> sets = {{"theory.max_dt", "0.01"}, {"gait.frequency", "0.93"}};
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    sets.push_back({"gait.joints." + s + "_hip.offset_deg", "12.5"});
    sets.push_back({"gait.joints." + s + "_hip.amplitude_deg", "31.0"});
    sets.push_back({"gait.joints." + s + "_knee.amplitude_deg", "24.0"});
    sets.push_back({"gait.joints." + s + "_ankle.amplitude_deg", "27.0"});
    sets.push_back({"gait.joints." + s + "_knee.phase_lag_deg", "80.0"});
    sets.push_back({"gait.joints." + s + "_ankle.phase_lag_deg", "150.0"});
  }
  sets.push_back({"analysis.settle_time", "10"});
  return sets;
}

}  // namespace castor::bench
