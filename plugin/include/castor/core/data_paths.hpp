#pragma once
// Where castor's shipped data is: the folder holding scenes/, meshes/, data/ and sweeps/ (the
// scenes name their robot and tables relative to themselves, so the folder moves whole).
//
//   $CASTOR_DATA_DIR                 if set (it must hold scenes/, or it is an error)
//   <prefix>/share/castor            an installed castor: the prefix is found from where the code
//                                    asking was loaded (bin/castor, lib/libcastor_*.so,
//                                    lib/castor/libcastor_render.so, the Python extension in
//                                    lib/python3*/{dist,site}-packages/castor/), so a Debian
//                                    package, a `cmake --install --prefix` anywhere and a pip
//                                    install into a venv all find their own copy
//   the source tree                  for code that runs from the build tree it was built in
//
// An installed castor never falls back to the source tree it was built from: a broken install
// says so instead of reading a checkout that may be gone or newer.

#include <string>
#include <vector>

namespace castor {

struct ShippedScene {
  std::string name;         // file name without .toml, e.g. "alternate"
  std::string path;         // absolute
  std::string description;  // the file's first comment line, without '#'
};

/// The data folder (above). InputError naming every place looked at if there is none.
std::string dataDir();

/// The installation prefix this code was loaded from ("" when it runs from a build tree or from
/// a folder that is no castor installation).
std::string installPrefix();

/// The shipped scenes in dataDir()/scenes, sorted by name.
std::vector<ShippedScene> shippedScenes();

/// dataDir()/scenes/<name>.toml ("alternate" or "alternate.toml"). InputError naming the
/// shipped scenes if there is no such scene.
std::string shippedScenePath(const std::string& name);

/// What a SCENE argument of the command line means: an existing file as it is; otherwise a bare
/// name (no '/', no ".toml") of a shipped scene, its path; otherwise the argument unchanged (the
/// scene loader then says the file is missing).
std::string resolveSceneArgument(const std::string& argument);

}  // namespace castor
