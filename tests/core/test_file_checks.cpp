// Tests plugin/src/core/file_checks.cpp: what each kind of path gets said about it, and that a
// path the system refuses (here a name over the 255-byte limit of a path component, which makes
// std::filesystem::is_regular_file throw) is reported instead of thrown.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "castor/core/file_checks.hpp"

namespace fs = std::filesystem;
using castor::whyNotDirectory;
using castor::whyNotRegularFile;

namespace {

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("castor_test_file_checks_" + std::to_string(::getpid()));
  fs::path file = dir / "a.txt";
  Scratch() {
    fs::create_directories(dir);
    std::ofstream(file) << "x\n";
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

}  // namespace

TEST(FileChecks, SaysWhatEachKindOfPathIs) {
  const Scratch s;
  EXPECT_EQ(whyNotRegularFile(s.file.string()), "");
  EXPECT_EQ(whyNotRegularFile(s.dir.string()), "is a folder, not a file");
  EXPECT_EQ(whyNotRegularFile((s.dir / "missing.txt").string()), "does not exist");
  EXPECT_EQ(whyNotRegularFile("/dev/null"), "is not a regular file");
  EXPECT_EQ(whyNotDirectory(s.dir.string()), "");
  EXPECT_EQ(whyNotDirectory(s.file.string()), "is not a folder");
  EXPECT_EQ(whyNotDirectory((s.dir / "missing").string()), "does not exist");
}

TEST(FileChecks, FollowsSymbolicLinks) {
  const Scratch s;
  fs::create_symlink(s.file, s.dir / "link.txt");
  fs::create_symlink(s.dir / "gone.txt", s.dir / "dangling.txt");
  EXPECT_EQ(whyNotRegularFile((s.dir / "link.txt").string()), "");
  EXPECT_EQ(whyNotRegularFile((s.dir / "dangling.txt").string()), "does not exist");
}

TEST(FileChecks, ReportsAPathTheSystemRefusesInsteadOfThrowing) {
  const Scratch s;
  const std::string too_long = (s.dir / (std::string(300, 'x') + ".obj")).string();
  EXPECT_THROW((void)fs::is_regular_file(too_long), fs::filesystem_error);  // why these functions exist
  EXPECT_EQ(whyNotRegularFile(too_long), "cannot be looked up: File name too long");
  EXPECT_EQ(whyNotDirectory(too_long), "cannot be looked up: File name too long");
}
