#include "castor/core/file_checks.hpp"

#include <filesystem>
#include <system_error>

namespace castor {
namespace fs = std::filesystem;

namespace {

// status() follows symbolic links, so a link to a file counts as the file.
std::string whyNot(const std::string& path, fs::file_type wanted) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return "does not exist";
  if (ec) return "cannot be looked up: " + ec.message();
  if (st.type() == wanted) return "";
  if (st.type() == fs::file_type::directory) return "is a folder, not a file";
  if (wanted == fs::file_type::directory) return "is not a folder";
  return "is not a regular file";
}

}  // namespace

std::string whyNotRegularFile(const std::string& path) { return whyNot(path, fs::file_type::regular); }

std::string whyNotDirectory(const std::string& path) { return whyNot(path, fs::file_type::directory); }

}  // namespace castor
