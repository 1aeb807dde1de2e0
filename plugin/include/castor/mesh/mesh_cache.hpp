#pragma once
// What loading scenes reads from mesh files, kept by whoever loads many (a sweep: the same robot
// for every run), so that a mesh is read once while its file is unchanged (fileStamp). Nothing
// is kept between loads without one: the cache is the owner's object, never a process-wide one.

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/mesh/triangle_mesh.hpp"

namespace castor::mesh {

/// Safe to share between threads (one mutex; a mesh missing from the cache is read outside it, so
/// two threads may read the same file once each and keep the same result). A forked process
/// inherits what its parent had read.
class MeshCache {
 public:
  MeshCache() = default;
  MeshCache(const MeshCache&) = delete;
  MeshCache& operator=(const MeshCache&) = delete;

  /// meshVertices(path, scale), read once per file content.
  std::vector<Vec3> vertices(const std::string& path, const Vec3& scale = Vec3::Ones());
  /// closedMeshVolume(path, scale), measured once per file content; a mesh that fails is not kept.
  VolumeProperties closedVolume(const std::string& path, const Vec3& scale = Vec3::Ones());

 private:
  std::mutex mutex_;
  std::map<std::string, std::vector<Vec3>> vertices_;  // by fileKey (path, scale, fileStamp)
  std::map<std::string, VolumeProperties> volumes_;
};

}  // namespace castor::mesh
