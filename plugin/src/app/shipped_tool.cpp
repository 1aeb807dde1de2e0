#include "castor/app/shipped_tool.hpp"

#include <cstdlib>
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

std::string sweepDaskHelper() {
  const char* env = std::getenv("CASTOR_SWEEP_DASK_HELPER");
  if (env && *env) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(env, ec))
      throw InputError(env, "CASTOR_SWEEP_DASK_HELPER", "no such file; expected the path of castor's sweep_dask.py");
    return env;
  }
  const std::string helper = shippedToolPath("sweep_dask.py");
  if (helper.empty())
    throw InputError("", "--engine dask",
                     "the Dask helper sweep_dask.py is not at " + shippedToolPlacesText("sweep_dask.py") +
                         "; set CASTOR_SWEEP_DASK_HELPER to its path");
  return helper;
}

}  // namespace castor::app
