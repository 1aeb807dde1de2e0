#include "castor/mesh/mesh_cache.hpp"

#include <sstream>

namespace castor::mesh {

namespace {

// Identifies a mesh file's contents: its path, the scale and fileStamp; "" when the file cannot
// be examined (nothing is kept then).
std::string fileKey(const std::string& path, const Vec3& scale) {
  const std::string stamp = fileStamp(path);
  if (stamp.empty()) return "";
  std::ostringstream key;
  key.precision(17);
  key << path << '|' << scale.x() << ',' << scale.y() << ',' << scale.z() << '|' << stamp;
  return key.str();
}

}  // namespace

std::vector<Vec3> MeshCache::vertices(const std::string& path, const Vec3& scale) {
  const std::string key = fileKey(path, scale);
  if (!key.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = vertices_.find(key);
    if (it != vertices_.end()) return it->second;
  }
  std::vector<Vec3> v = meshVertices(path, scale);
  if (!key.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    vertices_.emplace(key, v);
  }
  return v;
}

VolumeProperties MeshCache::closedVolume(const std::string& path, const Vec3& scale) {
  const std::string key = fileKey(path, scale);
  if (!key.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = volumes_.find(key);
    if (it != volumes_.end()) return it->second;
  }
  const VolumeProperties p = closedMeshVolume(path, scale);
  if (!key.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    volumes_.emplace(key, p);
  }
  return p;
}

}  // namespace castor::mesh
