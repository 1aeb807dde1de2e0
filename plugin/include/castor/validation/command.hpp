#pragma once
// `castor validate` behind the command line: runs the cases, prints the table and writes
// DIR/validation.json and DIR/validation.md. Returns the exit status: 0 if every figure passes,
// 1 if one fails (InputError for an unknown case or a missing repository folder).

#include <iosfwd>
#include <string>
#include <vector>

namespace castor::validation {

struct ValidateOptions {
  std::string out_dir = "out/validation";
  std::vector<std::string> only;  // case names; empty: all
  std::string root;               // scenes/, meshes/, data/; "" castor's data folder (core/data_paths.hpp)
  bool list = false;              // print the case names and descriptions only
  bool sensitivity = false;       // instead of the cases: the sensitivity table of the shipped scenes
};

int validateCommand(const ValidateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace castor::validation
