// [body] coefficients = "FILE": the hull's coefficients that castor cfd fitted (its
// hull_coefficients.toml, docs/cfd.md), taken into the scene's [body] table for the keys the scene
// leaves out. The file names the hull mesh its CFD meshed by SHA-256, and a scene whose robot has
// another hull is refused: coefficients outlive edits of the mesh they were computed on.

#include <algorithm>
#include <iterator>

#include "castor/core/errors.hpp"
#include "castor/io/sha256.hpp"
#include "scene_tables.hpp"

namespace castor::scene::detail {

namespace {

// The [body] keys castor cfd writes (cfd/study_report.cpp); such a file gives no others.
constexpr const char* kCoefficientKeys[] = {"cfd_fit_x",      "cfd_fit_y",         "cfd_fit_z", "cfd_max_speed",
                                            "damping_linear", "damping_quadratic", "added_mass"};

std::string lineText(const toml::node& n) {
  return n.source().begin.line > 0 ? " (line " + std::to_string(n.source().begin.line) + ")" : "";
}

// The file read and parsed as every scene file is (overlong keys refused first), its errors
// saying which key named it.
toml::table parseCoefficientsFile(const std::string& path, const std::string& by) {
  try {
    return parseToml(readText(path, "hull coefficients file"), path);
  } catch (const InputError& e) {
    throw InputError(e.file(), e.where(), e.detail() + " (the hull coefficients file named by " + by + ")");
  }
}

}  // namespace

std::string takeHullCoefficients(toml::table& root, Section& top, const Scene& sc, const ScenePaths& paths) {
  toml::node* body_node = root.get("body");
  toml::table* body = body_node ? body_node->as_table() : nullptr;
  if (!body || !body->contains("coefficients")) return "";
  Section bo = top.table("body");
  const std::string value = bo.string("coefficients");
  const std::string path = resolveKeyPath(bo, "coefficients", value, paths);
  const std::string by = bo.definedIn("coefficients").empty() ? "--set body.coefficients=" + value
                                                              : "body.coefficients in " + bo.definedIn("coefficients");
  toml::table file = parseCoefficientsFile(path, by);
  paths.read(path);

  toml::table* given = file["body"].as_table();
  if (!given)
    throw InputError(path, "",
                     "has no [body] table; expected a hull_coefficients.toml as castor cfd writes it (named by " + by + ")");
  const toml::node* sha = file.at_path("provenance.hull_mesh_sha256").node();
  if (!sha || !sha->is_string())
    throw InputError(path, "provenance.hull_mesh_sha256",
                     "missing; expected the SHA-256 of the hull mesh the coefficients were computed on, as castor cfd "
                     "writes it (named by " +
                         by + ")");
  const robot::Visual* hull = sc.robot.links.empty() ? nullptr : robot::firstMeshVisual(sc.robot.links.front());
  if (!hull)
    bo.fail("coefficients", "names " + path + ", but the robot's root link (" + sc.robot.source_path +
                                ") has no mesh visual: castor cfd's coefficients belong to the hull mesh they were computed on");
  const std::string computed_for = *sha->value<std::string>();
  const std::string robot_hull = io::digestFile(hull->mesh_path).sha256;
  if (robot_hull != computed_for) {
    const toml::node* study = file.at_path("provenance.study").node();
    bo.fail("coefficients", "names " + path + ", computed for a hull mesh of SHA-256 " + computed_for +
                                ", but this robot's hull " + hull->mesh_path + " has SHA-256 " + robot_hull +
                                ": the coefficients are stale; rerun castor cfd" +
                                (study && study->is_string() ? " " + *study->value<std::string>() : std::string()) +
                                " and name its hull_coefficients.toml");
  }

  for (auto&& [k, v] : *given) {
    const std::string key(k.str());
    if (std::find(std::begin(kCoefficientKeys), std::end(kCoefficientKeys), key) == std::end(kCoefficientKeys)) {
      std::string expected;
      for (const char* c : kCoefficientKeys) expected += (expected.empty() ? "" : ", ") + std::string(c);
      throw InputError(path, "body." + key + lineText(v),
                       "is not a key of castor cfd's hull coefficients; expected one of " + expected);
    }
    // The scene's own value wins; a moved node keeps its file and line for the messages.
    if (!body->contains(key)) v.visit([&, name = key](auto&& n) { body->insert(name, std::move(n)); });
  }
  body->erase("coefficients");
  return path;
}

}  // namespace castor::scene::detail
