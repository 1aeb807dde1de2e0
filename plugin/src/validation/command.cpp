#include "castor/validation/command.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "castor/core/data_paths.hpp"
#include "castor/core/errors.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene_loader.hpp"
#include "castor/validation/sensitivity.hpp"
#include "castor/validation/suite.hpp"

namespace castor::validation {

namespace fs = std::filesystem;

int validateCommand(const ValidateOptions& o, std::ostream& out, std::ostream& err) {
  if (o.list) {
    for (const Case& c : allCases()) out << c.name << "  " << c.description << "\n";
    return 0;
  }
  // The shipped scenes and data: installed (share/castor) or the source tree, from any folder.
  const std::string root = o.root.empty() ? dataDir() : o.root;
  for (const char* need : {"scenes/beaver.toml", "data/validation/flat_plate_normal_force.csv"})
    if (!fs::is_regular_file(fs::path(root) / need))
      throw InputError("--root", root,
                       std::string("is not a castor data folder: ") + need +
                           " is missing (leave --root out for castor's own, or give the folder holding scenes/ and data/)");
  fs::create_directories(o.out_dir);
  if (o.sensitivity) {
    std::vector<scene::Scene> scenes;
    for (const char* s : {"scenes/alternate.toml", "scenes/synchronous.toml"})
      scenes.push_back(scene::loadScene((fs::path(root) / s).string()));
    for (const scene::Scene& sc : scenes) reference::checkStepStability(sc);
    err << "castor validate: sensitivity of " << scenes.size() << " scenes to " << standardSensitivityInputs().size()
        << " inputs\n";
    const std::string md = sensitivityMarkdown(runSensitivity(scenes, standardSensitivityInputs()));
    out << md;
    std::ofstream(fs::path(o.out_dir) / "sensitivity.md") << md;
    out << "wrote " << (fs::path(o.out_dir) / "sensitivity.md").string() << "\n";
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Report report = runCases(o.only, (fs::path(o.out_dir) / "cases").string(), fs::absolute(root).string(), false,
                                 [&err](const std::string& name) { err << "castor validate: " << name << "\n"; });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string md = markdownTable(report);
  out << md;
  {
    std::ofstream(fs::path(o.out_dir) / "validation.md") << md;
    std::ofstream(fs::path(o.out_dir) / "validation.json") << jsonReport(report);
  }
  for (const std::string& e : report.errors) err << "castor validate: " << e << "\n";
  out << "wrote " << (fs::path(o.out_dir) / "validation.md").string() << " and "
      << (fs::path(o.out_dir) / "validation.json").string() << " (" << seconds << " s)\n";
  return report.allPass() ? 0 : 1;
}

}  // namespace castor::validation
