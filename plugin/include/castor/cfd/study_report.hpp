#pragma once
// A study's report, from its case folders alone (OUT/runs/<id>/summary.json and forces.csv), so
// `castor cfd --collect` after any engine writes the same one. OUT becomes a run folder of its own
// (io/run_folder.hpp: staged, published whole, its files recorded with their SHA-256):
//   cfd.json  every case's converged result, the checks against published data (each with its
//             source file, the reference value, the error and the tolerance), the grid
//             convergence index, the fits in castor's scene form, the incidence and sideslip
//             derivatives beside castor's Munk moment, the oscillations' added mass and damping,
//             the time it all took;
//   cfd.md    the same as tables;
//   hull_coefficients.toml  (a study with the hull in a stream at two speeds or more) the
//             [body] coefficients a scene reads (`body.coefficients`), with their provenance:
//             OpenFOAM's build, the hull mesh's SHA-256, and each case's hash, cells, iterations
//             and wall time;
//   figures   made by tools/plot_cfd.py (cfd_*.png), if Debian's python3-matplotlib is there.
//
// Reference files are CSV with '#' comment lines (the source of each number) and a header:
//   reynolds,cd           (sphere, plate) the drag coefficient, interpolated linearly in log Re;
//   dof,added             (hull_oscillation) added mass or inertia about the moment point;
//   b_over_a,ca           (plate_oscillation) a rectangular plate's added mass normal to itself,
//                         m_a = ca rho (pi/4) a^2 b (a the shorter side), linear in b/a.

#include <string>
#include <vector>

#include "castor/cfd/study.hpp"

namespace castor::cfd {

struct ReportOutcome {
  std::size_t completed = 0, diverged = 0, failed = 0, missing = 0;
  std::size_t checks = 0, checks_failed = 0;
  std::string markdown_path, json_path, coefficients_path;
  std::string figures_error;  // "" when the figures were made
};

/// Writes the report into `out_dir` (locking it; holder names the command for others' messages).
/// A case without a result yet is listed as missing; the report is still written.
ReportOutcome writeStudyReport(const Study& study, const std::string& out_dir, const std::string& holder);

/// A reference table: the rows' numeric columns by name, and the comment lines (the sources).
struct ReferenceTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> sources;  // the '#' lines, without the '#'
};
/// InputError naming the file and line for a table it cannot read.
ReferenceTable readReferenceTable(const std::string& path);

/// C_D at `reynolds` from a reynolds,cd table: linear in log10 Re between the rows that bracket it.
/// InputError if Re lies outside the table.
double interpolateDrag(const ReferenceTable& t, const std::string& path, double reynolds);

/// The added mass (kg) of a thin rectangular plate of sides `side1_m` and `side2_m` moving normal to
/// itself in water of density `rho_kgm3`, from a b_over_a,ca table: m_a = ca rho (pi/4) a^2 b, a the
/// shorter side, ca linear in b/a between the rows that bracket it. InputError if b/a lies outside.
double rectangularPlateAddedMass_kg(const ReferenceTable& t, const std::string& path, double side1_m, double side2_m,
                                    double rho_kgm3);

}  // namespace castor::cfd
