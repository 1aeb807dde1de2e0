#include "castor/core/data_paths.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "castor/core/errors.hpp"

// CASTOR_SOURCE_DIR and CASTOR_BUILD_DIR: the trees this file was built from and in (compile
// definitions, plugin/CMakeLists.txt).

namespace castor {

namespace fs = std::filesystem;

namespace {

// The deepest an installed castor binary sits below its prefix: the Python extension in
// lib/python3/dist-packages/castor/ (lib/python3.11/site-packages/castor/ in a venv).
constexpr int kMaxLevelsBelowPrefix = 4;

bool holdsScenes(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "scenes", ec);
}

// The file this code was loaded from: castor, a shared library, the Python extension, a module.
fs::path ownObject() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ownObject), &info) == 0 || !info.dli_fname || !*info.dli_fname) return {};
  std::error_code ec;
  fs::path p = fs::canonical(info.dli_fname, ec);
  if (ec) p = fs::canonical("/proc/self/exe", ec);  // a program's own name may come back bare
  return ec ? fs::path() : p;
}

bool isUnder(const fs::path& p, const fs::path& dir) {
  std::error_code ec;
  const fs::path d = fs::weakly_canonical(dir, ec);
  if (ec || d.empty()) return false;
  const auto mismatch = std::mismatch(d.begin(), d.end(), p.begin(), p.end());
  return mismatch.first == d.end();
}

std::string firstCommentLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const auto at = line.find_first_not_of(" \t");
    if (at == std::string::npos) continue;
    if (line[at] != '#') return "";
    const auto text = line.find_first_not_of(" \t#", at);
    return text == std::string::npos ? "" : line.substr(text);
  }
  return "";
}

}  // namespace

std::string installPrefix() {
  const fs::path self = ownObject();
  if (self.empty()) return "";
  fs::path dir = self.parent_path();
  for (int level = 1; level <= kMaxLevelsBelowPrefix && dir.has_relative_path(); ++level) {
    dir = dir.parent_path();
    if (holdsScenes(dir / "share" / "castor")) return dir.string();
  }
  return "";
}

std::string dataDir() {
  if (const char* env = std::getenv("CASTOR_DATA_DIR"); env && *env) {
    if (!holdsScenes(env))
      throw InputError("", "CASTOR_DATA_DIR", std::string("'") + env + "' has no scenes/ folder; expected castor's data folder");
    return fs::absolute(env).lexically_normal().string();
  }
  if (const std::string prefix = installPrefix(); !prefix.empty()) return (fs::path(prefix) / "share" / "castor").string();
  const fs::path self = ownObject();
  if (!self.empty() && isUnder(self, CASTOR_BUILD_DIR) && holdsScenes(CASTOR_SOURCE_DIR)) return CASTOR_SOURCE_DIR;
  throw InputError(
      "", "castor's data",
      "no scenes found: not in share/castor above " + (self.empty() ? std::string("this program") : self.string()) +
          (self.empty() || !isUnder(self, CASTOR_BUILD_DIR) ? std::string()
                                                            : std::string(" nor in the source tree ") + CASTOR_SOURCE_DIR) +
          "; reinstall castor or set CASTOR_DATA_DIR to the folder holding scenes/, meshes/ and data/");
}

std::vector<ShippedScene> shippedScenes() {
  const fs::path dir = fs::path(dataDir()) / "scenes";
  std::vector<ShippedScene> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec) || entry.path().extension() != ".toml") continue;
    out.push_back(
        {entry.path().stem().string(), fs::absolute(entry.path()).lexically_normal().string(), firstCommentLine(entry.path())});
  }
  std::sort(out.begin(), out.end(), [](const ShippedScene& a, const ShippedScene& b) { return a.name < b.name; });
  return out;
}

std::string shippedScenePath(const std::string& name) {
  std::string stem = name;
  if (stem.size() > 5 && stem.compare(stem.size() - 5, 5, ".toml") == 0) stem.resize(stem.size() - 5);
  const std::vector<ShippedScene> scenes = shippedScenes();
  std::string names;
  for (const ShippedScene& s : scenes) {
    if (s.name == stem && stem.find('/') == std::string::npos) return s.path;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError(
      "", "scene '" + name + "'",
      "is not a shipped scene; expected one of " + names + " (in " + (fs::path(dataDir()) / "scenes").string() + ")");
}

std::string resolveSceneArgument(const std::string& argument) {
  std::error_code ec;
  if (argument.empty() || fs::exists(argument, ec)) return argument;
  if (argument.find('/') != std::string::npos || fs::path(argument).extension() == ".toml") return argument;
  try {
    return shippedScenePath(argument);
  } catch (const InputError&) {
    return argument;  // the loader's "does not exist" names the file as typed
  }
}

}  // namespace castor
