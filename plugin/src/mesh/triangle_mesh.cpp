#include "castor/mesh/triangle_mesh.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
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

namespace {

// A robot link's mesh (its buoyancy and its picture) needs far fewer triangles than this; a file
// past it would take assimp tens of seconds and gigabytes (a 112 MB OBJ: 20 s, 1.7 GB).
constexpr std::uintmax_t kMaxMeshFileBytes = 64u << 20;
constexpr std::size_t kMaxMeshTriangles = 1000000;
// Vertices within 1 km of the mesh's origin: a link's mesh is metres across, and a coordinate
// beyond this overflows the volume's products or is a unit mistake.
constexpr double kMaxVertexCoordinate_m = 1e3;

std::string coordinates(const Vec3& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

// assimp's OBJ reader takes a coordinate it cannot read ("nan", "1e999") as something else and
// goes on, so the mesh it returns is wrong in ways the closedness check then misnames. Its
// vertex lines are read here first: every coordinate must be a finite number. Returns
// "line N: ..." or "".
std::string objVertexProblem(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    std::istringstream ss(line.substr(2));
    std::string token;
    for (int k = 0; k < 3 && ss >> token; ++k) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || !std::isfinite(v) || std::abs(v) > 3.4e38)
        return "line " + std::to_string(n) + ": vertex coordinate '" + token.substr(0, 40) +
               "' is not a finite number (within single precision's 3.4e38, which assimp reads); expected finite coordinates";
    }
  }
  return "";
}

}  // namespace

TriangleMesh loadMesh(const std::string& path, const Vec3& scale) {
  if (const std::string why = whyNotRegularFile(path); !why.empty()) throw InputError(path, "", "mesh file " + why);
  std::error_code size_ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, size_ec);
  if (!size_ec && bytes > kMaxMeshFileBytes)
    throw InputError(path, "",
                     "the mesh file is " + std::to_string(bytes >> 20) + " MB; expected at most " +
                         std::to_string(kMaxMeshFileBytes >> 20) +
                         " MB (a link's mesh needs far fewer triangles: simplify it, e.g. with a decimation filter)");
  {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".obj")
      if (const std::string why = objVertexProblem(path); !why.empty()) throw InputError(path, "", why);
  }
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
      for (unsigned v = 0; v < am->mNumVertices; ++v) {
        // assimp reads single precision: a coordinate past 3.4e38 is already infinite here.
        const aiVector3D& p = am->mVertices[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          throw InputError(path,
                           "vertex " + std::to_string(v + 1) + (scene->mNumMeshes > 1 ? " of mesh " + std::to_string(k + 1) : ""),
                           "is " + coordinates(Vec3(p.x, p.y, p.z)) +
                               " in the file: not a finite point (a coordinate that is not a number, or past single "
                               "precision's 3.4e38); expected finite coordinates");
        index[v] = vertexIndex(T * p);
      }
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
  if (out.triangles.size() > kMaxMeshTriangles)
    throw InputError(path, "",
                     "the mesh has " + std::to_string(out.triangles.size()) + " triangles; expected at most " +
                         std::to_string(kMaxMeshTriangles) + " (a link's mesh needs far fewer: simplify it)");
  for (std::size_t v = 0; v < out.vertices.size(); ++v) {
    const Vec3& p = out.vertices[v];
    if (!p.allFinite())
      throw InputError(path, "vertex " + std::to_string(v + 1),
                       "is " + coordinates(p) + " m (after the URDF's scale): not a finite point; expected finite coordinates");
    if (p.cwiseAbs().maxCoeff() > kMaxVertexCoordinate_m)
      throw InputError(path, "vertex " + std::to_string(v + 1),
                       "is " + coordinates(p) + " m (after the URDF's scale), farther than " +
                           std::to_string(static_cast<int>(kMaxVertexCoordinate_m)) +
                           " m from the mesh's origin; expected a link's mesh, metres across (is it in other units?)");
  }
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

std::vector<Vec3> meshVertices(const std::string& path, const Vec3& scale) { return loadMesh(path, scale).vertices; }

VolumeProperties closedMeshVolume(const std::string& path, const Vec3& scale) {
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
