#include "castor/cfd/study_report.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "castor/app/provenance.hpp"
#include "castor/app/shipped_tool.hpp"
#include "castor/app/sweep_results.hpp"
#include "castor/cfd/coefficient_fit.hpp"
#include "castor/cfd/grid_convergence.hpp"
#include "castor/cfd/harmonic.hpp"
#include "castor/cfd/history_comparison.hpp"
#include "castor/cfd/web_law.hpp"
#include "web_fit_report.hpp"
#include "castor/cfd/web_trajectory.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/hydro/foot_added_mass.hpp"
#include "castor/hydro/munk_moment.hpp"
#include "castor/io/csv_reader.hpp"
#include "castor/io/csv_writer.hpp"
#include "castor/scene/scene_loader.hpp"
#include "castor/io/run_folder.hpp"

extern char** environ;

namespace castor::cfd {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kDeg = M_PI / 180.0;

std::string caseDir(const std::string& out, const std::string& id) { return (fs::path(out) / "runs" / id).string(); }

bool readJson(const std::string& path, json& j) {
  std::ifstream in(path);
  if (!in) return false;
  try {
    j = json::parse(in);
  } catch (const json::exception&) {
    return false;
  }
  return j.is_object();
}

std::string fmt(double v, int digits = 4) { return std::isfinite(v) ? numberText(v, digits) : "–"; }
std::string pct(double v) {
  if (!std::isfinite(v)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%+.1f %%", 100.0 * v);
  return b;
}

Vec3 vec3(const json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }
json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

// A case as the report sees it: its description and, when it has one, its run's summary.
struct CaseView {
  const CfdCase* c = nullptr;
  std::string status;  // "completed", "diverged", "failed", "interrupted" or "" (nothing yet)
  json summary;
  bool hasResult() const { return status == "completed" && summary.contains("result"); }
  const json& result() const { return summary["result"]; }
};

// tools/plot_cfd.py STAGING_DIR RUNS_DIR: "" on success, else what went wrong.
std::string makeFigures(const std::string& staging, const std::string& runs) {
  const std::string script = app::shippedToolPath("plot_cfd.py");
  if (script.empty()) return "the figure script plot_cfd.py is not at " + app::shippedToolPlacesText("plot_cfd.py");
  const char* python = "/usr/bin/python3";
  std::string py = python, sc = script, st = staging, ru = runs;
  char* argv[] = {py.data(), sc.data(), st.data(), ru.data(), nullptr};
  pid_t pid = 0;
  const int err = posix_spawn(&pid, python, nullptr, nullptr, argv, environ);
  if (err != 0) return std::string("cannot start ") + python + ": " + std::strerror(err);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return std::string("waiting for ") + script + ": " + std::strerror(errno);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  return script + (WIFSIGNALED(status) ? " was killed by signal " + std::to_string(WTERMSIG(status))
                                       : " exited with status " + std::to_string(WEXITSTATUS(status)));
}

double speedOf(const CfdCase& c) { return c.speed_mps(); }

// ---- checks ------------------------------------------------------------------------------------

struct Checks {
  json list = json::array();
  std::size_t failed = 0;
  void add(const std::string& group, const std::string& id, const std::string& quantity, double cfd, double reference,
           double tolerance, const std::string& source) {
    const double error = reference != 0.0 ? cfd / reference - 1.0 : NAN;
    const bool pass = std::isfinite(error) && std::abs(error) <= tolerance;
    if (!pass) ++failed;
    list.push_back({{"group", group},
                    {"case", id},
                    {"quantity", quantity},
                    {"cfd", cfd},
                    {"reference", reference},
                    {"relative_error", error},
                    {"tolerance", tolerance},
                    {"pass", pass},
                    {"source", source}});
  }
};

std::string sourceText(const ReferenceTable& t, const std::string& path) {
  std::string s = fs::path(path).filename().string();
  if (!t.sources.empty()) s += ": " + t.sources.front();
  return s;
}

// An oscillation case's result as the report's tables give it: added mass (total and the
// pressure's), damping, and how much the added mass changed from the next-to-last cycle to the last.
struct OscillationFigures {
  double added = NAN, pressure_added = NAN, damping = NAN, change_last_cycle = NAN;
};

OscillationFigures oscillationFigures(const json& r) {
  OscillationFigures f;
  f.added = r["added"].get<double>();
  f.pressure_added = r["pressure_added"].get<double>();
  f.damping = r["damping"].get<double>();
  const json& pc = r["per_cycle"];
  if (pc.size() >= 2)
    f.change_last_cycle = pc[pc.size() - 1]["added"].get<double>() / pc[pc.size() - 2]["added"].get<double>() - 1.0;
  return f;
}

// ---- the hull in a stream ----------------------------------------------------------------------

struct HullPoint {
  const CaseView* v;
  double u, a, b;
  int level;
  Vec3 F, M;
};

// The level the fits use: the one with the most speeds at zero incidence and sideslip, the middle
// level (1) on a tie, then the finer.
int fitLevel(const std::vector<HullPoint>& pts) {
  std::map<int, int> speeds;
  for (const HullPoint& p : pts)
    if (p.a == 0.0 && p.b == 0.0) ++speeds[p.level];
  // A group of angles alone (incidence or sideslip at one speed) has no straight-ahead point: its
  // derivatives are on the level most of its points have.
  if (speeds.empty())
    for (const HullPoint& p : pts) ++speeds[p.level];
  int best = -1, count = -1;
  for (const auto& [level, n] : speeds)
    if (n > count || (n == count && (level == 1 || (best != 1 && level > best)))) best = level, count = n;
  return best;
}

}  // namespace

ReferenceTable readReferenceTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", std::string("cannot be read (") + std::strerror(errno) + ")");
  ReferenceTable t;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      std::string s = line.substr(1);
      s.erase(0, s.find_first_not_of(' '));
      t.sources.push_back(s);
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      cell.erase(0, cell.find_first_not_of(' '));
      while (!cell.empty() && cell.back() == ' ') cell.pop_back();
      cells.push_back(cell);
    }
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw InputError(path, "line " + std::to_string(n),
                       "has " + std::to_string(cells.size()) + " cells, the header " + std::to_string(t.columns.size()));
    t.rows.push_back(cells);
  }
  if (t.columns.empty() || t.rows.empty()) throw InputError(path, "", "has no header and rows");
  return t;
}

namespace {

int column(const ReferenceTable& t, const std::string& path, const std::string& name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) return static_cast<int>(i);
  throw InputError(path, "", "has no column '" + name + "'");
}

double cellNumber(const ReferenceTable& t, const std::string& path, std::size_t row, int col) {
  const std::string& s = t.rows[row][static_cast<std::size_t>(col)];
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(v))
    throw InputError(path, "row " + std::to_string(row + 1),
                     "column " + t.columns[static_cast<std::size_t>(col)] + " is '" + s + "', expected a number");
  return v;
}

}  // namespace

double interpolateDrag(const ReferenceTable& t, const std::string& path, double re) {
  const int cr = column(t, path, "reynolds"), cd = column(t, path, "cd");
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < t.rows.size(); ++i) pts.emplace_back(cellNumber(t, path, i, cr), cellNumber(t, path, i, cd));
  std::sort(pts.begin(), pts.end());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (std::abs(pts[i].first - re) <= 1e-9 * re) return pts[i].second;
    if (i + 1 < pts.size() && pts[i].first < re && re < pts[i + 1].first) {
      const double s = (std::log10(re) - std::log10(pts[i].first)) / (std::log10(pts[i + 1].first) - std::log10(pts[i].first));
      return pts[i].second + s * (pts[i + 1].second - pts[i].second);
    }
  }
  throw InputError(path, "",
                   "covers Re from " + numberText(pts.front().first) + " to " + numberText(pts.back().first) +
                       "; the case's Re = " + numberText(re) + " is outside");
}

double rectangularPlateAddedMass_kg(const ReferenceTable& t, const std::string& path, double side1_m, double side2_m,
                                    double rho_kgm3) {
  const double a = std::min(side1_m, side2_m), b = std::max(side1_m, side2_m), ratio = b / a;
  const int cr = column(t, path, "b_over_a"), cc = column(t, path, "ca");
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < t.rows.size(); ++i) pts.emplace_back(cellNumber(t, path, i, cr), cellNumber(t, path, i, cc));
  std::sort(pts.begin(), pts.end());
  const double mass_scale = rho_kgm3 * M_PI / 4.0 * a * a * b;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (std::abs(pts[i].first - ratio) <= 1e-12 * ratio) return pts[i].second * mass_scale;
    if (i + 1 < pts.size() && pts[i].first < ratio && ratio < pts[i + 1].first) {
      const double s = (ratio - pts[i].first) / (pts[i + 1].first - pts[i].first);
      return (pts[i].second + s * (pts[i + 1].second - pts[i].second)) * mass_scale;
    }
  }
  throw InputError(path, "",
                   "covers b/a from " + numberText(pts.front().first) + " to " + numberText(pts.back().first) +
                       "; the plate's b/a = " + numberText(ratio) + " is outside");
}

ReportOutcome writeStudyReport(const Study& st, const std::string& out, const std::string& holder) {
  ReportOutcome outcome;
  io::StagedRun stage(out, holder.empty() ? "castor cfd --collect " + st.path : holder);

  std::vector<CaseView> views(st.cases.size());
  std::string build;
  double wall_s = 0.0, cpu_s = 0.0;
  json cases = json::object();
  for (std::size_t i = 0; i < st.cases.size(); ++i) {
    CaseView& v = views[i];
    v.c = &st.cases[i];
    const std::string dir = caseDir(out, v.c->id);
    v.status = app::runFolderStatus(dir);
    if (!v.status.empty() && v.status != "failed") readJson((fs::path(dir) / "summary.json").string(), v.summary);
    json entry = {{"status", v.status.empty() ? "missing" : v.status}, {"folder", dir}};
    if (v.status == "completed")
      ++outcome.completed;
    else if (v.status == "diverged")
      ++outcome.diverged;
    else if (v.status == "failed")
      ++outcome.failed;
    else
      ++outcome.missing;
    if (v.summary.is_object()) {
      for (const char* k :
           {"case_sha256", "cells", "iterations", "wall_s", "cpu_s", "y_plus", "final_residuals", "result", "message"})
        if (v.summary.contains(k)) entry[k] = v.summary[k];
      if (v.summary.contains("case")) entry["case"] = v.summary["case"];
      if (build.empty() && v.summary.contains("openfoam_build")) build = v.summary["openfoam_build"].get<std::string>();
      if (v.summary.contains("wall_s")) wall_s += v.summary["wall_s"].get<double>();
      if (v.summary.contains("cpu_s")) cpu_s += v.summary["cpu_s"].get<double>();
    }
    cases[v.c->id] = entry;
  }

  std::ostringstream md;
  md << "# CFD study " << st.name << "\n\n"
     << "Written by castor cfd from `" << st.path << "` (scene `" << st.scene_path << "`: water of density "
     << fmt(st.density_kgm3) << " kg/m^3 and kinematic viscosity " << fmt(st.kinematic_viscosity_m2ps) << " m^2/s"
     << (st.viscosity_defaulted ? ", the default" : "") << "). OpenFOAM " << (build.empty() ? "(no case has run)" : build) << ".";
  if (!st.hull_mesh.empty()) md << " Hull mesh `" << st.hull_mesh << "`, SHA-256 " << st.hull_mesh_sha256.substr(0, 16) << "….";
  md << "\n\n"
     << st.cases.size() << " cases: " << outcome.completed << " completed, " << outcome.diverged << " diverged, "
     << outcome.failed << " failed, " << outcome.missing << " without a result yet. Wall time of the cases "
     << fmt(wall_s / 60.0, 3) << " min (summed over the cases, each on one core), CPU time " << fmt(cpu_s / 60.0, 3)
     << " min.\n\n";
  for (const CaseView& v : views)
    if (v.status == "diverged") md << "- **" << v.c->id << " diverged**: " << v.summary.value("message", std::string()) << "\n";

  Checks checks;
  json groups = json::array();
  json coefficients;  // filled by the hull groups
  std::vector<const CaseView*> provenance_cases;
  std::optional<PolynomialFit> fit_x, fit_y, fit_z;
  double fit_max_speed = 0.0;
  int fit_level = -1;
  // Damping and added mass measured per dof (still water), for the coefficients file.
  std::map<int, LinearQuadraticDamping> measured_damping;
  std::map<int, double> measured_added;
  std::map<int, const CaseView*> measured_added_case;
  std::map<std::string, scene::Scene> scenes_for_law;  // by path, for the web groups: castor's law on their motions
  std::vector<WebFitCase> web_fit_cases;

  for (std::size_t gi = 0; gi < st.groups.size(); ++gi) {
    const StudyGroup& g = st.groups[gi];
    json gj = {{"table", g.table}};
    std::optional<ReferenceTable> ref;
    if (!g.reference_path.empty()) ref = readReferenceTable(g.reference_path);

    if (g.kind == GroupKind::sphere || g.kind == GroupKind::plate) {
      const char* what = g.kind == GroupKind::sphere ? "Sphere" : "Square plate normal to the stream";
      gj["kind"] = g.kind == GroupKind::sphere ? "sphere" : "plate";
      md << "## " << what << " (" << g.table << ")\n\n"
         << "| case | Re | cells | iterations | change over the last 10 % | y+ min–max | C_D | reference C_D | error | tolerance "
            "|\n"
         << "|---|---:|---:|---:|---:|---|---:|---:|---:|---:|\n";
      for (std::size_t idx : g.cases) {
        const CaseView& v = views[idx];
        md << "| " << v.c->id << " | " << fmt(v.c->reynolds(), 3) << " | ";
        if (!v.hasResult()) {
          md << (v.status.empty() ? "missing" : v.status) << " | | | | | | | |\n";
          continue;
        }
        const json& r = v.result();
        const double cd = r["drag_coefficient"].get<double>();
        double reference = NAN;
        if (ref) reference = interpolateDrag(*ref, g.reference_path, v.c->reynolds());
        md << v.summary.value("cells", 0) << " | " << v.summary.value("iterations", 0) << " | " << pct(r["change"].get<double>())
           << (r["converged"].get<bool>() ? "" : " (not converged)") << " | ";
        if (v.summary.contains("y_plus"))
          md << fmt(v.summary["y_plus"]["min"].get<double>(), 2) << "–" << fmt(v.summary["y_plus"]["max"].get<double>(), 3);
        md << " | " << fmt(cd) << " | " << fmt(reference) << " | " << pct(cd / reference - 1.0) << " | " << pct(g.tolerance)
           << " |\n";
        if (ref)
          checks.add(g.table, v.c->id, "drag coefficient C_D", cd, reference, g.tolerance, sourceText(*ref, g.reference_path));
        provenance_cases.push_back(&v);
      }
      if (ref) {
        md << "\nReference (" << fs::path(g.reference_path).filename().string() << "):";
        for (const auto& s : ref->sources) md << " " << s;
        md << "\n";
      }
      md << "\n";
    } else if (g.kind == GroupKind::hull) {
      gj["kind"] = "hull";
      std::vector<HullPoint> pts;
      md << "## The hull in a stream (" << g.table << ")\n\n"
         << "Body axes (x forward, y left, z up), the water's force and moment on the hull about its centre of mass.\n\n"
         << "| case | u m/s | incidence ° | sideslip ° | grid | cells | iterations | change | y+ min–max | F_x N | F_y N | F_z N "
            "| M_x N m | M_y N m | M_z N m |\n"
         << "|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|\n";
      for (std::size_t idx : g.cases) {
        const CaseView& v = views[idx];
        const CfdCase& c = *v.c;
        md << "| " << c.id << " | " << fmt(speedOf(c)) << " | " << fmt(c.incidence_rad / kDeg) << " | "
           << fmt(c.sideslip_rad / kDeg) << " | " << c.grid.level << " | ";
        if (!v.hasResult()) {
          md << (v.status.empty() ? "missing" : v.status) << " | | | | | | | | | |\n";
          continue;
        }
        const json& r = v.result();
        HullPoint p{&v, speedOf(c), c.incidence_rad, c.sideslip_rad, c.grid.level, vec3(r["force_N"]), vec3(r["moment_Nm"])};
        pts.push_back(p);
        md << v.summary.value("cells", 0) << " | " << v.summary.value("iterations", 0) << " | " << pct(r["change"].get<double>())
           << (r["converged"].get<bool>() ? "" : " (no)") << " | ";
        if (v.summary.contains("y_plus"))
          md << fmt(v.summary["y_plus"]["min"].get<double>(), 2) << "–" << fmt(v.summary["y_plus"]["max"].get<double>(), 3);
        md << " | " << fmt(p.F.x()) << " | " << fmt(p.F.y()) << " | " << fmt(p.F.z()) << " | " << fmt(p.M.x()) << " | "
           << fmt(p.M.y()) << " | " << fmt(p.M.z()) << " |\n";
      }
      md << "\n";

      // Grid convergence of F_x at the study's speed, three levels.
      if (g.gci_speed_mps > 0.0) {
        std::map<int, const HullPoint*> by_level;
        for (const HullPoint& p : pts)
          if (std::abs(p.u - g.gci_speed_mps) < 1e-9 && p.a == 0.0 && p.b == 0.0) by_level[p.level] = &p;
        json gc = {{"speed_mps", g.gci_speed_mps}, {"quantity", "F_x"}};
        if (by_level.size() >= 3) {
          std::vector<const HullPoint*> lv;
          for (auto it = by_level.rbegin(); it != by_level.rend() && lv.size() < 3; ++it) lv.push_back(it->second);  // fine first
          auto cellsOf = [](const HullPoint* p) { return p->v->summary.value("cells", 0L); };
          const double h1 = std::cbrt(1.0 / cellsOf(lv[0])), h2 = std::cbrt(1.0 / cellsOf(lv[1])),
                       h3 = std::cbrt(1.0 / cellsOf(lv[2]));
          const GridConvergence r = gridConvergence(lv[0]->F.x(), lv[1]->F.x(), lv[2]->F.x(), h1, h2, h3);
          gc["levels"] = json::array({lv[0]->level, lv[1]->level, lv[2]->level});
          gc["cells"] = json::array({cellsOf(lv[0]), cellsOf(lv[1]), cellsOf(lv[2])});
          gc["values_N"] = json::array({lv[0]->F.x(), lv[1]->F.x(), lv[2]->F.x()});
          gc["r21"] = r.r21;
          gc["r32"] = r.r32;
          gc["observed_order"] = r.p;
          gc["extrapolated_N"] = r.extrapolated;
          gc["gci_fine"] = r.gci_fine;
          gc["kind"] = r.kind;
          gc["tolerance"] = g.gci_tolerance;
          const bool pass = r.kind == "monotone" && r.gci_fine <= g.gci_tolerance;
          gc["pass"] = pass;
          if (!pass) ++checks.failed;
          checks.list.push_back(
              {{"group", g.table},
               {"case", lv[0]->v->c->id},
               {"quantity", r.kind == "monotone" ? std::string("GCI of F_x on the finest grid")
                                                 : "GCI of F_x on the finest grid: not defined, convergence " + r.kind},
               // Outside monotone convergence the GCI is not defined: no number in its place.
               {"cfd", r.kind == "monotone" ? json(r.gci_fine) : json(nullptr)},
               {"reference", 0.0},
               {"relative_error", r.kind == "monotone" ? json(r.gci_fine) : json(nullptr)},
               {"tolerance", g.gci_tolerance},
               {"pass", pass},
               {"source", "Roache 1998; Celik et al. 2008 (J. Fluids Eng. 130, 078001)"}});
          md << "### Grid convergence at u = " << fmt(g.gci_speed_mps) << " m/s\n\n"
             << "| grid | cells | F_x N |\n|---:|---:|---:|\n";
          for (const HullPoint* p : lv) md << "| " << p->level << " | " << cellsOf(p) << " | " << fmt(p->F.x(), 6) << " |\n";
          md << "\nRefinement ratios (cells^(1/3)) r21 = " << fmt(r.r21, 3) << ", r32 = " << fmt(r.r32, 3) << "; convergence "
             << r.kind;
          if (r.kind == "monotone") {
            md << ", observed order p = " << fmt(r.p, 3) << "; Richardson's extrapolation F_x = " << fmt(r.extrapolated, 5)
               << " N; **GCI on the finest grid " << fmt(100.0 * r.gci_fine, 3) << " %** (tolerance "
               << fmt(100.0 * g.gci_tolerance, 3) << " %; Roache's safety factor 1.25).\n\n";
          } else {
            // Outside monotone convergence the order, the extrapolation and the GCI are not defined
            // (Celik et al. 2008): printing them would read as an error estimate the grids do not give.
            const double e21 = lv[1]->F.x() - lv[0]->F.x(), e32 = lv[2]->F.x() - lv[1]->F.x();
            md << ": F_x on level " << lv[2]->level << " differs from level " << lv[1]->level << "'s by "
               << pct(e32 / lv[1]->F.x()) << " of it, and on level " << lv[1]->level << " from level " << lv[0]->level << "'s by "
               << pct(e21 / lv[0]->F.x())
               << ", so the grids are not in the asymptotic range and **no GCI is defined** (the check fails; a finer "
                  "level is needed).\n\n";
          }
          for (const HullPoint* p : lv) provenance_cases.push_back(p->v);
        } else {
          gc["error"] = "fewer than three grid levels have a result at this speed";
          md << "Grid convergence at u = " << fmt(g.gci_speed_mps) << " m/s: fewer than three levels have a result.\n\n";
        }
        gj["grid_convergence"] = gc;
      }

      // The fits in the scene's form, at one level.
      const int level = fitLevel(pts);
      std::vector<const HullPoint*> straight;
      for (const HullPoint& p : pts)
        if (p.level == level && p.a == 0.0 && p.b == 0.0) straight.push_back(&p);
      std::sort(straight.begin(), straight.end(), [](auto* x, auto* y) { return x->u < y->u; });
      if (straight.size() >= 2) {
        std::vector<double> u, drag, fy, fz;
        for (const HullPoint* p : straight) {
          u.push_back(p->u);
          drag.push_back(-p->F.x());
          fy.push_back(p->F.y());
          fz.push_back(p->F.z());
          provenance_cases.push_back(p->v);
        }
        fit_x = fitSpeedPolynomial(u, drag, true, true);
        fit_y = fitSpeedPolynomial(u, fy, true, false);
        fit_z = fitSpeedPolynomial(u, fz, true, false);
        fit_max_speed = u.back();
        fit_level = level;
        const double A = st.cases[g.cases.front()].body.reference_area_m2;
        auto poly = [](const std::array<double, 3>& c, double s) { return c[0] + s * (c[1] + s * c[2]); };
        md << "### Drag and the fit in the scene's form (grid level " << level << ")\n\n"
           << "castor's hull force is P(|u|) = c0 + c1 |u| + c2 u² per axis (docs/physics.md §4.2; drag = −F_x). Fitted here "
           << "through zero by least squares, the drag with weights 1/F² (relative errors), F_y and F_z unweighted:\n\n"
           << "- drag: c = [0, " << fmt(fit_x->c[1]) << ", " << fmt(fit_x->c[2]) << "] (largest relative residual "
           << pct(fit_x->max_relative_residual) << ")\n"
           << "- F_y: c = [0, " << fmt(fit_y->c[1], 3) << ", " << fmt(fit_y->c[2], 3) << "] (RMS residual "
           << fmt(fit_y->rms_residual, 2) << " N)\n"
           << "- F_z: c = [0, " << fmt(fit_z->c[1], 3) << ", " << fmt(fit_z->c[2], 3) << "] (RMS residual "
           << fmt(fit_z->rms_residual, 2) << " N)\n\n"
           << "| u m/s | Re | CFD drag N | C_D (frontal " << fmt(A, 3)
           << " m²) | fit N | scene's fit N | CFD F_z N | scene's F_z N |\n"
           << "|---:|---:|---:|---:|---:|---:|---:|---:|\n";
        json rows = json::array();
        for (const HullPoint* p : straight) {
          const double q = 0.5 * st.density_kgm3 * p->u * p->u;
          md << "| " << fmt(p->u) << " | " << fmt(p->u * p->v->c->body.reference_length_m / st.kinematic_viscosity_m2ps, 3)
             << " | " << fmt(-p->F.x()) << " | " << fmt(-p->F.x() / (q * A), 3) << " | " << fmt(poly(fit_x->c, p->u)) << " | "
             << fmt(poly(st.scene_fit.x, p->u)) << " | " << fmt(p->F.z(), 3) << " | " << fmt(poly(st.scene_fit.z, p->u))
             << " |\n";
          rows.push_back({{"speed_mps", p->u},
                          {"drag_N", -p->F.x()},
                          {"fy_N", p->F.y()},
                          {"fz_N", p->F.z()},
                          {"cd", -p->F.x() / (q * A)},
                          {"fit_drag_N", poly(fit_x->c, p->u)},
                          {"scene_drag_N", poly(st.scene_fit.x, p->u)},
                          {"scene_fz_N", poly(st.scene_fit.z, p->u)},
                          {"case", p->v->c->id}});
        }
        md << "\n";
        gj["fit"] = {{"level", level},
                     {"cfd_fit_x", fit_x->c},
                     {"cfd_fit_y", fit_y->c},
                     {"cfd_fit_z", fit_z->c},
                     {"max_relative_residual_x", fit_x->max_relative_residual},
                     {"scene_fit_x", st.scene_fit.x},
                     {"scene_fit_z", st.scene_fit.z},
                     {"points", rows}};
      }

      // Incidence and sideslip derivatives at each speed, beside castor's Munk moment.
      std::map<double, std::vector<const HullPoint*>> by_speed;
      for (const HullPoint& p : pts)
        if (p.level == level) by_speed[p.u].push_back(&p);
      json derivs = json::array();
      bool header = false;
      const Vec3 r_C = st.hull_centre_B;  // the hull's centre from the moment point (the origin)
      const Vec3 Ma = st.scene_added_mass.head<3>();
      for (const auto& [u, list] : by_speed) {
        std::vector<double> a, za, ma, b, yb, nb;
        std::vector<const HullPoint*> used;
        for (const HullPoint* p : list) {
          // The moment about the hull's centre, which symmetry makes odd in the angles.
          const Vec3 Mc = p->M - r_C.cross(p->F);
          if (p->a != 0.0 && p->b == 0.0) a.push_back(p->a), za.push_back(p->F.z()), ma.push_back(Mc.y()), used.push_back(p);
          if (p->b != 0.0 && p->a == 0.0) b.push_back(p->b), yb.push_back(p->F.y()), nb.push_back(Mc.z()), used.push_back(p);
        }
        if (a.empty() && b.empty()) continue;
        if (!header) {
          md << "### Incidence and sideslip (grid level " << level << ")\n\n"
             << "Slopes at zero angle from F(θ) = k1 θ + k3 θ³ (odd in θ by the hull's symmetry; moments taken about the hull's "
                "centre, "
             << "where they are odd too), per radian. castor's Munk moment (docs/physics.md §4.6) is (M_A v) × v: pitch (A33 − "
                "A11) u w, "
             << "yaw (A11 − A22) u v, slopes (A33 − A11) V² and (A11 − A22) V² with the scene's added mass.\n\n"
             << "| u m/s | dZ/dα N/rad | dM/dα N m/rad | castor's Munk dM/dα | ratio | dY/dβ N/rad | dN/dβ N m/rad | castor's "
                "Munk dN/dβ | ratio |\n"
             << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
          header = true;
        }
        json d = {{"speed_mps", u}};
        const double munk_pitch = (Ma.z() - Ma.x()) * u * u, munk_yaw = (Ma.x() - Ma.y()) * u * u;
        // castor's law itself at a small angle, to be sure the closed form above is what it applies.
        const double da = 1e-4;
        const double munk_law_pitch =
            hydro::munkWrench_B(Ma, u * Vec3(std::cos(da), 0, std::sin(da)), Vec3::Zero()).moment_Nm.y() / da;
        const double munk_law_yaw =
            hydro::munkWrench_B(Ma, u * Vec3(std::cos(da), std::sin(da), 0), Vec3::Zero()).moment_Nm.z() / da;
        md << "| " << fmt(u) << " | ";
        if (!a.empty()) {
          const OddSlope sz = fitOddSlope(a, za), sm = fitOddSlope(a, ma);
          d["dZ_dalpha_N_per_rad"] = sz.k1;
          d["dM_dalpha_Nm_per_rad"] = sm.k1;
          d["munk_dM_dalpha_Nm_per_rad"] = munk_law_pitch;
          md << fmt(sz.k1, 3) << " | " << fmt(sm.k1, 3) << " | " << fmt(munk_law_pitch, 3) << " | "
             << fmt(sm.k1 / munk_law_pitch, 3) << " | ";
        } else {
          md << " | | | | ";
        }
        if (!b.empty()) {
          const OddSlope sy = fitOddSlope(b, yb), sn = fitOddSlope(b, nb);
          d["dY_dbeta_N_per_rad"] = sy.k1;
          d["dN_dbeta_Nm_per_rad"] = sn.k1;
          d["munk_dN_dbeta_Nm_per_rad"] = munk_law_yaw;
          md << fmt(sy.k1, 3) << " | " << fmt(sn.k1, 3) << " | " << fmt(munk_law_yaw, 3) << " | " << fmt(sn.k1 / munk_law_yaw, 3)
             << " |\n";
        } else {
          md << " | | | |\n";
        }
        (void)munk_pitch;
        (void)munk_yaw;
        for (const HullPoint* p : used) provenance_cases.push_back(p->v);
        derivs.push_back(d);
      }
      if (header) md << "\n";
      gj["derivatives"] = derivs;
    } else if (g.kind == GroupKind::plate_oscillation) {
      gj["kind"] = "plate_oscillation";
      md << "## A rectangular plate heaved normal to itself in still water (" << g.table << ")\n\n"
         << "x = A sin(2π f t) after a ramp over the first cycle; the force along the normal fitted by F0 + s sin ωt + c cos "
            "ωt over whole cycles after the ramp and one more: added mass a = s/(A ω²), damping b = −c/(A ω). KC = 2π A / a "
            "(a the shorter side) is the Keulegan–Carpenter number: potential flow is its limit KC → 0, and a sharp edge "
            "sheds vortices whose in-phase force grows with KC. castor's law is the disk of equal area, (8/3) ρ (A/π)^{3/2} "
            "(docs/physics.md §4.6).\n\n"
         << "| case | KC | cells | added kg | pressure's added kg | damping N s/m | change of added, last two cycles | castor's "
            "law kg | reference kg |\n"
         << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
      json rows = json::array();
      const CaseView* smallest = nullptr;
      for (std::size_t idx : g.cases) {
        const CaseView& v = views[idx];
        const Oscillation& o = *v.c->oscillation;
        const double width = v.c->body.extent_m.y(), length = v.c->body.extent_m.z();
        const double a = std::min(width, length), kc = 2.0 * M_PI * o.amplitude / a;
        const double law = hydro::plateAddedMass_kg(v.c->density_kgm3, width * length);
        const double reference =
            ref ? rectangularPlateAddedMass_kg(*ref, g.reference_path, width, length, v.c->density_kgm3) : NAN;
        md << "| " << v.c->id << " | " << fmt(kc, 3) << " | ";
        if (!v.hasResult() || !v.result().contains("added")) {
          md << (v.status.empty() ? "missing" : v.status) << " | | | | | " << fmt(law) << " | " << fmt(reference) << " |\n";
          continue;
        }
        const json& r = v.result();
        const OscillationFigures of = oscillationFigures(r);
        const double added = of.added, padded = of.pressure_added, damp = of.damping, change = of.change_last_cycle;
        md << v.summary.value("cells", 0) << " | " << fmt(added) << " | " << fmt(padded) << " | " << fmt(damp) << " | "
           << pct(change) << " | " << fmt(law) << " | " << fmt(reference) << " |\n";
        rows.push_back({{"case", v.c->id},
                        {"width_m", width},
                        {"length_m", length},
                        {"thickness_m", v.c->body.extent_m.x()},
                        {"amplitude_m", o.amplitude},
                        {"frequency_hz", o.frequency_hz},
                        {"keulegan_carpenter", kc},
                        {"added_kg", added},
                        {"pressure_added_kg", padded},
                        {"damping_Nspm", damp},
                        {"pressure_damping_Nspm", r["pressure_damping"]},
                        {"change_of_added_last_cycle", change},
                        {"castor_law_kg", law},
                        {"reference_kg", reference}});
        provenance_cases.push_back(&v);
        if (!smallest || o.amplitude < smallest->c->oscillation->amplitude) smallest = &v;
      }
      md << "\n";
      gj["runs"] = rows;
      if (ref && smallest) {
        const double width = smallest->c->body.extent_m.y(), length = smallest->c->body.extent_m.z();
        const double reference = rectangularPlateAddedMass_kg(*ref, g.reference_path, width, length, smallest->c->density_kgm3);
        const double cfd = smallest->result()["pressure_added"].get<double>();
        const double law = hydro::plateAddedMass_kg(smallest->c->density_kgm3, width * length);
        checks.add(g.table, smallest->c->id, "added mass normal to the plate", cfd, reference, g.tolerance,
                   sourceText(*ref, g.reference_path));
        md << "The smallest amplitude's pressure part against " << fs::path(g.reference_path).filename().string() << ": "
           << fmt(cfd) << " kg against " << fmt(reference) << " kg (" << pct(cfd / reference - 1.0) << ", tolerance "
           << pct(g.tolerance) << "); castor's law, the disk of equal area, is " << fmt(law) << " kg, "
           << pct(law / reference - 1.0) << " from the reference and " << pct(law / cfd - 1.0) << " from the CFD.\n\nReference:";
        for (const auto& src : ref->sources) md << " " << src;
        md << "\n\n";
        gj["castor_law_against_reference"] = law / reference - 1.0;
        gj["castor_law_against_cfd"] = law / cfd - 1.0;
      }
    } else if (g.kind == GroupKind::web) {
      gj["kind"] = "web";
      md << "## A web along the gait, the body held in a stream (" << g.table << ")\n\n"
         << "The web (the scene's extended area, a thin plate) carried along the gait's own kinematics relative to the body, "
            "the whole mesh moving with it, the water streaming past the body at −u x. Body axes, moments about the hip. Per "
            "whole cycle after the first: the mean thrust F_x (forward positive) and its change from the cycle before. "
            "castor's law (the foot's lift and drag and the webs' whole added mass, cfd/web_law.hpp) on the same motion at "
            "the same instants with the same, extended, web (the CFD's web does not open and close; the law's mean thrust "
            "with the web's schedule is in cfd.json, law_thrust_with_web_schedule_N), the last cycle: normalized RMS error (by "
            "the CFD's range), error of the cycle mean (by the "
            "CFD's |mean|) and of the peak.\n\n"
         << "| case | u m/s | cells | cycles | thrust per cycle N | change | component | CFD mean | law mean | NRMSE | mean "
            "error | peak error |\n"
         << "|---|---:|---:|---:|---|---:|---|---:|---:|---:|---:|---:|\n";
      json rows = json::array();
      for (std::size_t idx : g.cases) {
        const CaseView& v = views[idx];
        const TabulatedMotion& m = *v.c->tabulated;
        if (!scenes_for_law.count(m.scene_path)) scenes_for_law.emplace(m.scene_path, scene::loadScene(m.scene_path));
        const scene::Scene& law_scene = scenes_for_law.at(m.scene_path);
        md << "| " << v.c->id << " | " << fmt(v.c->speed_mps()) << " | ";
        if (!v.hasResult() || !v.result().contains("per_cycle")) {
          md << (v.status.empty() ? "missing" : v.status) << " | | | | | | | | | |\n";
          continue;
        }
        const json& r = v.result();
        std::string per;
        for (const json& pc : r["per_cycle"]) per += (per.empty() ? "" : ", ") + fmt(pc["mean_force_N"][0].get<double>(), 3);
        const double change = r.value("thrust_change_last_cycle", NAN);
        // castor's law at the last cycle's samples.
        const io::CsvTable hist = io::readCsv((fs::path(caseDir(out, v.c->id)) / "forces.csv").string());
        const std::size_t ct = hist.requireColumn("time_s");
        const std::size_t cf[4] = {hist.requireColumn("fx_N"), hist.requireColumn("fy_N"), hist.requireColumn("fz_N"),
                                   hist.requireColumn("my_Nm")};
        const double T = m.period_s, cycles = r["analysis_cycles"].get<double>();
        std::vector<double> times, cfd[4], law[4];
        double scheduled_thrust = 0.0;  // summed; the law's mean thrust with the web opening and closing
        WebFitCase fc;
        fc.role = g.role;
        fc.history.id = v.c->id;
        fc.history.scene = &law_scene;
        fc.history.foot = m.foot_index;
        fc.history.inflow_mps = v.c->speed_mps();
        fc.case_sha256 = v.summary.value("case_sha256", std::string());
        fc.cells = v.summary.value("cells", 0L);
        for (std::size_t i = 0; i < hist.numRows(); ++i) {
          const double t = hist.at(i, ct);
          if (!(t > cycles * T + 1e-9 && t <= (cycles + 1.0) * T + 1e-9)) continue;
          const WebPose pose = webPoseAt(law_scene, m.foot_index, m.start_s + t);
          const WebLawLoad l = castorWebLoad(law_scene, m.foot_index, pose, v.c->speed_mps(), WebArea::extended);
          scheduled_thrust += castorWebLoad(law_scene, m.foot_index, pose, v.c->speed_mps()).force_B_N.x();
          const double lv[4] = {l.force_B_N.x(), l.force_B_N.y(), l.force_B_N.z(), l.moment_hip_B_Nm.y()};
          times.push_back(t);
          for (int q = 0; q < 4; ++q) cfd[q].push_back(hist.at(i, cf[q])), law[q].push_back(lv[q]);
          fc.history.poses.push_back(pose);
          fc.history.times_s.push_back(t);
          fc.history.cfd.push_back({hist.at(i, cf[0]), hist.at(i, cf[1]), hist.at(i, cf[2]), hist.at(i, cf[3])});
          fc.scene_law.push_back({lv[0], lv[1], lv[2], lv[3]});
        }
        if (!fc.history.poses.empty()) {
          fc.scene_law_thrust_schedule_N = scheduled_thrust / static_cast<double>(fc.history.poses.size());
          web_fit_cases.push_back(std::move(fc));
        }
        // Both histories of the last cycle, for the figure (tools/plot_cfd.py's cfd_web.png).
        {
          io::CsvWriter w((fs::path(stage.stagingDir()) / ("web_" + v.c->id + ".csv")).string(),
                          {"time_s", "cfd_fx_N", "cfd_fy_N", "cfd_fz_N", "cfd_my_hip_Nm", "law_fx_N", "law_fy_N", "law_fz_N",
                           "law_my_hip_Nm"},
                          "the web's force histories, CFD and castor's law");
          for (std::size_t i = 0; i < cfd[0].size(); ++i)
            w.row({times[i], cfd[0][i], cfd[1][i], cfd[2][i], cfd[3][i], law[0][i], law[1][i], law[2][i], law[3][i]});
          w.close();
        }
        const char* names[4] = {"thrust F_x N", "lateral F_y N", "vertical F_z N", "hip moment M_y N m"};
        json comps = json::array();
        bool first = true;
        for (int q = 0; q < 4; ++q) {
          if (cfd[q].size() < 2) break;
          ComponentComparison cc;
          try {
            cc = compareComponent(cfd[q], law[q]);
          } catch (const std::invalid_argument&) {
            continue;
          }
          if (first)
            md << v.summary.value("cells", 0) << " | " << fmt(cycles) << " | " << per << " | " << pct(change) << " | ";
          else
            md << "| | | | | | | ";
          first = false;
          md << names[q] << " | " << fmt(cc.mean_cfd, 3) << " | " << fmt(cc.mean_law, 3) << " | " << fmt(cc.nrmse, 3) << " | "
             << pct(cc.mean_error) << " | " << pct(cc.peak_error) << " |\n";
          comps.push_back({{"component", names[q]},
                           {"cfd_mean", cc.mean_cfd},
                           {"law_mean", cc.mean_law},
                           {"cfd_peak", cc.peak_cfd},
                           {"law_peak", cc.peak_law},
                           {"nrmse", cc.nrmse},
                           {"mean_error", cc.mean_error},
                           {"peak_error", cc.peak_error}});
        }
        if (first)
          md << v.summary.value("cells", 0) << " | " << fmt(cycles) << " | " << per << " | " << pct(change) << " | | | | | | |\n";
        if (!times.empty()) scheduled_thrust /= static_cast<double>(times.size());
        rows.push_back({{"case", v.c->id},
                        {"speed_mps", v.c->speed_mps()},
                        {"foot", m.foot},
                        {"law_thrust_with_web_schedule_N", scheduled_thrust},
                        {"thrust_N", r["thrust_N"]},
                        {"thrust_change_last_cycle", change},
                        {"per_cycle", r["per_cycle"]},
                        {"against_castor_law", comps}});
        provenance_cases.push_back(&v);
      }
      md << "\n";
      gj["runs"] = rows;
    } else {  // hull_oscillation
      gj["kind"] = "hull_oscillation";
      md << "## The hull oscillated (" << g.table << ")\n\n"
         << "q = A sin(2π f t) after a ramp over the first cycle, about the centre of mass; the force or moment along the "
            "oscillated "
         << "axis fitted by F0 + s sin ωt + c cos ωt over whole cycles after the ramp and one more: added mass a = s/(A ω²), "
            "damping "
         << "b = −c/(A ω) (its pressure part alone beside the total; potential flow has only the pressure's).\n\n"
         << "| case | dof | A | f Hz | u m/s | cells | added | pressure's added | damping | change of added, last two cycles | "
            "y+ max |\n"
         << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
      std::map<std::pair<int, double>, std::pair<std::vector<double>, std::vector<double>>> damping_runs;  // (dof, u) -> (A w, b)
      std::map<int, std::pair<double, const CaseView*>>
          smallest;  // still water: dof -> (amplitude, case) nearest 1 Hz, smallest amplitude
      json rows = json::array();
      for (std::size_t idx : g.cases) {
        const CaseView& v = views[idx];
        const Oscillation& o = *v.c->oscillation;
        const bool rot = o.dof >= 3;
        md << "| " << v.c->id << " | " << dofName(o.dof) << " | " << fmt(rot ? o.amplitude / kDeg : o.amplitude * 1000.0)
           << (rot ? "°" : " mm") << " | " << fmt(o.frequency_hz) << " | " << fmt(v.c->speed_mps()) << " | ";
        if (!v.hasResult() || !v.result().contains("added")) {
          md << (v.status.empty() ? "missing" : v.status) << " | | | | | |\n";
          continue;
        }
        const json& r = v.result();
        const OscillationFigures of = oscillationFigures(r);
        const double added = of.added, padded = of.pressure_added, damp = of.damping, change = of.change_last_cycle;
        md << v.summary.value("cells", 0) << " | " << fmt(added) << " | " << fmt(padded) << " | " << fmt(damp) << " | "
           << pct(change) << " | " << (v.summary.contains("y_plus") ? fmt(v.summary["y_plus"]["max"].get<double>(), 3) : "")
           << " |\n";
        const double w = 2.0 * M_PI * o.frequency_hz;
        damping_runs[{o.dof, v.c->speed_mps()}].first.push_back(o.amplitude * w);
        damping_runs[{o.dof, v.c->speed_mps()}].second.push_back(damp);
        if (v.c->speed_mps() == 0.0) {
          auto it = smallest.find(o.dof);
          const auto key = [&](const CaseView* cv) {
            return std::make_pair(cv->c->oscillation->amplitude, std::abs(cv->c->oscillation->frequency_hz - 1.0));
          };
          if (it == smallest.end() || key(&v) < key(it->second.second)) smallest[o.dof] = {o.amplitude, &v};
        }
        rows.push_back({{"case", v.c->id},
                        {"dof", dofName(o.dof)},
                        {"amplitude", o.amplitude},
                        {"frequency_hz", o.frequency_hz},
                        {"speed_mps", v.c->speed_mps()},
                        {"added", added},
                        {"pressure_added", padded},
                        {"damping", damp},
                        {"pressure_damping", r["pressure_damping"]},
                        {"change_of_added_last_cycle", change}});
        provenance_cases.push_back(&v);
      }
      md << "\n";
      gj["runs"] = rows;
      // Linear and quadratic damping per dof and speed, over the amplitudes (and frequencies).
      json split = json::array();
      md << "| dof | u m/s | runs | linear damping | quadratic damping | RMS residual of b_eq | scene's linear | scene's "
            "quadratic |\n"
         << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
      for (const auto& [key, runs] : damping_runs) {
        const auto& [dof, u] = key;
        const LinearQuadraticDamping d = splitDamping(runs.first, runs.second);
        md << "| " << dofName(dof) << " | " << fmt(u) << " | " << runs.first.size() << " | " << fmt(d.linear) << " | "
           << fmt(d.quadratic) << " | " << fmt(d.rms_residual, 2) << " | " << fmt(st.scene_damping.linear[dof]) << " | "
           << fmt(st.scene_damping.quadratic[dof]) << " |\n";
        split.push_back({{"dof", dofName(dof)},
                         {"speed_mps", u},
                         {"runs", runs.first.size()},
                         {"linear", d.linear},
                         {"quadratic", d.quadratic},
                         {"rms_residual", d.rms_residual}});
        if (u == 0.0) measured_damping[dof] = d;
      }
      md << "\n";
      gj["damping"] = split;
      for (const auto& [dof, sm] : smallest) {
        measured_added[dof] = sm.second->result()["added"].get<double>();
        measured_added_case[dof] = sm.second;
      }
      if (ref) {
        const int cd = column(*ref, g.reference_path, "dof"), ca = column(*ref, g.reference_path, "added");
        md << "Against " << fs::path(g.reference_path).filename().string()
           << " (the pressure's in-phase part of the smallest still-water "
           << "oscillation nearest 1 Hz):\n\n| dof | case | CFD (pressure) | reference | error | tolerance "
              "|\n|---|---|---:|---:|---:|---:|\n";
        for (const auto& [dof, sm] : smallest) {
          double reference = NAN;
          for (std::size_t i = 0; i < ref->rows.size(); ++i)
            if (ref->rows[i][static_cast<std::size_t>(cd)] == dofName(dof)) reference = cellNumber(*ref, g.reference_path, i, ca);
          if (!std::isfinite(reference)) continue;
          const double cfd = sm.second->result()["pressure_added"].get<double>();
          checks.add(g.table, sm.second->c->id, std::string("added ") + (dof < 3 ? "mass" : "inertia") + " in " + dofName(dof),
                     cfd, reference, g.tolerance, sourceText(*ref, g.reference_path));
          md << "| " << dofName(dof) << " | " << sm.second->c->id << " | " << fmt(cfd) << " | " << fmt(reference) << " | "
             << pct(cfd / reference - 1.0) << " | " << pct(g.tolerance) << " |\n";
        }
        md << "\nReference:";
        for (const auto& s : ref->sources) md << " " << s;
        md << "\n\n";
      }
    }
    groups.push_back(gj);
  }

  // Checks in one list.
  outcome.checks = checks.list.size();
  json web_fit;
  if (!web_fit_cases.empty()) {
    const app::Provenance prov = app::provenance();
    std::vector<std::string> lines = {"castor " + prov.castor_version + " (" + prov.git_commit + "), OpenFOAM " + build,
                                      "study " + st.path};
    for (const WebFitCase& c : web_fit_cases)
      lines.push_back(std::string(c.role == WebRole::fit ? "fitted to " : "held out ") + c.history.id + ": " +
                      std::to_string(c.cells) + " cells, case SHA-256 " + c.case_sha256);
    web_fit = writeWebFitSection(web_fit_cases, md, stage.stagingDir(), lines);
  }
  outcome.checks_failed = checks.failed;
  if (!checks.list.empty()) {
    md << "## Checks\n\n| group | case | quantity | CFD | reference | error | tolerance | pass | source "
          "|\n|---|---|---|---:|---:|---:|---:|---|---|\n";
    for (const json& c : checks.list)
      md << "| " << c["group"].get<std::string>() << " | " << c["case"].get<std::string>() << " | "
         << c["quantity"].get<std::string>() << " | " << fmt(c["cfd"].is_number() ? c["cfd"].get<double>() : NAN) << " | "
         << fmt(c["reference"].get<double>()) << " | "
         << pct(c["relative_error"].is_number() ? c["relative_error"].get<double>() : NAN) << " | "
         << pct(c["tolerance"].get<double>()) << " | " << (c["pass"].get<bool>() ? "yes" : "**no**") << " | "
         << c["source"].get<std::string>() << " |\n";
    md << "\n" << checks.list.size() - checks.failed << " of " << checks.list.size() << " checks pass.\n";
  }

  // The coefficients file.
  if (fit_x) {
    Vec6 lin = st.scene_damping.linear, quad = st.scene_damping.quadratic, added = st.scene_added_mass;
    json sources = {{"cfd_fit", "cfd"}};
    json lin_src = json::array(), quad_src = json::array(), added_src = json::array();
    for (int i = 0; i < 6; ++i) {
      const bool d = measured_damping.count(i) && i != 0;  // surge's drag is the fit's
      if (d) lin[i] = measured_damping[i].linear, quad[i] = measured_damping[i].quadratic;
      if (i == 0) lin[i] = 0.0, quad[i] = 0.0;
      lin_src.push_back(i == 0 ? "the fit carries surge" : d ? "cfd" : "scene");
      quad_src.push_back(i == 0 ? "the fit carries surge" : d ? "cfd" : "scene");
      const bool a = measured_added.count(i) > 0;
      if (a) added[i] = measured_added[i];
      added_src.push_back(a ? "cfd: " + measured_added_case[i]->c->id : "scene");
    }
    std::set<std::string> seen;
    std::ostringstream t;
    t.precision(6);
    auto arr = [](const auto& v, int n) {
      std::ostringstream s;
      s.precision(6);
      s << "[";
      for (int i = 0; i < n; ++i) s << (i ? ", " : "") << (std::abs(v[i]) < 1e-300 ? 0.0 : v[i]);
      return s.str() + "]";
    };
    // The hull is symmetric side to side and top to bottom about its centre (docs/cfd.md §3), so
    // straight ahead its side force and lift are zero: what the CFD finds there is its wake's
    // asymmetry (shedding that steady RANS does not settle), which a scene must not take as a
    // force. The report's F_y and F_z fits say how large it is.
    const std::array<double, 3> cx = fit_x->c, cy = {0.0, 0.0, 0.0}, cz = {0.0, 0.0, 0.0};
    std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    const app::Provenance prov = app::provenance();
    t << "# The hull's [body] coefficients, written by castor cfd from " << st.path << " (grid level " << fit_level << ").\n"
      << "# A scene takes them with [body] coefficients = \"<this file>\"; a key the scene sets itself wins.\n"
      << "# cfd_fit_*: P(|u|) = c0 + c1 |u| + c2 u^2 (docs/physics.md 4.2), fitted through zero to the CFD's force at zero\n"
      << "# incidence and sideslip, u = " << fmt(views[0].c->speed_mps()) << "... " << fmt(fit_max_speed)
      << " m/s. damping_* and added_mass per axis\n"
      << "# [surge sway heave roll pitch yaw]: measured where [provenance] says \"cfd\", the scene's own values elsewhere.\n"
      << "[body]\n"
      << "cfd_fit_x = " << arr(cx, 3) << "\n"
      << "# cfd_fit_y and cfd_fit_z are zero by the hull's symmetry; the CFD's F_y and F_z straight ahead (cfd.md) are\n"
      << "# its wake's asymmetry, fitted there as F_y = " << arr(fit_y->c, 3) << ", F_z = " << arr(fit_z->c, 3) << ".\n"
      << "cfd_fit_y = " << arr(cy, 3) << "\n"
      << "cfd_fit_z = " << arr(cz, 3) << "\n"
      << "cfd_max_speed = " << fit_max_speed << "\n"
      << "damping_linear = " << arr(lin, 6) << "\n"
      << "damping_quadratic = " << arr(quad, 6) << "\n"
      << "added_mass = " << arr(added, 6) << "\n\n"
      << "[provenance]\n"
      << "written = \"" << stamp << "\"\n"
      << "castor = \"" << prov.castor_version << " (" << prov.git_commit << ")\"\n"
      << "openfoam = \"" << build << "\"\n"
      << "study = \"" << st.path << "\"\n"
      << "scene = \"" << st.scene_path << "\"\n"
      << "hull_mesh = \"" << st.hull_mesh << "\"\n"
      << "hull_mesh_sha256 = \"" << st.hull_mesh_sha256 << "\"\n"
      << "density = " << st.density_kgm3 << "\n"
      << "kinematic_viscosity = " << st.kinematic_viscosity_m2ps << "\n";
    auto strs = [](const json& a) {
      std::string s = "[";
      for (std::size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + std::string("\"") + a[i].get<std::string>() + "\"";
      return s + "]";
    };
    t << "damping_linear_source = " << strs(lin_src) << "\n"
      << "damping_quadratic_source = " << strs(quad_src) << "\n"
      << "added_mass_source = " << strs(added_src) << "\n";
    for (const CaseView* v : provenance_cases) {
      if (!seen.insert(v->c->id).second || v->c->body.kind != BodyKind::hull) continue;
      t << "\n[[provenance.case]]\nid = \"" << v->c->id << "\"\ncase_sha256 = \""
        << v->summary.value("case_sha256", std::string()) << "\"\n"
        << "cells = " << v->summary.value("cells", 0L) << "\niterations = " << v->summary.value("iterations", 0L)
        << "\nwall_s = " << v->summary.value("wall_s", 0.0) << "\n";
    }
    outcome.coefficients_path = (fs::path(out) / "hull_coefficients.toml").string();
    io::writeFileAtomically((fs::path(stage.stagingDir()) / "hull_coefficients.toml").string(), t.str(),
                            "the hull's coefficients");
    coefficients = {{"file", "hull_coefficients.toml"}, {"damping_linear", vec(lin.head<3>())}, {"level", fit_level}};
    coefficients["damping_linear"] = std::vector<double>(lin.data(), lin.data() + 6);
    coefficients["damping_quadratic"] = std::vector<double>(quad.data(), quad.data() + 6);
    coefficients["added_mass"] = std::vector<double>(added.data(), added.data() + 6);
    coefficients["cfd_fit_x"] = cx;
    coefficients["cfd_fit_y"] = cy;
    coefficients["cfd_fit_z"] = cz;
    md << "## Coefficients for the scene\n\n`hull_coefficients.toml`: cfd_fit_x = " << arr(cx, 3)
       << ", cfd_fit_y = cfd_fit_z = [0, 0, 0] (zero by the hull's symmetry; the fits above are the wake's asymmetry)"
       << ", damping_linear = " << arr(lin, 6) << " (" << strs(lin_src) << "), damping_quadratic = " << arr(quad, 6)
       << ", added_mass = " << arr(added, 6) << " (" << strs(added_src) << ").\n";
  }

  json report = {{"castor", "cfd study"},
                 {"study", st.path},
                 {"scene", st.scene_path},
                 {"density_kgm3", st.density_kgm3},
                 {"kinematic_viscosity_m2ps", st.kinematic_viscosity_m2ps},
                 {"kinematic_viscosity_defaulted", st.viscosity_defaulted},
                 {"openfoam_build", build},
                 {"hull_mesh", st.hull_mesh},
                 {"hull_mesh_sha256", st.hull_mesh_sha256},
                 {"hull_centre_B_m", vec(st.hull_centre_B)},
                 {"counts",
                  {{"cases", st.cases.size()},
                   {"completed", outcome.completed},
                   {"diverged", outcome.diverged},
                   {"failed", outcome.failed},
                   {"missing", outcome.missing}}},
                 {"wall_s_summed", wall_s},
                 {"cpu_s_summed", cpu_s},
                 {"cases", cases},
                 {"groups", groups},
                 {"checks", checks.list},
                 {"checks_passed", checks.failed == 0}};
  if (!coefficients.is_null()) report["coefficients"] = coefficients;
  if (!web_fit.is_null()) report["web_fit"] = web_fit;
  io::writeFileAtomically((fs::path(stage.stagingDir()) / "cfd.json").string(), report.dump(1) + "\n", "the study's report");
  outcome.figures_error = makeFigures(stage.stagingDir(), (fs::path(out) / "runs").string());
  if (!outcome.figures_error.empty()) md << "\nNo figures: " << outcome.figures_error << ".\n";
  io::writeFileAtomically((fs::path(stage.stagingDir()) / "cfd.md").string(), md.str(), "the study's report");
  stage.writeSummary(json({{"castor", "cfd study report"}, {"study", st.path}, {"status", "completed"}}).dump());
  stage.publish();
  outcome.markdown_path = (fs::path(out) / "cfd.md").string();
  outcome.json_path = (fs::path(out) / "cfd.json").string();
  return outcome;
}

}  // namespace castor::cfd
