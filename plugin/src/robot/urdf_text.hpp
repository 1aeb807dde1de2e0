#pragma once
// Private to the robot area: the URDF parser with the meshes it reads going through a cache
// (urdf_loader.cpp), for UrdfCache and the plain loaders.

#include <string>
#include <vector>

#include "castor/mesh/mesh_cache.hpp"
#include "castor/robot/robot_model.hpp"

namespace castor::robot::detail {

RobotModel parseUrdfText(const std::string& xml, const std::string& source_name, const std::string& base_dir,
                         mesh::MeshCache& meshes);
/// The text of a URDF file; InputError naming it if it is not a readable regular file.
std::string readUrdfFile(const std::string& path);
/// The folder a URDF's relative mesh paths resolve against.
std::string urdfFolder(const std::string& path);

}  // namespace castor::robot::detail
