// Tests for plugin/src/validation/command.cpp through the real binary: `castor validate` writes
// its table as markdown and JSON, exits 0 when every figure passes, 2 for an unknown case.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  const std::string cmd =
      std::string("cd ") + CASTOR_SOURCE_DIR + " && " + CASTOR_BINARY + " validate " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ValidateCommand, WritesTheTableAndExitsZeroWhenEveryFigurePasses) {
  const fs::path out = fs::temp_directory_path() / "castor_validate_command";
  fs::remove_all(out);
  ASSERT_EQ(run("--out " + out.string() + " --only roll_decay --only tow_30"), 0);
  std::ifstream in(out / "validation.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["all_pass"].get<bool>());
  EXPECT_EQ(j["rows"].size(), 5u);  // period and growth; u, v and w
  std::stringstream md;
  md << std::ifstream(out / "validation.md").rdbuf();
  EXPECT_NE(md.str().find("| tow_30 | terminal v, m/s |"), std::string::npos) << md.str();
  EXPECT_TRUE(fs::is_regular_file(out / "cases" / "roll_decay" / "hull.toml"));
  fs::remove_all(out);
}

TEST(ValidateCommand, UnknownCaseExitsTwo) {
  EXPECT_EQ(run("--out " + (fs::temp_directory_path() / "castor_validate_bad").string() + " --only no_such_case"), 2);
}

}  // namespace
