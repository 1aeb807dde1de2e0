#include "castor/io/csv_writer.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace castor::io {

CsvWriter::CsvWriter(std::string path, const std::vector<std::string>& columns)
    : path_(std::move(path)), partial_(path_ + ".partial"), num_columns_(columns.size()) {
  file_ = std::fopen(partial_.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot write '" + partial_ + "': " + std::strerror(errno));
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  header += '\n';
  std::fwrite(header.data(), 1, header.size(), file_);
}

CsvWriter::~CsvWriter() {
  try {
    close();
  } catch (...) {
    // Destructors must not throw; close() was called explicitly on the normal path.
  }
}

void CsvWriter::row(const double* values) {
  line_.clear();
  char buf[32];
  for (std::size_t i = 0; i < num_columns_; ++i) {
    if (i) line_ += ',';
    const auto res = std::to_chars(buf, buf + sizeof buf, values[i]);
    line_.append(buf, res.ptr);
  }
  line_ += '\n';
  std::fwrite(line_.data(), 1, line_.size(), file_);
}

void CsvWriter::close() {
  if (!file_) return;
  const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  std::fclose(file_);
  file_ = nullptr;
  if (!ok) throw std::runtime_error("writing '" + partial_ + "' failed");
  std::filesystem::rename(partial_, path_);
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  std::FILE* f = std::fopen(partial.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write '" + partial + "': " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  std::fclose(f);
  if (!ok) throw std::runtime_error("writing '" + partial + "' failed");
  std::filesystem::rename(partial, path);
}

}  // namespace castor::io
