#pragma once
// Streams a table of numbers to CSV: header first, one row per sample, each number in its
// shortest round-trip form (std::to_chars), so output is exact and byte-identical run to run.
// Rows go to "<path>.partial", renamed to <path> by close() (or the destructor): a crash never
// leaves a half-written file under the final name.

#include <cstdio>
#include <string>
#include <vector>

namespace castor::io {

class CsvWriter {
 public:
  CsvWriter(std::string path, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  std::size_t numColumns() const { return num_columns_; }
  void row(const double* values);
  void row(const std::vector<double>& values) { row(values.data()); }
  /// Flushes, closes and renames into place. Throws std::runtime_error on an I/O failure.
  void close();

 private:
  std::string path_;
  std::string partial_;
  std::FILE* file_ = nullptr;
  std::size_t num_columns_ = 0;
  std::string line_;
};

/// Writes text to path through "<path>.partial" and a rename.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace castor::io
