// Tests for [body] coefficients = "FILE" (plugin/src/scene/hull_coefficients.cpp): a scene takes
// the keys it leaves out of [body] from castor cfd's hull_coefficients.toml, keeps its own where it
// sets them, and refuses a file computed for another hull mesh, or one that is not such a file.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "castor/core/errors.hpp"
#include "castor/io/sha256.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::scene {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = CASTOR_SOURCE_DIR;
const std::string kBeaver = kRoot + "/scenes/beaver.toml";
const std::string kHullMesh = kRoot + "/meshes/body.obj";

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// beaver.toml with its [body] `coefficients` naming FILE instead of the shipped file, and the
// scene's `own` [body] lines ("key = value") after it.
std::string beaverNaming(const std::string& file, const std::vector<std::string>& own = {}) {
  std::istringstream in(readAll(kBeaver));
  std::ostringstream out;
  std::string line, table;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') table = line;
    if (table == "[body]" && line.rfind("coefficients ", 0) == 0) continue;
    out << line << "\n";
    if (line == "[body]") {
      out << "coefficients = \"" << file << "\"\n";
      for (const std::string& l : own) out << l << "\n";
    }
  }
  return out.str();
}

Scene parseBeaver(const std::string& text) { return parseScene(text, kBeaver, kRoot + "/scenes"); }

class HullCoefficients : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("castor_hull_coefficients_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A coefficients file as castor cfd writes it, with general non-zero values.
  std::string write(const std::string& mesh_sha256, const std::string& extra_body = "", bool provenance = true) {
    const std::string path = (dir_ / "hull_coefficients.toml").string();
    std::ofstream out(path);
    out << "# written by hand for the test, in castor cfd's form\n[body]\n"
        << "cfd_fit_x = [0, 0.137, 1.913]\ncfd_fit_y = [0, 0.0021, -0.0043]\ncfd_fit_z = [0, -0.0117, 0.0291]\n"
        << "cfd_max_speed = 0.85\ndamping_linear = [0, 1.3, 1.7, 0.057, 0.083, 0.049]\n"
        << "damping_quadratic = [0, 11.5, 19.0, 0.0031, 0.0062, 0.0044]\n"
        << "added_mass = [0.93, 1.61, 3.71, 0.0019, 0.0071, 0.0013]\n"
        << extra_body << "\n";
    if (provenance)
      out << "[provenance]\nstudy = \"data/cfd/studies/hull.toml\"\nhull_mesh = \"" << kHullMesh << "\"\nhull_mesh_sha256 = \""
          << mesh_sha256 << "\"\n";
    return path;
  }
  fs::path dir_;
};

TEST_F(HullCoefficients, TheKeysTheSceneLeavesOutComeFromTheFileWithItsFileAndLine) {
  const std::string file = write(io::digestFile(kHullMesh).sha256);
  const Scene sc = parseBeaver(beaverNaming(file));
  EXPECT_EQ(sc.body.coefficients_file, file);
  EXPECT_DOUBLE_EQ(sc.body.cfd.x[1], 0.137);
  EXPECT_DOUBLE_EQ(sc.body.cfd.x[2], 1.913);
  EXPECT_DOUBLE_EQ(sc.body.cfd.y[2], -0.0043);
  EXPECT_DOUBLE_EQ(sc.body.cfd.z[1], -0.0117);
  EXPECT_DOUBLE_EQ(sc.body.cfd.max_speed_mps, 0.85);
  EXPECT_DOUBLE_EQ(sc.body.damping.linear[4], 0.083);
  EXPECT_DOUBLE_EQ(sc.body.damping.quadratic[2], 19.0);
  EXPECT_DOUBLE_EQ(sc.body.added_mass[3], 0.0019);
  // Where each value was written: the coefficients file, on its own line.
  EXPECT_EQ(sc.origin("body.cfd_fit_x").file, file);
  EXPECT_EQ(sc.origin("body.cfd_fit_x").where, "body.cfd_fit_x (line 3)");
  EXPECT_EQ(sc.origin("body.coefficients").file, kBeaver);
  // The run records the file among its inputs.
  EXPECT_NE(std::find(sc.input_files.begin(), sc.input_files.end(), file), sc.input_files.end());
}

TEST_F(HullCoefficients, AKeyTheSceneSetsItselfWins) {
  const std::string file = write(io::digestFile(kHullMesh).sha256);
  const Scene sc =
      parseBeaver(beaverNaming(file, {"cfd_fit_x = [0.0, 0.2, 11.2]", "damping_linear = [0.0, 1.0, 1.5, 0.11, 0.14, 0.16]"}));
  EXPECT_DOUBLE_EQ(sc.body.cfd.x[0], 0.0);
  EXPECT_DOUBLE_EQ(sc.body.cfd.x[1], 0.2);
  EXPECT_DOUBLE_EQ(sc.body.cfd.x[2], 11.2);
  EXPECT_DOUBLE_EQ(sc.body.damping.linear[2], 1.5);
  EXPECT_DOUBLE_EQ(sc.body.damping.linear[4], 0.14);
  EXPECT_DOUBLE_EQ(sc.body.cfd.z[2], 0.0291);  // left out by the scene: the file's
  EXPECT_EQ(sc.origin("body.cfd_fit_x").file, kBeaver);
  EXPECT_EQ(sc.origin("body.cfd_fit_z").file, file);
}

TEST_F(HullCoefficients, AFileComputedForAnotherHullIsRefusedAsStale) {
  const std::string other(64, 'a');
  const std::string file = write(other);
  try {
    parseBeaver(beaverNaming(file));
    FAIL() << "a stale coefficients file loaded";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), kBeaver);
    EXPECT_NE(what.find("body.coefficients"), std::string::npos) << what;
    EXPECT_NE(what.find("stale"), std::string::npos) << what;
    EXPECT_NE(what.find(other), std::string::npos) << what;
    EXPECT_NE(what.find(io::digestFile(kHullMesh).sha256), std::string::npos) << what;
    EXPECT_NE(what.find("data/cfd/studies/hull.toml"), std::string::npos) << what;
  }
}

TEST_F(HullCoefficients, AFileThatIsNotCastorCfdsCoefficientsIsRefusedNamingIt) {
  const std::string sha = io::digestFile(kHullMesh).sha256;
  auto refused = [&](const std::string& file, const std::string& where, const std::string& says) {
    try {
      parseBeaver(beaverNaming(file));
      ADD_FAILURE() << "loaded: " << where;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file);
      EXPECT_EQ(e.where(), where);
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused(write(sha, "tow_force = [1.0, 0.0, 0.0]"), "body.tow_force (line 10)", "expected one of cfd_fit_x");
  refused(write(sha, "", false), "provenance.hull_mesh_sha256", "missing");
  refused((dir_ / "absent.toml").string(), "", "does not exist");
  const std::string broken = (dir_ / "broken.toml").string();
  std::ofstream(broken) << "[body]\ncfd_fit_x = [0, 0.1,\n";
  refused(broken, "line 2", "hull coefficients file");  // where the unclosed array starts
}

TEST_F(HullCoefficients, AnOverlongDottedKeyInTheFileIsRefusedBeforeTheTomlParserSeesIt) {
  // toml++ recurses once per part of a dotted key: the file is read as every scene file is.
  std::string key = "a";
  for (int i = 0; i < 50000; ++i) key += ".a";
  const std::string file = (dir_ / "overlong.toml").string();
  std::ofstream(file) << "[body]\n" << key << " = 1\n";
  try {
    parseBeaver(beaverNaming(file));
    FAIL() << "an overlong dotted key loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.where(), "line 2");
    EXPECT_NE(std::string(e.what()).find("dotted key of more than"), std::string::npos) << e.what();
  }
}

TEST_F(HullCoefficients, AValueOutOfItsBoundsInTheFileIsRefusedNamingTheFile) {
  const std::string file = write(io::digestFile(kHullMesh).sha256);
  std::string text = readAll(file);
  text.replace(text.find("cfd_max_speed = 0.85"), 20, "cfd_max_speed = -0.5");
  std::ofstream(file) << text;
  try {
    parseBeaver(beaverNaming(file));
    FAIL() << "a negative cfd_max_speed loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find("cfd_max_speed"), std::string::npos) << e.what();
  }
}

// The coefficients castor ships (data/cfd/results/hull/, the hull study's report) are those of
// the shipped hull: edit meshes/body.obj and this says they are stale until castor cfd reruns.
TEST(ShippedHullCoefficients, AreThoseOfTheShippedHullMesh) {
  const std::string file = kRoot + "/data/cfd/results/hull/hull_coefficients.toml";
  Scene sc;
  ASSERT_NO_THROW(sc = parseBeaver(beaverNaming(file))) << "the shipped hull coefficients do not load against the shipped hull";
  EXPECT_EQ(sc.body.coefficients_file, file);
  // The scene's drag is the report's: at each speed the CFD ran, the fit the scene took is within
  // the fit's largest residual of the CFD's drag (cfd.json).
  const nlohmann::json report = nlohmann::json::parse(readAll(kRoot + "/data/cfd/results/hull/cfd.json"));
  const nlohmann::json* fit = nullptr;
  for (const auto& g : report["groups"])
    if (g.contains("fit")) fit = &g["fit"];
  ASSERT_NE(fit, nullptr) << "the shipped hull report has no fit";
  const double max_residual = (*fit)["max_relative_residual_x"].get<double>();
  ASSERT_GE((*fit)["points"].size(), 4u);
  for (const auto& p : (*fit)["points"]) {
    const double u = p["speed_mps"].get<double>(), cfd_drag_N = p["drag_N"].get<double>();
    const double scene_drag_N = sc.body.cfd.x[0] + u * (sc.body.cfd.x[1] + u * sc.body.cfd.x[2]);
    EXPECT_LE(std::abs(scene_drag_N / cfd_drag_N - 1.0), max_residual + 1e-6) << "u = " << u << " m/s";
  }
}

}  // namespace
}  // namespace castor::scene
