#include <algorithm>
#include <filesystem>

#include "castor/core/nearest_name.hpp"
#include "castor/core/number_text.hpp"
#include "castor/scene/ballast.hpp"
#include "scene_bounds.hpp"
#include "scene_tables.hpp"

namespace castor::scene::detail {

namespace fs = std::filesystem;

namespace {

// A name this close to a link's or joint's is taken for a misspelling of it.
constexpr std::size_t kMaxNameTypos = 3;

std::string suggestion(const std::string& name, const std::vector<std::string>& known) {
  const auto best = nearestName(name, known, kMaxNameTypos);
  return best ? " (did you mean '" + *best + "'?)" : "";
}

}  // namespace

void ScenePaths::read(const std::string& path) const {
  if (files_read && std::find(files_read->begin(), files_read->end(), path) == files_read->end()) files_read->push_back(path);
}

std::string resolvePath(const std::string& base_dir, const std::string& p) {
  fs::path path(p);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  return path.lexically_normal().string();
}

std::string resolveKeyPath(Section& s, const std::string& k, const std::string& value, const ScenePaths& paths) {
  const std::string file = s.definedIn(k);
  if (file.empty() || file == paths.top_file) return resolvePath(paths.base_dir, value);
  const std::string dir = fs::path(file).parent_path().string();
  return resolvePath(dir.empty() ? "." : dir, value);
}

int legIndex(Section& s, const std::string& k, const std::vector<std::string>& leg_names) {
  const std::string name = s.string(k);
  const auto it = std::find(leg_names.begin(), leg_names.end(), name);
  if (it != leg_names.end()) return static_cast<int>(it - leg_names.begin());
  std::string legs;
  for (const std::string& n : leg_names) legs += (legs.empty() ? "\"" : ", \"") + n + "\"";
  const auto best = nearestName(name, leg_names, kMaxNameTypos);
  s.fail(k, "found \"" + name + "\", expected one of the scene's legs " + legs +
                " (the tables of [gait.legs]; without it, \"left\" and \"right\")" +
                (best ? " (did you mean \"" + *best + "\"?)" : ""));
}

Vec3 unitVector(Section& s, const std::string& k) {
  const Vec3 v = s.vec3(k, bounds::direction());
  if (v.norm() < 1e-9) s.fail(k, "is a zero vector, expected a direction");
  return v.normalized();
}

std::string linkSuggestion(const robot::RobotModel& model, const std::string& name) {
  std::vector<std::string> links;
  for (const auto& l : model.links) links.push_back(l.name);
  return suggestion(name, links);
}

std::string jointSuggestion(const robot::RobotModel& model, const std::string& name) {
  std::vector<std::string> joints;
  for (const auto& j : model.joints) joints.push_back(j.name);
  return suggestion(name, joints);
}

std::string outsideHullProblem(const robot::RobotModel& model, const Vec3& p_B, mesh::MeshCache& meshes) {
  Vec3 lo, hi;
  if (!hullBounds(model, lo, hi, &meshes) || !((p_B.array() < lo.array()).any() || (p_B.array() > hi.array()).any())) return "";
  return "is [" + numberText(p_B.x()) + ", " + numberText(p_B.y()) + ", " + numberText(p_B.z()) +
         "] m, outside the body's hull (x " + numberText(lo.x()) + " ... " + numberText(hi.x()) + ", y " + numberText(lo.y()) +
         " ... " + numberText(hi.y()) + ", z " + numberText(lo.z()) + " ... " + numberText(hi.z()) +
         " m in the body frame); expected a point in or on the hull";
}

}  // namespace castor::scene::detail
