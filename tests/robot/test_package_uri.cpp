// Tests plugin/src/robot/package_uri.cpp: package:// URIs found through ROS_PACKAGE_PATH and
// AMENT_PREFIX_PATH, in folders the test makes.
#include "castor/robot/package_uri.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

// Sets (or unsets, with nullptr) an environment variable for one test and restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    value ? ::setenv(name, value, 1) : ::unsetenv(name);
  }
  ~ScopedEnv() { had_ ? ::setenv(name_, old_.c_str(), 1) : ::unsetenv(name_); }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

fs::path makePackage(const fs::path& dir) {
  fs::create_directories(dir / "meshes");
  std::ofstream(dir / "package.xml") << "<package><name>" << dir.filename().string() << "</name></package>\n";
  return dir;
}

}  // namespace

TEST(PackageUri, FoundThroughRosPackagePathAndAmentPrefixPath) {
  const fs::path root = fs::temp_directory_path() / ("castor_pkg_" + std::to_string(::getpid()));
  fs::remove_all(root);
  makePackage(root / "ws" / "src" / "beaver_description");
  fs::create_directories(root / "install" / "share" / "turtle_description");
  std::string why;
  {
    // An entry holding packages one level down, and an entry that is the package itself.
    ScopedEnv ros("ROS_PACKAGE_PATH", (root / "elsewhere").string().append(":").append((root / "ws").string()).c_str());
    ScopedEnv ament("AMENT_PREFIX_PATH", nullptr);
    EXPECT_EQ(castor::robot::resolvePackageUri("package://beaver_description/meshes/body.obj", why),
              (root / "ws/src/beaver_description/meshes/body.obj").string());
  }
  {
    ScopedEnv ros("ROS_PACKAGE_PATH", (root / "ws/src/beaver_description").string().c_str());
    EXPECT_EQ(castor::robot::resolvePackageUri("package://beaver_description/meshes/../meshes/body.obj", why),
              (root / "ws/src/beaver_description/meshes/body.obj").string());
  }
  {
    ScopedEnv ros("ROS_PACKAGE_PATH", nullptr);
    ScopedEnv ament("AMENT_PREFIX_PATH", ("/nonexistent:" + (root / "install").string()).c_str());
    EXPECT_EQ(castor::robot::resolvePackageUri("package://turtle_description/flipper.stl", why),
              (root / "install/share/turtle_description/flipper.stl").string());
    EXPECT_EQ(castor::robot::resolvePackageUri("package://beaver_description/meshes/body.obj", why), "");
    EXPECT_EQ(why,
              "names package 'beaver_description', which is in none of ROS_PACKAGE_PATH (unset) and AMENT_PREFIX_PATH "
              "(/nonexistent:" +
                  (root / "install").string() + ")");
  }
  fs::remove_all(root);
}

TEST(PackageUri, UnsetVariablesAndMalformedUrisAreSaidSo) {
  ScopedEnv ros("ROS_PACKAGE_PATH", nullptr);
  ScopedEnv ament("AMENT_PREFIX_PATH", nullptr);
  std::string why;
  EXPECT_EQ(castor::robot::resolvePackageUri("package://beaver/meshes/body.obj", why), "");
  EXPECT_EQ(why,
            "names package 'beaver', but neither ROS_PACKAGE_PATH nor AMENT_PREFIX_PATH is set; set one, or give a path "
            "relative to the URDF");
  EXPECT_EQ(castor::robot::resolvePackageUri("package://beaver", why), "");
  EXPECT_EQ(why, "is not package://<package>/<path>");
}
