#pragma once
// Loads and validates a URDF with urdfdom. Supported: revolute and continuous joints in a tree.
// Fixed joints are merged into their parent link (mass, inertia and visuals lumped). Every link
// needs an <inertial> with positive mass and a positive-definite inertia that satisfies the
// triangle inequalities. Any problem is an InputError naming the file and the link or joint.

#include <string>
#include <vector>

#include "castor/robot/robot_model.hpp"

namespace castor::robot {

RobotModel loadUrdf(const std::string& path);

/// Warnings for the link's principal inertias that exceed what its mass can have inside its
/// visual geometry (meshes, or primitives' bounding boxes): about a principal axis through the
/// centre of mass, I <= m max(d^2) over the geometry. Empty if it has none. The loader collects
/// these in RobotModel::warnings.
std::vector<std::string> inertiaRealizabilityWarnings(const Link& link);

/// Same, from a string; `source_name` is used in messages and mesh paths resolve against `base_dir`.
/// Each call parses (robot::UrdfCache keeps robots for many loads).
RobotModel parseUrdf(const std::string& xml, const std::string& source_name, const std::string& base_dir);

}  // namespace castor::robot
