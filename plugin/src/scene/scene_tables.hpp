#pragma once
// Private to the scene loader: one reader per TOML table of a scene (scene_tables_*.cpp). Each
// reads its table from the scene's top level, checks it and returns (or fills) its part of the
// Scene. parseScene calls them in a fixed order, since a table's checks may use what an earlier
// one read (the time step, the robot model, the feet); that order is also the order in which a
// scene with several errors reports them, so it must not change.

#include <cmath>
#include <string>
#include <vector>

#include "castor/scene/load_cache.hpp"
#include "castor/scene/scene.hpp"
#include "toml_section.hpp"

namespace castor::scene::detail {

constexpr double kDeg = M_PI / 180.0;

/// Where the paths a scene names resolve: the scene file given to the loader and its folder; and
/// the cache the files they name are read through.
struct ScenePaths {
  std::string top_file;
  std::string base_dir;
  std::vector<std::string>* files_read = nullptr;  // Scene::input_files, appended to as files are read
  LoadCache* cache = nullptr;                      // never null: the caller's, or one for this load
  void read(const std::string& path) const;
};

// ---- the files a scene reads (scene_loader.cpp) ----

/// The text of a regular file; InputError naming it ("the <what> ...") if it cannot be read.
std::string readText(const std::string& path, const std::string& what);
/// A TOML text parsed, refusing overlong dotted keys first (scene_loader.hpp); a syntax error is an
/// InputError naming `source_name` and the line.
toml::table parseToml(const std::string& text, const std::string& source_name);

// ---- helpers shared by the tables (scene_table_helpers.cpp) ----

/// `p` made absolute against `base_dir` if it is relative, and normalised.
std::string resolvePath(const std::string& base_dir, const std::string& p);
/// A path read from key k resolves against the folder of the file it is written in (a base
/// scene's paths against the base's folder); an override's against the scene's folder.
std::string resolveKeyPath(Section& s, const std::string& k, const std::string& value, const ScenePaths& paths);
/// The index of the leg named at k among the scene's legs (Scene::leg_names); another name is an
/// error listing them.
int legIndex(Section& s, const std::string& k, const std::vector<std::string>& leg_names);
/// A direction: the vector at k normalised; zero and overflowing vectors are errors.
Vec3 unitVector(Section& s, const std::string& k);
/// " (did you mean 'x'?)" naming the link or joint of `model` nearest `name`, or "".
std::string linkSuggestion(const robot::RobotModel& model, const std::string& name);
std::string jointSuggestion(const robot::RobotModel& model, const std::string& name);
/// Why the body-frame point p_B cannot be carried by the hull (outside the box of the body's
/// mesh, ballast.hpp hullBounds), as the rest of a message after the key; "" if it can.
std::string outsideHullProblem(const robot::RobotModel& model, const Vec3& p_B, mesh::MeshCache& meshes);

// ---- the run: time, outputs and the simulators' options (scene_tables_run.cpp) ----

void parseSimulation(Section& top, Scene& sc);
void parseAnalysis(Section& top, Scene& sc);
void parseOutput(Section& top, Scene& sc);
DriveSpec parseDrive(Section& top, DriveSpec drive);
LimitsSpec parseLimits(Section& top, LimitsSpec limits);
RenderSpec parseRender(Section& top, RenderSpec render, double duration_s);
TheorySpec parseTheory(Section& top, TheorySpec theory, double sample_rate_hz, bool controlled);

// ---- the robot and its gait (scene_tables_robot.cpp) ----

void parseRobot(Section& top, Scene& sc, const ScenePaths& paths);
void parseGait(Section& top, Scene& sc);

// ---- the water and what it acts on (scene_tables_water.cpp) ----

void parseFluid(Section& top, Scene& sc);
void parseHydro(Section& top, Scene& sc);
/// Where [body] names `coefficients = "FILE"` (castor cfd's hull_coefficients.toml), moves the
/// file's [body] keys that the scene leaves out into the scene's [body] table, removes the key and
/// returns the file's path ("" where none is named). Refuses a file computed for another hull mesh
/// than the robot's (stale coefficients) and keys such a file does not give (hull_coefficients.cpp).
std::string takeHullCoefficients(toml::table& root, Section& top, const Scene& sc, const ScenePaths& paths);
BodySpec parseBody(Section& top);
std::vector<FootSpec> parseFeet(Section& top, const Scene& sc, const ScenePaths& paths);
std::vector<LimbDragSpec> parseLimbDrag(Section& top, Scene& sc);
std::vector<LinkBuoyancy> parseLinks(Section& top, const Scene& sc, const ScenePaths& paths);
void parseBallast(Section& top, Scene& sc, const ScenePaths& paths);

// ---- sensors and the closed loop (scene_tables_sensing.cpp) ----

sensors::SensorSetSpec parseSensors(Section& top, const Scene& sc, const ScenePaths& paths);
control::ControlSpec parseControl(Section& top, const Scene& sc);

}  // namespace castor::scene::detail
