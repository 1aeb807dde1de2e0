#include "castor/mesh/triangle_mesh.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"

namespace castor::mesh {

VolumeProperties volumeProperties(const TriangleMesh& mesh) {
  VolumeProperties p;
  Vec3 weighted = Vec3::Zero();
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;  // signed volume of the tetrahedron (0, a, b, c)
    p.volume_m3 += v;
    weighted += v * (a + b + c) / 4.0;
  }
  if (p.volume_m3 != 0.0) p.centroid = weighted / p.volume_m3;
  return p;
}

std::string closednessProblem(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return "the mesh has no triangles";
  std::map<std::pair<int, int>, int> directed;  // edge (a -> b) -> count
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a == b) return "the mesh has a degenerate triangle";
      if (++directed[{a, b}] > 1) return "an edge is used twice in the same direction (inconsistent orientation or non-manifold)";
    }
  }
  std::size_t open = 0;
  for (const auto& [e, n] : directed)
    if (!directed.count({e.second, e.first})) ++open;
  if (open > 0) return "the mesh is not closed: " + std::to_string(open) + " edges have no opposite edge";
  return "";
}

TriangleMesh loadMesh(const std::string& path, const Vec3& scale) {
  if (const std::string why = whyNotRegularFile(path); !why.empty()) throw InputError(path, "", "mesh file " + why);
  Assimp::Importer importer;
  // URDF link frames are z-up whatever a Collada file's <up_axis> says (ROS's own mesh loaders
  // read them so); its <unit> is kept, as a transform on the root node.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode) throw InputError(path, "", std::string("cannot read the mesh: ") + importer.GetErrorString());
  TriangleMesh out;
  // Vertices are welded by exact position: assimp keeps copies that differ only in normals or
  // texture coordinates, which would make a closed surface look open.
  std::map<std::array<double, 3>, int> welded;
  auto vertexIndex = [&](const aiVector3D& p) {
    const std::array<double, 3> key{p.x * scale.x(), p.y * scale.y(), p.z * scale.z()};
    auto [it, inserted] = welded.emplace(key, static_cast<int>(out.vertices.size()));
    if (inserted) out.vertices.emplace_back(key[0], key[1], key[2]);
    return it->second;
  };
  // Every mesh where the file's node tree places it: a node's transform carries the file's units
  // and axes (a Collada <unit meter="0.001"> or Z_UP is a transform on the root node) and any
  // instancing. Walked with an explicit stack: a file may nest nodes deeply.
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{{scene->mRootNode, scene->mRootNode->mTransformation}};
  while (!stack.empty()) {
    const auto [node, T] = stack.back();
    stack.pop_back();
    const bool mirrored = T.Determinant() < 0.0;  // a reflection turns the triangles inside out
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* am = scene->mMeshes[node->mMeshes[k]];
      std::vector<int> index(am->mNumVertices);
      for (unsigned v = 0; v < am->mNumVertices; ++v) index[v] = vertexIndex(T * am->mVertices[v]);
      for (unsigned f = 0; f < am->mNumFaces; ++f) {
        const aiFace& face = am->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no volume
        const int a = index[face.mIndices[0]], b = index[face.mIndices[1]], c = index[face.mIndices[2]];
        out.triangles.push_back(mirrored ? std::array<int, 3>{a, c, b} : std::array<int, 3>{a, b, c});
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      stack.emplace_back(node->mChildren[c], T * node->mChildren[c]->mTransformation);
  }
  if (out.triangles.empty()) throw InputError(path, "", "the mesh is empty (no triangles)");
  return out;
}

std::string fileStamp(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return "";
  const auto mtime = std::filesystem::last_write_time(path, ec);
  if (ec) return "";
  return std::to_string(size) + '|' + std::to_string(mtime.time_since_epoch().count());
}

namespace {

// Identifies a mesh file's contents for the caches below: its path, the scale and fileStamp; ""
// when the file cannot be examined (nothing is cached then).
std::string fileKey(const std::string& path, const Vec3& scale) {
  const std::string stamp = fileStamp(path);
  if (stamp.empty()) return "";
  std::ostringstream key;
  key.precision(17);
  key << path << '|' << scale.x() << ',' << scale.y() << ',' << scale.z() << '|' << stamp;
  return key.str();
}

}  // namespace

std::vector<Vec3> meshVertices(const std::string& path, const Vec3& scale) {
  // The URDF loader's inertia check reads every link's mesh; in a sweep that was a twelfth of a
  // theory-only run's CPU time (perf), the same file read again by every run.
  static std::mutex cache_mutex;
  static std::map<std::string, std::vector<Vec3>> cache;
  const std::string key = fileKey(path, scale);
  if (!key.empty()) {
    std::lock_guard<std::mutex> lock(cache_mutex);
    const auto it = cache.find(key);
    if (it != cache.end()) return it->second;
  }
  std::vector<Vec3> v = loadMesh(path, scale).vertices;
  if (!key.empty()) {
    std::lock_guard<std::mutex> lock(cache_mutex);
    cache.emplace(key, v);
  }
  return v;
}

VolumeProperties closedMeshVolume(const std::string& path, const Vec3& scale) {
  // Loading the mesh is most of loading a scene; a sweep loads the same meshes once per run (to
  // validate, then to run), so a mesh already measured is not read again while its file is
  // unchanged (same size and modification time).
  const std::string key = fileKey(path, scale);
  const bool ec = key.empty();
  static std::mutex cache_mutex;
  static std::map<std::string, VolumeProperties> cache;
  if (!ec) {
    std::lock_guard<std::mutex> lock(cache_mutex);
    const auto it = cache.find(key);
    if (it != cache.end()) return it->second;
  }
  const TriangleMesh m = loadMesh(path, scale);
  const std::string problem = closednessProblem(m);
  if (!problem.empty()) throw InputError(path, "", problem + "; a buoyancy mesh must be closed");
  const VolumeProperties p = volumeProperties(m);
  if (!(p.volume_m3 > 0.0)) {
    std::ostringstream v;
    v << p.volume_m3;
    throw InputError(path, "",
                     "the mesh encloses a volume of " + v.str() + " m^3; expected > 0 (are its triangles oriented inward?)");
  }
  if (!ec) {
    std::lock_guard<std::mutex> lock(cache_mutex);
    cache.emplace(key, p);
  }
  return p;
}

std::string displacementProblem(double volume_m3, double density_kgm3, double mass_kg, const std::string& link) {
  if (!(mass_kg > 0.0)) return "";
  const double displaced_kg = density_kgm3 * volume_m3;
  const double ratio = displaced_kg / mass_kg;
  if (ratio >= 0.1 && ratio <= 10.0) return "";
  std::ostringstream s;
  s.precision(4);
  s << "the mesh encloses " << volume_m3 << " m^3, which displaces " << displaced_kg << " kg of water (density " << density_kgm3
    << " kg/m^3) for link '" << link << "' of " << mass_kg << " kg: " << ratio
    << " times its mass, expected between 0.1 and 10 (is the mesh in other units, such as millimetres, or its scale wrong?)";
  return s.str();
}

}  // namespace castor::mesh
