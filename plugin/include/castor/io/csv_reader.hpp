#pragma once
// Reads a numeric CSV table as csv_writer.hpp writes it (reference.csv, theory.csv): one header
// line of column names, then rows of numbers (shortest round-trip form; nan and inf accepted).
// Any problem is an InputError naming the file and the line.

#include <cstddef>
#include <string>
#include <vector>

namespace castor::io {

struct CsvTable {
  std::string path;
  std::vector<std::string> columns;
  std::vector<double> values;  // row-major, numRows() x columns.size()

  std::size_t numRows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  /// -1 if the table has no such column.
  int columnIndex(const std::string& name) const;
  double at(std::size_t row, std::size_t column) const { return values[row * columns.size() + column]; }
  /// Index of a column that must be present; InputError naming the file otherwise.
  std::size_t requireColumn(const std::string& name) const;
};

/// Throws InputError if the file is missing or unreadable, has no header, a row with the wrong
/// number of fields or a field that is not a number.
CsvTable readCsv(const std::string& path);

/// Same, from text; `source_name` is used in messages.
CsvTable parseCsv(const std::string& text, const std::string& source_name);

}  // namespace castor::io
