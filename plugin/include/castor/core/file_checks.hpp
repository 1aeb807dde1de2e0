#pragma once
// Checks on paths the user gave, for error messages. std::filesystem's throwing queries turn a
// path the system refuses (too long, a loop of links, no permission) into a filesystem_error,
// which names no input; these never throw, and say what is wrong in words.

#include <string>

namespace castor {

/// Why `path` cannot be read as a regular file, as a phrase to put after the path in a message
/// ("does not exist", "is a folder, not a file", "cannot be looked up: File name too long"), or
/// "" if it is a regular file.
std::string whyNotRegularFile(const std::string& path);

/// The same for a folder: "" if `path` is one.
std::string whyNotDirectory(const std::string& path);

}  // namespace castor
