#pragma once
// What one picture shows: the reference robot (solid), the theory's posture (a translucent
// ghost), the foot forces and the heads-up numbers. Built from a run's data by run_data.hpp, or
// by hand (benchmarks, tests, a user's program).

#include <optional>
#include <string>
#include <vector>

#include "castor/core/euler.hpp"
#include "castor/robot/robot_model.hpp"

namespace castor::render {

/// A webbed foot whose mesh the renderer narrows as the web contracts: the mesh is scaled along
/// `width_axis_L` about the plane through `centre_L` by (area / area_extended). The web spans the
/// foot's length and its width, so the width follows the area.
struct WebFoot {
  int link = -1;
  Vec3 centre_L = Vec3::Zero();
  Vec3 width_axis_L = Vec3::UnitY();
  double area_extended_m2 = 0.0;
};

struct RobotPose {
  robot::Pose T_W_root = robot::Pose::Identity();  // body link frame in world
  Eigen::VectorXd q_rad;                           // joint angles, RobotModel joint order
  std::vector<double> web_area_m2;                 // one per WebFoot given to the renderer; empty: extended
};

struct ForceArrow {
  enum class Kind { drag, lift };
  Kind kind = Kind::drag;
  Vec3 origin_W = Vec3::Zero();  // where the force acts, m
  Vec3 force_W_N = Vec3::Zero();
};

struct Hud {
  std::string gait;    // e.g. "alternate 1.00 Hz"
  EulerZYX reference;  // as recorded (unwrapped), rad
  std::optional<EulerZYX> theory;
};

struct Frame {
  double t_s = 0.0;
  RobotPose reference;
  std::optional<RobotPose> theory;  // drawn as the ghost when present
  std::vector<ForceArrow> arrows;
  double camera_heading_rad = 0.0;  // world yaw the tracking cameras look along (see camera.hpp)
  Hud hud;
};

}  // namespace castor::render
