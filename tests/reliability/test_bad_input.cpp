// Tests: bad user input end to end (scene_loader.cpp, toml_section.cpp, urdf_loader.cpp,
// triangle_mesh.cpp, coefficient_table_file.cpp, tools/castor_main.cpp), through the real binary.
//
// tests/corpus/expected_errors.txt lists each case: the command line, run in tests/corpus, and the
// exact message castor must print. Each case is one test: exit status 2 (or the status the case
// names), exactly that stderr, and nothing written to the output folder, since input is checked
// before anything is simulated.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "child_process.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kCorpus = CASTOR_SOURCE_DIR "/tests/corpus";

struct Case {
  std::string name;
  int exit_status = 2;
  std::vector<std::string> args;  // after the program name
  std::string expected_err;       // exact stderr
  int line = 0;                   // in expected_errors.txt
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// Splits on blanks; '...' groups a value that contains blanks.
std::vector<std::string> splitArgs(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false, any = false;
  for (char c : s) {
    if (c == '\'') {
      quoted = !quoted;
      any = true;
    } else if (!quoted && (c == ' ' || c == '\t')) {
      if (any) out.push_back(cur);
      cur.clear();
      any = false;
    } else {
      cur += c;
      any = true;
    }
  }
  if (any) out.push_back(cur);
  return out;
}

// Format (see the file's own header): "== name" or "== name (exit N)", then "$ castor ARGS",
// then the expected stderr lines, up to a blank line. '#' lines are comments.
std::vector<Case> loadCases() {
  std::vector<Case> cases;
  std::ifstream in(kCorpus + "/expected_errors.txt");
  std::string line;
  int n = 0;
  Case* c = nullptr;
  bool in_err = false;
  const std::regex head(R"(^== ([A-Za-z0-9_]+)( \(exit ([0-9]+)\))?$)");
  while (std::getline(in, line)) {
    ++n;
    std::smatch m;
    if (!in_err && (line.empty() || line[0] == '#')) continue;
    if (std::regex_match(line, m, head)) {
      cases.push_back(Case{m[1], m[3].matched ? std::stoi(m[3]) : 2, {}, "", n});
      c = &cases.back();
      in_err = false;
    } else if (c && (line == "$ castor" || line.rfind("$ castor ", 0) == 0)) {
      c->args = splitArgs(line.substr(8));
      in_err = true;
    } else if (c && in_err && !line.empty()) {
      c->expected_err += line + "\n";
    } else if (line.empty()) {
      in_err = false;
    } else {
      cases.push_back(Case{"malformed_line_" + std::to_string(n), -1, {}, line, n});
    }
  }
  return cases;
}

class BadInput : public testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithTheMessage) {
  const Case& c = GetParam();
  ASSERT_GE(c.exit_status, 0) << "expected_errors.txt line " << c.line << " is not part of a case: " << c.expected_err;
  const fs::path out = fs::temp_directory_path() / ("castor_bad_input_" + std::to_string(getpid())) / c.name;
  fs::remove_all(out);
  std::vector<std::string> argv{CASTOR_BINARY};
  argv.insert(argv.end(), c.args.begin(), c.args.end());
  const bool own_out = !c.args.empty() && c.args[0] == "run" && std::find(c.args.begin(), c.args.end(), "--out") == c.args.end();
  if (own_out) argv.insert(argv.end(), {"--out", out.string()});

  const castor::test::ChildResult r = castor::test::runChild(argv, kCorpus, 120.0);
  SCOPED_TRACE("expected_errors.txt line " + std::to_string(c.line));
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.signal, 0) << "castor was killed by signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.exit_status, c.exit_status) << r.err;
  EXPECT_EQ(r.err, c.expected_err);
  if (c.exit_status != 0 && own_out) EXPECT_FALSE(fs::exists(out)) << "bad input must be rejected before anything is written";
  fs::remove_all(out.parent_path() / c.name);
}

std::string caseName(const testing::TestParamInfo<Case>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(loadCases()), caseName);

// Every file of the corpus is exercised: named by some case's command line or message, or used
// by a base scene or URDF of the corpus (one_link.urdf, flat_plate.csv).
TEST(BadInputCorpus, EveryFileHasACase) {
  std::string table = castor::test::readFile(kCorpus + "/expected_errors.txt");
  for (const char* dir : {"scenes", "urdf"})
    for (const auto& e : fs::directory_iterator(kCorpus + "/" + dir)) table += castor::test::readFile(e.path().string());
  std::set<std::string> names;
  for (const Case& c : loadCases()) names.insert(c.name);
  for (const char* dir : {"scenes", "urdf", "meshes", "tables", "sweeps"})
    for (const auto& e : fs::directory_iterator(kCorpus + "/" + dir))
      EXPECT_NE(table.find(std::string(dir) + "/" + e.path().filename().string()), std::string::npos)
          << e.path() << " is not used by any case of expected_errors.txt";
  EXPECT_EQ(names.size(), loadCases().size()) << "two cases have the same name";
}

}  // namespace
