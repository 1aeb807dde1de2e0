#pragma once
// What loading a scene parses and reads, kept for the next load by whoever loads many: a sweep
// loads its scene twice per run (to validate every combination, then in the run's forked process)
// with other overrides each time. Kept: the scene's TOML tree merged with the bases it extends,
// the parsed URDF robots and the meshes measured. A load takes a copy of the kept tree and
// applies its own overrides to the copy, so no load sees another's. What was read from a file is
// read again once the file changes (its size or modification time: mesh::fileStamp); the scene's
// own text is compared whole. Without a cache (scene_loader.hpp) nothing outlives the load.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "castor/mesh/mesh_cache.hpp"
#include "castor/robot/urdf_cache.hpp"
#include "castor/scene/scene.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::scene {

namespace detail {
struct ResolvedTree;  // scene_loader.cpp
}

/// Safe to share between threads: a sweep validates its runs on several (each part has its own
/// mutex, held only to look up or store, never while parsing or reading a file). A process forked
/// from the owner inherits what was kept. Not copyable; it belongs to one owner, who passes it in.
class LoadCache {
 public:
  static constexpr std::size_t kKeptTrees = 8;  // the last scenes' trees

  LoadCache();
  ~LoadCache();
  LoadCache(const LoadCache&) = delete;
  LoadCache& operator=(const LoadCache&) = delete;

  mesh::MeshCache& meshes() { return meshes_; }
  robot::UrdfCache& robots() { return robots_; }

  /// The kept tree for `key`, if its base scenes are unchanged on disk; null otherwise.
  std::shared_ptr<const detail::ResolvedTree> tree(const std::string& key);
  /// Keeps `tree` (in place of one with its key), dropping the oldest past kKeptTrees.
  void keep(std::shared_ptr<const detail::ResolvedTree> tree);

 private:
  std::mutex trees_mutex_;
  std::vector<std::shared_ptr<const detail::ResolvedTree>> trees_;  // oldest first
  mesh::MeshCache meshes_;
  robot::UrdfCache robots_;
};

/// loadScene(path, overrides), keeping what it parses and reads in `cache` and taking what the
/// cache has; the Scene is the one loadScene(path, overrides) gives.
Scene loadScene(const std::string& path, const std::vector<Override>& overrides, LoadCache& cache);

/// parseScene(toml_text, source_name, base_dir, overrides) through `cache`, as loadScene above.
Scene parseScene(const std::string& toml_text, const std::string& source_name, const std::string& base_dir,
                 const std::vector<Override>& overrides, LoadCache& cache);

}  // namespace castor::scene
