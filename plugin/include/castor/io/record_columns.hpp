#pragma once
// The names of the per-joint and per-foot columns of reference.csv and theory.csv, defined once
// for the run that writes them (app/run.cpp) and the readers that look them up (the renderer's
// run data). The first 13 columns are io::kPostureColumns (posture.hpp).

#include <string>

namespace castor::io {

inline std::string jointAngleColumn(const std::string& joint) { return "q_" + joint + "_rad"; }
inline std::string jointTorqueColumn(const std::string& joint) { return "tau_" + joint + "_Nm"; }
inline std::string jointRateColumn(const std::string& joint) { return "qd_" + joint + "_radps"; }
inline std::string jointPowerColumn(const std::string& joint) { return "power_" + joint + "_W"; }
/// A foot's web area normal to the flow, m^2 (its link's name).
inline std::string webAreaColumn(const std::string& foot_link) { return foot_link + "_area_m2"; }

}  // namespace castor::io
