#pragma once
// `castor validate` as a library call (docs/physics.md §8): named cases that run the reference
// simulator (Bullet with the hydrodynamics plugin) and compare one figure each against a value
// computed without castor's force laws, gait, kinematics or theory: a closed form written out in
// the case, another engine (MuJoCo's own fluid model), or published measurements in a data file.
// This is validation; the reference-vs-theory comparison is verification (both share the laws).

#include <functional>
#include <string>
#include <vector>

namespace castor::validation {

/// One compared figure of a case.
struct Row {
  std::string case_name;
  std::string quantity;    // what is compared, with its unit
  double castor = 0.0;     // the reference simulator's figure
  double reference = 0.0;  // the independent value
  double tolerance = 0.0;  // allowed |castor - reference|, same unit
  std::string source;      // where the reference value comes from
  double error() const;    // |castor - reference|
  bool pass() const;       // finite and error <= tolerance
};

struct CaseContext {
  std::string work_dir;    // the case's own folder for the robot and scene it writes
  std::string source_dir;  // the repository (scenes/, meshes/, data/)
  /// Make the castor side physically wrong (a sign flipped in the case's input) while the
  /// reference value stays: the case must then fail. Used by the tests to show each case can fail.
  bool corrupt = false;
};

struct Case {
  std::string name;
  std::string description;
  bool fast = true;  // part of the CI subset (a few seconds at most)
  std::function<std::vector<Row>(const CaseContext&)> run;
};

/// Every case, in table order.
const std::vector<Case>& allCases();

struct Report {
  std::vector<Row> rows;
  std::vector<std::string> errors;  // a case that threw: "name: message" (counts as a failure)
  bool allPass() const;
};

/// Runs the named cases (all if `only` is empty; InputError naming the unknown case otherwise).
/// Each case writes into work_root/<case name>/.
Report runCases(const std::vector<std::string>& only, const std::string& work_root, const std::string& source_dir,
                bool corrupt = false, const std::function<void(const std::string&)>& progress = {});

/// The table: case, quantity, castor, reference, error, tolerance, pass (markdown).
std::string markdownTable(const Report& report);
std::string jsonReport(const Report& report);

}  // namespace castor::validation
