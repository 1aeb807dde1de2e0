#include "castor/scene/coefficient_table_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"
#include "castor/core/number_text.hpp"

namespace castor::scene {

hydro::CoefficientTable readCoefficientTable(const std::string& path) {
  if (const std::string why = whyNotRegularFile(path); !why.empty())
    throw InputError(path, "", "the coefficient table " + why + " (expected a CSV file alpha_deg,cd,cl)");
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the coefficient table (expected a CSV file alpha_deg,cd,cl)");
  hydro::CoefficientTable t;
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (!header_seen) {
      std::string h = line.substr(first);
      h.erase(std::remove_if(h.begin(), h.end(), [](char ch) { return ch == ' ' || ch == '\t' || ch == '\r'; }), h.end());
      if (h != "alpha_deg,cd,cl")
        throw InputError(path, "line " + std::to_string(line_no), "found header '" + line + "', expected 'alpha_deg,cd,cl'");
      header_seen = true;
      continue;
    }
    std::stringstream ss(line);
    std::string cell;
    double v[3];
    for (int k = 0; k < 3; ++k) {
      if (!std::getline(ss, cell, ','))
        throw InputError(path, "line " + std::to_string(line_no), "expected 3 numbers alpha_deg,cd,cl, found '" + line + "'");
      try {
        std::size_t used = 0;
        v[k] = std::stod(cell, &used);
        if (cell.find_first_not_of(" \t\r", used) != std::string::npos) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        throw InputError(path, "line " + std::to_string(line_no), "'" + cell + "' is not a number");
      }
      if (!std::isfinite(v[k])) throw InputError(path, "line " + std::to_string(line_no), "'" + cell + "' is not finite");
    }
    if (std::getline(ss, cell, ','))
      throw InputError(path, "line " + std::to_string(line_no), "expected 3 columns alpha_deg,cd,cl, found more");
    const double alpha = v[0] * M_PI / 180.0;
    if (!t.alpha_rad.empty() && alpha <= t.alpha_rad.back())
      throw InputError(path, "line " + std::to_string(line_no),
                       "alpha_deg is " + numberText(v[0]) + " after " + numberText(t.alpha_rad.back() * 180.0 / M_PI) +
                           " on the row before; expected alpha_deg to increase strictly from row to row");
    if (v[1] < 0.0) throw InputError(path, "line " + std::to_string(line_no), "cd is " + numberText(v[1]) + ", expected >= 0");
    t.alpha_rad.push_back(alpha);
    t.drag.push_back(v[1]);
    t.lift.push_back(v[2]);
  }
  if (!header_seen) throw InputError(path, "", "empty table, expected header 'alpha_deg,cd,cl' and at least two rows");
  if (t.alpha_rad.size() < 2)
    throw InputError(path, "", "a table needs at least two rows, found " + std::to_string(t.alpha_rad.size()));
  constexpr double tol = 1e-9;
  if (t.alpha_rad.front() > tol || t.alpha_rad.back() < M_PI / 2 - tol)
    throw InputError(path, "",
                     "the table covers alpha_deg from " + numberText(t.alpha_rad.front() * 180.0 / M_PI) + " to " +
                         numberText(t.alpha_rad.back() * 180.0 / M_PI) +
                         "; expected 0 to 90 (the angle of attack of a two-sided plate)");
  return t;
}

}  // namespace castor::scene
