#include "shipped_tool.hpp"

#include <filesystem>

#include "castor/core/data_paths.hpp"
#include "castor/core/errors.hpp"

namespace castor::app {

namespace fs = std::filesystem;

std::vector<std::string> shippedToolPlaces(const std::string& name) {
  try {
    const fs::path data = dataDir();
    return {(data / name).string(), (data / "tools" / name).string()};
  } catch (const InputError&) {
    return {};
  }
}

std::string shippedToolPath(const std::string& name) {
  for (const std::string& p : shippedToolPlaces(name)) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p;
  }
  return "";
}

std::string shippedToolPlacesText(const std::string& name) {
  std::string places;
  for (const std::string& p : shippedToolPlaces(name)) places += (places.empty() ? "" : " or ") + p;
  return places.empty() ? std::string("castor's data folder (none found)") : places;
}

}  // namespace castor::app
