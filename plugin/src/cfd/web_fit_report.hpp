#pragma once
// The study report's section on castor's foot law fitted to the web cases (cfd/web_fit.hpp): the
// fitted C_N(alpha) and added-mass factor, every case's errors with the scene's law and with the
// fitted one (fitted cases and held-out cases apart), and the table web_cfd.csv with provenance.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "castor/cfd/study.hpp"
#include "castor/cfd/web_fit.hpp"

namespace castor::cfd {

struct WebFitCase {
  WebRole role = WebRole::fit;
  WebHistory history;                        // the CFD's last cycle
  std::vector<WebComponents> scene_law;      // the scene's law at the same samples (extended web)
  double scene_law_thrust_schedule_N = 0.0;  // its mean F_x with the web on the gait's schedule
  std::string case_sha256;
  long cells = 0;
};

/// C_N's nodes, deg: every 15 deg (six values and c_a against 600 equations a history).
const std::vector<double>& webFitNodes();

/// Writes the section to md and web_cfd.csv into staging_dir; returns the section in numbers
/// (null when no case has the fit role). provenance_lines go into the table's header as comments.
nlohmann::json writeWebFitSection(const std::vector<WebFitCase>& cases, std::ostream& md, const std::string& staging_dir,
                                  const std::vector<std::string>& provenance_lines);

}  // namespace castor::cfd
