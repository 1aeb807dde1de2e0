// Tests plugin/src/io/csv_reader.cpp: reads back what csv_writer writes, exactly; rejects bad tables.
#include "castor/io/csv_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "castor/core/errors.hpp"
#include "castor/io/csv_writer.hpp"
#include "render/run_fixture.hpp"

using namespace castor;

TEST(CsvReader, ReadsBackTheWritersNumbersExactly) {
  test::TempDir dir("csv");
  const std::string path = (dir.path / "t.csv").string();
  const std::vector<std::vector<double>> rows = {
      {0.0, -0.0, 1.0 / 3.0}, {-2.5e-17, 6.02214076e23, std::numeric_limits<double>::quiet_NaN()}, {1e-300, -7.25, 42.0}};
  {
    io::CsvWriter w(path, {"t", "x_m", "q_rad"});
    for (const auto& r : rows) w.row(r);
    w.close();
  }
  const io::CsvTable t = io::readCsv(path);
  ASSERT_EQ(t.columns, (std::vector<std::string>{"t", "x_m", "q_rad"}));
  ASSERT_EQ(t.numRows(), rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < 3; ++c) {
      if (std::isnan(rows[r][c]))
        EXPECT_TRUE(std::isnan(t.at(r, c)));
      else
        EXPECT_EQ(t.at(r, c), rows[r][c]) << r << "," << c;
    }
  EXPECT_EQ(t.columnIndex("q_rad"), 2);
  EXPECT_EQ(t.columnIndex("nope"), -1);
  EXPECT_THROW(t.requireColumn("nope"), InputError);
}

TEST(CsvReader, AcceptsWindowsLineEndsAndAHeaderOnly) {
  const io::CsvTable t = io::parseCsv("a,b\r\n1,2\r\n", "x.csv");
  ASSERT_EQ(t.numRows(), 1u);
  EXPECT_EQ(t.at(0, 1), 2.0);
  EXPECT_EQ(io::parseCsv("a,b\n", "x.csv").numRows(), 0u);
}

namespace {

std::string errorOf(const std::string& text) {
  try {
    io::parseCsv(text, "bad.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CsvReader, NamesTheLineOfABadRow) {
  EXPECT_NE(errorOf("").find("empty"), std::string::npos);
  const std::string short_row = errorOf("a,b,c\n1,2,3\n4,5\n");
  EXPECT_NE(short_row.find("bad.csv: line 3"), std::string::npos) << short_row;
  const std::string long_row = errorOf("a,b\n1,2,3\n");
  EXPECT_NE(long_row.find("line 2"), std::string::npos) << long_row;
  const std::string word = errorOf("a,b\n1,x\n");
  EXPECT_NE(word.find("'b' is not a number"), std::string::npos) << word;
  EXPECT_NE(errorOf("a,,b\n").find("empty column name"), std::string::npos);
}

TEST(CsvReader, MissingFileIsAnInputError) {
  try {
    io::readCsv("/nonexistent/reference.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/reference.csv"), std::string::npos);
  }
}
