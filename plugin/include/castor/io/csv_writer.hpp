#pragma once
// Streams a table of numbers to CSV: header first, one row per sample, each number in its
// shortest round-trip form (std::to_chars), so output is exact and byte-identical run to run.
// Rows go to "<path>.partial", renamed to <path> by close(): a crash, or a writer destroyed
// without close() (an exception unwinding), never leaves a half-written file under the final name. A write the system refuses
// throws castor::WriteError naming the file, what it holds and the system's reason; the rows written until then stay in
// "<path>.partial".

#include <cstdio>
#include <string>
#include <vector>

namespace castor::io {

class CsvWriter {
 public:
  /// what: what the table holds, for error messages ("the reference's samples").
  CsvWriter(std::string path, const std::vector<std::string>& columns, std::string what = "a table");
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void row(const double* values);
  void row(const std::vector<double>& values) { row(values.data()); }
  /// Flushes, closes and renames into place. Throws castor::WriteError on an I/O failure.
  void close();

 private:
  void put(const std::string& text);
  [[noreturn]] void fail(int err);

  std::string path_;
  std::string partial_;
  std::string what_;
  std::FILE* file_ = nullptr;
  std::size_t num_columns_ = 0;
  std::string line_;
};

/// Writes text to path through "<path>.partial" and a rename; castor::WriteError if the system
/// refuses (what: what the file holds, for the message).
void writeFileAtomically(const std::string& path, const std::string& text, const std::string& what = "a file");

}  // namespace castor::io
