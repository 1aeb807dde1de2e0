#include "castor/validation/suite.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cases.hpp"
#include "castor/core/errors.hpp"

namespace castor::validation {

double Row::error() const { return std::abs(castor - reference); }
bool Row::pass() const { return std::isfinite(castor) && std::isfinite(reference) && error() <= tolerance; }

bool Report::allPass() const {
  if (!errors.empty() || rows.empty()) return false;
  for (const Row& r : rows)
    if (!r.pass()) return false;
  return true;
}

const std::vector<Case>& allCases() {
  static const std::vector<Case> cases = [] {
    std::vector<Case> all;
    for (auto&& list : {closedFormCases(), webAddedMassCases(), mujocoCases(), publishedCases(), cfdDataCases()})
      for (const Case& c : list) all.push_back(c);
    return all;
  }();
  return cases;
}

Report runCases(const std::vector<std::string>& only, const std::string& work_root, const std::string& source_dir, bool corrupt,
                const std::function<void(const std::string&)>& progress) {
  const std::vector<Case>& cases = allCases();
  for (const std::string& name : only) {
    bool known = false;
    for (const Case& c : cases) known = known || c.name == name;
    if (!known) {
      std::string names;
      for (const Case& c : cases) names += (names.empty() ? "" : ", ") + c.name;
      throw InputError("--only", name, "is not a validation case; expected one of " + names);
    }
  }
  Report report;
  for (const Case& c : cases) {
    if (!only.empty() && std::find(only.begin(), only.end(), c.name) == only.end()) continue;
    if (progress) progress(c.name);
    CaseContext ctx;
    ctx.work_dir = (std::filesystem::path(work_root) / c.name).string();
    ctx.source_dir = source_dir;
    ctx.corrupt = corrupt;
    try {
      for (Row r : c.run(ctx)) {
        r.case_name = c.name;
        report.rows.push_back(r);
      }
    } catch (const std::exception& e) {
      report.errors.push_back(c.name + ": " + e.what());
    }
  }
  return report;
}

namespace {

std::string fmt(double x) {
  std::ostringstream s;
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : "inf";
  const double a = std::abs(x);
  if (a != 0.0 && (a < 1e-3 || a >= 1e5))
    s << std::setprecision(3) << std::scientific << x;
  else
    s << std::setprecision(5) << x;
  return s.str();
}

}  // namespace

std::string markdownTable(const Report& report) {
  std::ostringstream md;
  md << "| case | quantity | castor | reference | error | tolerance | pass |\n|---|---|---:|---:|---:|---:|---|\n";
  for (const Row& r : report.rows)
    md << "| " << r.case_name << " | " << r.quantity << " | " << fmt(r.castor) << " | " << fmt(r.reference) << " | "
       << fmt(r.error()) << " | " << fmt(r.tolerance) << " | " << (r.pass() ? "yes" : "**NO**") << " |\n";
  for (const std::string& e : report.errors) md << "| " << e << " | | | | | | **NO** |\n";
  std::size_t passed = 0;
  for (const Row& r : report.rows) passed += r.pass() ? 1 : 0;
  md << "\n" << passed << " of " << report.rows.size() << " figures pass";
  if (!report.errors.empty()) md << "; " << report.errors.size() << " case(s) failed to run";
  md << ".\n\nReference values:\n";
  std::string last;
  for (const Row& r : report.rows)
    if (r.case_name != last) {
      md << "- " << r.case_name << ": " << r.source << "\n";
      last = r.case_name;
    }
  return md.str();
}

std::string jsonReport(const Report& report) {
  nlohmann::json j;
  j["all_pass"] = report.allPass();
  j["rows"] = nlohmann::json::array();
  for (const Row& r : report.rows)
    j["rows"].push_back({{"case", r.case_name},
                         {"quantity", r.quantity},
                         {"castor", r.castor},
                         {"reference", r.reference},
                         {"error", r.error()},
                         {"tolerance", r.tolerance},
                         {"pass", r.pass()},
                         {"source", r.source}});
  j["errors"] = report.errors;
  return j.dump(2) + "\n";
}

}  // namespace castor::validation
