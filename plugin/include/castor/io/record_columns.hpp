#pragma once
// The names of the per-joint, per-foot and per-hip columns of reference.csv and theory.csv,
// defined once for the run that writes them (app/record_table.cpp, whose table pairs each name
// with its value) and the readers that look them up (the renderer's run data). The first 13
// columns are io::kPostureColumns (posture.hpp).

#include <string>

namespace castor::io {

inline std::string jointAngleColumn(const std::string& joint) { return "q_" + joint + "_rad"; }
inline std::string jointTorqueColumn(const std::string& joint) { return "tau_" + joint + "_Nm"; }
inline std::string jointRateColumn(const std::string& joint) { return "qd_" + joint + "_radps"; }
inline std::string jointPowerColumn(const std::string& joint) { return "power_" + joint + "_W"; }
/// A foot's web area normal to the flow, m^2 (its link's name).
inline std::string webAreaColumn(const std::string& foot_link) { return foot_link + "_area_m2"; }
/// A foot's drag and lift along world axis 0-2 (x, y, z), N; its angle of attack, rad.
inline std::string footDragColumn(const std::string& foot_link, int axis) { return foot_link + "_drag_" + "xyz"[axis] + "_W_N"; }
inline std::string footLiftColumn(const std::string& foot_link, int axis) { return foot_link + "_lift_" + "xyz"[axis] + "_W_N"; }
inline std::string footAlphaColumn(const std::string& foot_link) { return foot_link + "_alpha_rad"; }
/// The theory's wrench of a hip (its joint's name, or "total") on the body, body axes: component
/// 0-2 the force (N), 3-5 the moment about the body's centre of mass (N m).
inline std::string hipWrenchColumn(const std::string& hip, int component) {
  static const char* const kPart[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  return "hip_wrench_on_body_" + hip + "_" + kPart[component] + (component < 3 ? "_B_N" : "_B_Nm");
}

}  // namespace castor::io
