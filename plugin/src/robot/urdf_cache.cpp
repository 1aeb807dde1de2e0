#include "castor/robot/urdf_cache.hpp"

#include <algorithm>
#include <cstdlib>

#include "urdf_text.hpp"

namespace castor::robot {

namespace {

std::string envOrEmpty(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

}  // namespace

RobotModel UrdfCache::parse(const std::string& xml, const std::string& source_name, const std::string& base_dir,
                            mesh::MeshCache& meshes) {
  // package:// paths resolve through these variables, so they are part of what was parsed.
  std::string key = source_name;
  for (const std::string& part : {base_dir, envOrEmpty("ROS_PACKAGE_PATH"), envOrEmpty("AMENT_PREFIX_PATH"), xml})
    key += std::string(1, '\0') + part;
  std::shared_ptr<const RobotModel> found;
  std::vector<std::pair<std::string, std::string>> stamps;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = std::find_if(kept_.begin(), kept_.end(), [&](const Kept& k) { return k.key == key; });
    if (it != kept_.end()) {
      found = it->model;
      stamps = it->mesh_stamps;
    }
  }
  if (found) {
    bool unchanged = true;
    for (const auto& [path, stamp] : stamps) unchanged = unchanged && mesh::fileStamp(path) == stamp;
    if (unchanged) return *found;
  }
  Kept k{key, std::make_shared<const RobotModel>(detail::parseUrdfText(xml, source_name, base_dir, meshes)), {}};
  for (const Link& link : k.model->links)
    for (const Visual& v : link.visuals)
      if (v.shape == Visual::Shape::mesh) k.mesh_stamps.emplace_back(v.mesh_path, mesh::fileStamp(v.mesh_path));
  RobotModel model = *k.model;
  std::lock_guard<std::mutex> lock(mutex_);
  kept_.erase(std::remove_if(kept_.begin(), kept_.end(), [&](const Kept& old) { return old.key == key; }), kept_.end());
  if (kept_.size() >= kKept) kept_.erase(kept_.begin());
  kept_.push_back(std::move(k));
  return model;
}

RobotModel UrdfCache::load(const std::string& path, mesh::MeshCache& meshes) {
  return parse(detail::readUrdfFile(path), path, detail::urdfFolder(path), meshes);
}

}  // namespace castor::robot
