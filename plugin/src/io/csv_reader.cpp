#include "castor/io/csv_reader.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"

namespace castor::io {

int CsvTable::columnIndex(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::size_t CsvTable::requireColumn(const std::string& name) const {
  const int i = columnIndex(name);
  if (i < 0) throw InputError(path, "header", "no column '" + name + "'");
  return static_cast<std::size_t>(i);
}

namespace {

// One line without its end-of-line characters ("\n" or "\r\n").
bool nextLine(const std::string& text, std::size_t& pos, std::string_view& line) {
  if (pos >= text.size()) return false;
  std::size_t end = text.find('\n', pos);
  if (end == std::string::npos) end = text.size();
  std::size_t stop = end;
  if (stop > pos && text[stop - 1] == '\r') --stop;
  line = std::string_view(text).substr(pos, stop - pos);
  pos = end + 1;
  return true;
}

std::string lineName(std::size_t n) { return "line " + std::to_string(n); }

}  // namespace

CsvTable parseCsv(const std::string& text, const std::string& source_name) {
  CsvTable table;
  table.path = source_name;
  std::size_t pos = 0, line_no = 0;
  std::string_view line;
  if (!nextLine(text, pos, line) || line.empty()) throw InputError(source_name, "line 1", "the table is empty (no header line)");
  ++line_no;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    table.columns.emplace_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (table.columns.back().empty()) throw InputError(source_name, "line 1", "empty column name in the header");
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  const std::size_t n = table.columns.size();
  while (nextLine(text, pos, line)) {
    ++line_no;
    if (line.empty()) continue;  // a trailing empty line
    std::size_t field = 0;
    const char* p = line.data();
    const char* end = line.data() + line.size();
    while (true) {
      if (field == n) throw InputError(source_name, lineName(line_no), "more than the header's " + std::to_string(n) + " fields");
      double v = 0.0;
      const auto res = std::from_chars(p, end, v);
      if (res.ec != std::errc() || (res.ptr != end && *res.ptr != ','))
        throw InputError(source_name, lineName(line_no), "field '" + table.columns[field] + "' is not a number");
      table.values.push_back(v);
      ++field;
      if (res.ptr == end) break;
      p = res.ptr + 1;
    }
    if (field != n)
      throw InputError(source_name, lineName(line_no),
                       std::to_string(field) + " fields where the header has " + std::to_string(n));
  }
  return table;
}

CsvTable readCsv(const std::string& path) {
  if (const std::string why = whyNotRegularFile(path); !why.empty()) throw InputError(path, "", "file " + why);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return parseCsv(s.str(), path);
}

}  // namespace castor::io
