#pragma once
// Errors a user can act on. InputError is for anything the user wrote (scene, override, URDF,
// mesh, table, run folder): the command line prints it and exits with status 2. WriteError is
// the system refusing to store an output (a full disk, a file-size limit, no permission): the
// command line prints it and exits with status 4.

#include <stdexcept>
#include <string>

namespace castor {

class InputError : public std::runtime_error {
 public:
  /// file: the file at fault ("" if none); where: a key such as "gait.frequency" or "line 12";
  /// what: what was found and what was expected.
  InputError(std::string file, std::string where, const std::string& what)
      : std::runtime_error(format(file, where, what)), file_(std::move(file)), where_(std::move(where)), detail_(what) {}

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  /// The "what" part alone (for a caller that adds context and rethrows).
  const std::string& detail() const { return detail_; }

 private:
  static std::string format(const std::string& file, const std::string& where, const std::string& what) {
    std::string s;
    if (!file.empty()) s += file;
    if (!where.empty()) s += (s.empty() ? "" : ": ") + where;
    s += (s.empty() ? "" : ": ") + what;
    // A message quotes what the user wrote; a value of megabytes must not come back whole.
    constexpr std::size_t kMaxMessage = 4000;
    if (s.size() > kMaxMessage)
      s = s.substr(0, kMaxMessage) + "... (cut: the message has " + std::to_string(s.size()) + " characters)";
    return s;
  }
  std::string file_;
  std::string where_;
  std::string detail_;
};

class WriteError : public std::runtime_error {
 public:
  /// path: the file being written; what: what it holds ("the reference's samples"); reason: the
  /// system's words for the failure (strerror: "No space left on device", "File too large").
  WriteError(std::string path, const std::string& what, const std::string& reason)
      : std::runtime_error("cannot write '" + path + "' (" + what + "): " + reason),
        path_(std::move(path)),
        held_(what),
        reason_(reason) {}

  const std::string& path() const { return path_; }
  /// What the file holds, and the system's words (the constructor's `what` and `reason`).
  const std::string& held() const { return held_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_, held_, reason_;
};

}  // namespace castor
