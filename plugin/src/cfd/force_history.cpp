#include "castor/cfd/force_history.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "castor/core/errors.hpp"

namespace castor::cfd {

namespace {

std::ifstream openOrThrow(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", std::string("cannot be read (") + std::strerror(errno) + ")");
  return in;
}

// Numbers of a line with the parentheses of "(x y z)" groups taken as spaces; strtod reads "nan".
bool numbers(std::string line, std::vector<double>& out) {
  for (char& ch : line)
    if (ch == '(' || ch == ')' || ch == '\t') ch = ' ';
  out.clear();
  const char* p = line.c_str();
  for (;;) {
    while (*p == ' ' || *p == '\r') ++p;
    if (!*p) return true;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) return false;
    out.push_back(v);
    p = end;
  }
}

// Rows of 10 numbers: time, then total, pressure and viscous vectors.
std::vector<std::vector<double>> vectorRows(const std::string& path) {
  std::ifstream in = openOrThrow(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  std::vector<double> v;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    if (!numbers(line, v) || v.size() != 10)
      throw InputError(
          path, "line " + std::to_string(n),
          "expected a time and three (x y z) vectors (total, pressure, viscous), found '" + line.substr(0, 120) + "'");
    rows.push_back(v);
  }
  return rows;
}

}  // namespace

std::vector<ForceSample> readForceHistory(const std::string& force_dat, const std::string& moment_dat) {
  const auto f = vectorRows(force_dat);
  const auto m = vectorRows(moment_dat);
  if (f.size() != m.size())
    throw InputError(moment_dat, "",
                     "lists " + std::to_string(m.size()) + " times, " + force_dat + " lists " + std::to_string(f.size()) +
                         "; expected the same times in both (a run that stopped while writing them?)");
  std::vector<ForceSample> out(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i][0] != m[i][0])
      throw InputError(moment_dat, "row " + std::to_string(i + 1),
                       "is for time " + std::to_string(m[i][0]) + ", " + force_dat + " for " + std::to_string(f[i][0]) +
                           "; expected the same");
    ForceSample& s = out[i];
    s.time = f[i][0];
    s.force_N = Vec3(f[i][1], f[i][2], f[i][3]);
    s.pressure_force_N = Vec3(f[i][4], f[i][5], f[i][6]);
    s.viscous_force_N = Vec3(f[i][7], f[i][8], f[i][9]);
    s.moment_Nm = Vec3(m[i][1], m[i][2], m[i][3]);
    s.pressure_moment_Nm = Vec3(m[i][4], m[i][5], m[i][6]);
    s.viscous_moment_Nm = Vec3(m[i][7], m[i][8], m[i][9]);
  }
  return out;
}

Residuals readResiduals(const std::string& path) {
  std::ifstream in = openOrThrow(path);
  Residuals r;
  std::vector<std::string> columns;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    {
      std::istringstream s(line[0] == '#' ? line.substr(1) : line);
      std::string c;
      while (s >> c) cells.push_back(c);
    }
    if (line[0] == '#') {
      if (!cells.empty() && cells[0] == "Time") columns = cells;
      continue;
    }
    if (columns.empty())
      throw InputError(path, "line " + std::to_string(n), "comes before the header (# Time ...) naming the columns");
    if (cells.size() != columns.size())
      throw InputError(path, "line " + std::to_string(n),
                       "has " + std::to_string(cells.size()) + " columns, the header names " + std::to_string(columns.size()));
    char* end = nullptr;
    r.times.push_back(std::strtod(cells[0].c_str(), &end));
    for (std::size_t i = 1; i < columns.size(); ++i) {
      const std::string& name = columns[i];
      const std::string tail = "_initial";
      if (name.size() <= tail.size() || name.compare(name.size() - tail.size(), tail.size(), tail) != 0) continue;
      const double v = std::strtod(cells[i].c_str(), &end);
      if (end == cells[i].c_str())
        throw InputError(path, "line " + std::to_string(n), "column " + name + " is '" + cells[i] + "', expected a number");
      r.initial[name.substr(0, name.size() - tail.size())].push_back(v);
    }
  }
  return r;
}

namespace {

std::vector<YPlus> yPlusRows(const std::string& path, const std::string& patch) {
  std::ifstream in = openOrThrow(path);
  std::vector<YPlus> rows;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    YPlus y;
    std::string name;
    if (!(s >> y.time >> name >> y.min >> y.max >> y.average))
      throw InputError(path, "line " + std::to_string(n), "expected time, patch, min, max and average y+");
    if (name != patch) continue;
    y.found = true;
    rows.push_back(y);
  }
  return rows;
}

}  // namespace

YPlus readYPlus(const std::string& path, const std::string& patch) {
  const auto rows = yPlusRows(path, patch);
  return rows.empty() ? YPlus{} : rows.back();
}

YPlus yPlusRange(const std::string& path, const std::string& patch) {
  const auto rows = yPlusRows(path, patch);
  if (rows.empty()) return {};
  YPlus y = rows.front();
  double sum = 0.0;
  for (const YPlus& r : rows) {
    y.min = std::min(y.min, r.min);
    y.max = std::max(y.max, r.max);
    sum += r.average;
  }
  y.average = sum / rows.size();
  y.time = rows.back().time;
  return y;
}

}  // namespace castor::cfd
