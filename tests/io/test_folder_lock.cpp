// Tests plugin/src/io/folder_lock.cpp: flock(2) conflicts between open file descriptions, also in
// one process, so two locks taken here behave as two processes' would.
#include "castor/io/folder_lock.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "castor/core/errors.hpp"

using namespace castor;
namespace fs = std::filesystem;

namespace {

fs::path freshFolder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("castor_lock_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string lockError(const fs::path& d, io::FolderLock::Mode mode) {
  try {
    io::FolderLock l(d.string(), mode, "second", "--out");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FolderLock, ExclusiveKeepsEveryoneOutAndNamesItsHolder) {
  const fs::path d = freshFolder("excl");
  {
    io::FolderLock first(d.string(), io::FolderLock::Mode::exclusive, "castor run scenes/alternate.toml", "--out");
    ASSERT_TRUE(first.held());
    std::ifstream in(d / io::FolderLock::kFileName);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), std::to_string(getpid()) + "\ncastor run scenes/alternate.toml\n");
    for (auto mode : {io::FolderLock::Mode::exclusive, io::FolderLock::Mode::shared}) {
      const std::string e = lockError(d, mode);
      EXPECT_NE(e.find(d.string()), std::string::npos) << e;
      EXPECT_NE(e.find("--out"), std::string::npos) << e;
      EXPECT_NE(e.find("in use by process " + std::to_string(getpid()) + " (castor run scenes/alternate.toml)"),
                std::string::npos)
          << e;
    }
  }
  // Released with its holder.
  EXPECT_EQ(lockError(d, io::FolderLock::Mode::exclusive), "");
  fs::remove_all(d);
}

TEST(FolderLock, SharedLocksCoexistAndKeepAWriterOut) {
  const fs::path d = freshFolder("shared");
  io::FolderLock a(d.string(), io::FolderLock::Mode::shared, "reader a", "");
  io::FolderLock b(d.string(), io::FolderLock::Mode::shared, "reader b", "");
  EXPECT_TRUE(a.held());
  EXPECT_TRUE(b.held());
  EXPECT_NE(lockError(d, io::FolderLock::Mode::exclusive).find("in use by"), std::string::npos);
  fs::remove_all(d);
}

TEST(FolderLock, ExclusiveInAMissingFolderIsAWriteErrorWithTheReason) {
  const fs::path d = freshFolder("missing") / "not_there";
  try {
    io::FolderLock l(d.string(), io::FolderLock::Mode::exclusive, "x", "--out");
    FAIL() << "locked a folder that does not exist";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(".castor.lock"), std::string::npos) << e.what();
  }
  // A reader of a folder it cannot lock in goes on without a lock.
  io::FolderLock reader(d.string(), io::FolderLock::Mode::shared, "reader", "");
  EXPECT_FALSE(reader.held());
  fs::remove_all(d.parent_path());
}
