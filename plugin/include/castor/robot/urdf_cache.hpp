#pragma once
// Parsed URDF robots kept by whoever loads many scenes (a sweep: one robot, every run loaded twice),
// so that a robot is parsed and its meshes read once. A kept robot is given again for the same
// text, file name, folder and package paths while every mesh it read is unchanged (fileStamp).

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "castor/mesh/mesh_cache.hpp"
#include "castor/robot/robot_model.hpp"

namespace castor::robot {

/// Safe to share between threads (one mutex; a robot missing from the cache is parsed outside it).
/// Keeps the last kKept robots; a forked process inherits them.
class UrdfCache {
 public:
  static constexpr std::size_t kKept = 4;

  UrdfCache() = default;
  UrdfCache(const UrdfCache&) = delete;
  UrdfCache& operator=(const UrdfCache&) = delete;

  /// parseUrdf(xml, source_name, base_dir), its meshes read through `meshes`.
  RobotModel parse(const std::string& xml, const std::string& source_name, const std::string& base_dir, mesh::MeshCache& meshes);
  /// loadUrdf(path), its meshes read through `meshes`.
  RobotModel load(const std::string& path, mesh::MeshCache& meshes);

 private:
  struct Kept {
    std::string key;  // source name, folder, package paths, text
    std::shared_ptr<const RobotModel> model;
    std::vector<std::pair<std::string, std::string>> mesh_stamps;  // path, fileStamp
  };
  std::mutex mutex_;
  std::vector<Kept> kept_;  // oldest first
};

}  // namespace castor::robot
