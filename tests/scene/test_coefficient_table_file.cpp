// Tests plugin/src/scene/coefficient_table_file.cpp: a foot's coefficient table read from its CSV,
// and the errors naming the file and line of a malformed, unsorted, short or non-covering one.
#include "castor/scene/coefficient_table_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "castor/core/errors.hpp"

using namespace castor::hydro;

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("castor_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}
}  // namespace

TEST(CoefficientTableFile, ReadsCsvInDegrees) {
  const std::string p = writeTemp("table_ok.csv", "# a comment\nalpha_deg,cd,cl\n0,0.05,0\n45,1.1,0.9\n90,1.9,0.0\n");
  const CoefficientTable t = castor::scene::readCoefficientTable(p);
  ASSERT_EQ(t.alpha_rad.size(), 3u);
  EXPECT_NEAR(t.alpha_rad[1], M_PI / 4, 1e-15);
  EXPECT_NEAR(tableCoefficients(t, M_PI / 8).drag, 0.575, 1e-12);
}

TEST(CoefficientTableFile, RejectsUnsortedShortAndNonCoveringTables) {
  const auto expectError = [](const std::string& name, const std::string& text, const std::string& fragment) {
    const std::string p = writeTemp(name, text);
    try {
      castor::scene::readCoefficientTable(p);
      FAIL() << "expected an InputError for " << name;
    } catch (const castor::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  };
  expectError("unsorted.csv", "alpha_deg,cd,cl\n0,0,0\n50,1,1\n40,1,1\n90,2,0\n", "line 4");
  expectError("short.csv", "alpha_deg,cd,cl\n0,0,0\n", "at least two rows");
  expectError("partial.csv", "alpha_deg,cd,cl\n0,0,0\n60,1,0\n", "cover");
  expectError("header.csv", "a,b,c\n0,0,0\n90,1,0\n", "header");
  expectError("nan.csv", "alpha_deg,cd,cl\n0,nan,0\n90,1,0\n", "line 2");
}
