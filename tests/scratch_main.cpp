// The tests' main: each test process works in a scratch folder of its own, removed when the
// process ends, so that a run of the suite leaves nothing in the system's temporary folder.
// TMPDIR points there for the test and for the castor processes it starts
// (std::filesystem::temp_directory_path reads it). CASTOR_KEEP_TEST_FILES=1 keeps the folder
// and prints its path, to look at what a failing test wrote.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const char* base = std::getenv("TMPDIR");
  std::string dir = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/castor_tests.XXXXXX";
  if (mkdtemp(dir.data()) == nullptr) {
    std::perror(("cannot create the tests' scratch folder " + dir).c_str());
    return 1;
  }
  setenv("TMPDIR", dir.c_str(), 1);
  const int result = RUN_ALL_TESTS();
  const char* keep = std::getenv("CASTOR_KEEP_TEST_FILES");
  if (keep != nullptr && std::string(keep) == "1") {
    std::fprintf(stderr, "test files kept in %s\n", dir.c_str());
  } else {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  return result;
}
