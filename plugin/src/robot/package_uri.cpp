#include "castor/robot/package_uri.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>
#include <vector>

namespace castor::robot {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> entries(const char* variable) {
  std::vector<std::string> out;
  const char* value = std::getenv(variable);
  if (!value) return out;
  std::stringstream s(value);
  std::string e;
  while (std::getline(s, e, ':'))
    if (!e.empty()) out.push_back(e);
  return out;
}

bool isPackage(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "package.xml", ec);
}

}  // namespace

std::string resolvePackageUri(const std::string& uri, std::string& why) {
  const std::string rest = uri.substr(std::string("package://").size());
  const auto slash = rest.find('/');
  const std::string pkg = rest.substr(0, slash);
  const std::string path = slash == std::string::npos ? "" : rest.substr(slash + 1);
  if (pkg.empty() || path.empty()) {
    why = "is not package://<package>/<path>";
    return "";
  }
  std::error_code ec;
  const std::vector<std::string> ros = entries("ROS_PACKAGE_PATH");
  for (const std::string& e : ros) {
    const fs::path root(e);
    if (root.filename() == pkg && isPackage(root)) return (root / path).lexically_normal().string();
    if (isPackage(root / pkg)) return (root / pkg / path).lexically_normal().string();
    for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_directory(ec) && isPackage(it->path() / pkg)) return (it->path() / pkg / path).lexically_normal().string();
  }
  const std::vector<std::string> ament = entries("AMENT_PREFIX_PATH");
  for (const std::string& e : ament) {
    const fs::path share = fs::path(e) / "share" / pkg;
    if (fs::is_directory(share, ec)) return (share / path).lexically_normal().string();
  }
  if (ros.empty() && ament.empty())
    why = "names package '" + pkg +
          "', but neither ROS_PACKAGE_PATH nor AMENT_PREFIX_PATH is set; set one, or give a path "
          "relative to the URDF";
  else
    why = "names package '" + pkg + "', which is in none of ROS_PACKAGE_PATH (" +
          std::string(std::getenv("ROS_PACKAGE_PATH") ? std::getenv("ROS_PACKAGE_PATH") : "unset") + ") and AMENT_PREFIX_PATH (" +
          std::string(std::getenv("AMENT_PREFIX_PATH") ? std::getenv("AMENT_PREFIX_PATH") : "unset") + ")";
  return "";
}

}  // namespace castor::robot
