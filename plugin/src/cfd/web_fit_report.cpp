#include "web_fit_report.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "castor/cfd/history_comparison.hpp"
#include "castor/cfd/web_law.hpp"
#include "castor/core/number_text.hpp"
#include "castor/hydro/foot_coefficients.hpp"
#include "castor/io/csv_writer.hpp"

namespace castor::cfd {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kSagittal[3] = {0, 2, 3};
const char* const kNames[4] = {"F_x", "F_y", "F_z", "M_y"};

std::string fmt(double v, int digits = 4) { return std::isfinite(v) ? numberText(v, digits) : "–"; }
std::string pct(double v) { return std::isfinite(v) ? numberText(100.0 * v, 3) + " %" : "–"; }

std::vector<double> column(const std::vector<WebComponents>& v, int q) {
  std::vector<double> out;
  for (const auto& c : v) out.push_back(c[q]);
  return out;
}

struct Errors {
  ComponentComparison c[4];
  double mean_nrmse = NAN;  // over F_x, F_z, M_y
};

Errors compare(const WebHistory& h, const std::vector<WebComponents>& law) {
  Errors e;
  double sum = 0.0;
  for (int q = 0; q < 4; ++q) {
    try {
      e.c[q] = compareComponent(column(h.cfd, q), column(law, q));
    } catch (const std::invalid_argument&) {
      e.c[q].nrmse = NAN;
    }
  }
  for (int q : kSagittal) sum += e.c[q].nrmse;
  e.mean_nrmse = sum / 3.0;
  return e;
}

json errorsJson(const Errors& e) {
  json out = json::object();
  for (int q = 0; q < 4; ++q)
    out[kNames[q]] = {{"nrmse", e.c[q].nrmse},
                      {"mean_error", e.c[q].mean_error},
                      {"peak_error", e.c[q].peak_error},
                      {"cfd_mean", e.c[q].mean_cfd},
                      {"law_mean", e.c[q].mean_law}};
  out["mean_sagittal_nrmse"] = e.mean_nrmse;
  return out;
}

}  // namespace

const std::vector<double>& webFitNodes() {
  static const std::vector<double> kNodes = {15.0, 30.0, 45.0, 60.0, 75.0, 90.0};
  return kNodes;
}

json writeWebFitSection(const std::vector<WebFitCase>& cases, std::ostream& md, const std::string& staging_dir,
                        const std::vector<std::string>& provenance_lines) {
  std::vector<WebHistory> fit_on;
  for (const WebFitCase& c : cases)
    if (c.role == WebRole::fit) fit_on.push_back(c.history);
  if (fit_on.empty()) return nullptr;
  const scene::Scene& sc = *fit_on.front().scene;
  const hydro::CoefficientLaw& scene_law = sc.feet[fit_on.front().foot].coefficients;
  auto sceneCn = [&scene_law](double alpha_deg) {
    const hydro::FootCoefficients c = hydro::evaluate(scene_law, alpha_deg * M_PI / 180.0);
    return std::hypot(c.drag, c.lift);
  };
  WebFitPrior prior;
  for (double a : webFitNodes()) prior.cn.push_back(sceneCn(a));
  md << "## castor's foot law fitted to the web's CFD\n\n"
     << "C_N(α) piecewise linear on nodes every 15° (C_N(0) = 0; drag C_N sin α, lift C_N cos α, the scene's table's "
        "shape) and the factor c_a on the disk's added mass (whole law), fitted by linear least squares to the fit "
        "cases' F_x, F_z and M_y, each over its CFD range (cfd/web_fit.hpp), every parameter held to the scene's law "
        "with "
     << pct(prior.strength)
     << " of the best-determined one's weight: a node with a far smaller share of the "
        "fit's weight than that stays at the scene's value, since the data do not determine it. The held-out cases are "
        "then predicted with it, not refitted.\n\n";
  WebFit fit;
  try {
    fit = fitWebLaw(fit_on, webFitNodes(), &prior);
  } catch (const std::invalid_argument& e) {
    md << "No fit: " << e.what() << ".\n\n";
    return json({{"error", e.what()}});
  }
  md << "| α deg | C_N fitted | standard error | scene's C_N | share of the fit's weight |\n|---:|---:|---:|---:|---:|\n";
  json nodes = json::array();
  for (std::size_t k = 0; k < fit.cn.size(); ++k) {
    const double scene_cn = sceneCn(fit.node_alpha_deg[k]);
    md << "| " << fmt(fit.node_alpha_deg[k]) << " | " << fmt(fit.cn[k]) << " | " << fmt(fit.cn_stderr[k], 2) << " | "
       << fmt(scene_cn) << " | " << pct(fit.node_weight[k]) << " |\n";
    nodes.push_back({{"alpha_deg", fit.node_alpha_deg[k]},
                     {"cn", fit.cn[k]},
                     {"cn_stderr", fit.cn_stderr[k]},
                     {"scene_cn", scene_cn},
                     {"weight", fit.node_weight[k]}});
  }
  md << "\nAdded-mass factor c_a = " << fmt(fit.added_mass_factor) << " ± " << fmt(fit.added_mass_factor_stderr, 2)
     << " (the scene's law: 1); " << fit.equations << " equations, RMS normalized residual " << fmt(fit.rms_residual, 3)
     << ".\n\n"
     << "| case | role | law | NRMSE F_x | F_y | F_z | M_y | mean of F_x, F_z, M_y | thrust mean error | peak error F_x | "
        "F_z | M_y |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  json rows = json::array();
  double held_scene = 0.0, held_fit = 0.0, fit_scene = 0.0, fit_fit = 0.0;
  int n_held = 0, n_fit = 0;
  for (const WebFitCase& c : cases) {
    const std::vector<WebComponents> fitted = fittedLoads(fit, c.history);
    const Errors es = compare(c.history, c.scene_law);
    const Errors ef = compare(c.history, fitted);
    {  // The fitted law's history beside web_<case>.csv's, for tools/plot_cfd.py.
      io::CsvWriter w((fs::path(staging_dir) / ("web_fitted_" + c.history.id + ".csv")).string(),
                      {"time_s", "fitted_fx_N", "fitted_fy_N", "fitted_fz_N", "fitted_my_hip_Nm"}, "the fitted law's history");
      for (std::size_t i = 0; i < fitted.size(); ++i)
        w.row({c.history.times_s.empty() ? c.history.poses[i].t_s : c.history.times_s[i], fitted[i][0], fitted[i][1],
               fitted[i][2], fitted[i][3]});
      w.close();
    }
    const char* role = c.role == WebRole::fit ? "fit" : "held out";
    for (int which = 0; which < 2; ++which) {
      const Errors& e = which ? ef : es;
      md << "| " << (which ? "" : c.history.id) << " | " << (which ? "" : role) << " | " << (which ? "fitted" : "scene's")
         << " | " << fmt(e.c[0].nrmse, 3) << " | " << fmt(e.c[1].nrmse, 3) << " | " << fmt(e.c[2].nrmse, 3) << " | "
         << fmt(e.c[3].nrmse, 3) << " | " << fmt(e.mean_nrmse, 3) << " | " << pct(e.c[0].mean_error) << " | "
         << pct(e.c[0].peak_error) << " | " << pct(e.c[2].peak_error) << " | " << pct(e.c[3].peak_error) << " |\n";
    }
    (c.role == WebRole::fit ? fit_scene : held_scene) += es.mean_nrmse;
    (c.role == WebRole::fit ? fit_fit : held_fit) += ef.mean_nrmse;
    (c.role == WebRole::fit ? n_fit : n_held) += 1;
    rows.push_back({{"case", c.history.id},
                    {"role", c.role == WebRole::fit ? "fit" : "hold_out"},
                    {"inflow_mps", c.history.inflow_mps},
                    {"scene_law", errorsJson(es)},
                    {"fitted_law", errorsJson(ef)}});
  }
  json out = {{"nodes", nodes},
              {"added_mass_factor", fit.added_mass_factor},
              {"added_mass_factor_stderr", fit.added_mass_factor_stderr},
              {"equations", fit.equations},
              {"rms_residual", fit.rms_residual},
              {"cases", rows},
              {"table", "web_cfd.csv"}};
  std::ostringstream verdict;
  verdict << "Mean sagittal NRMSE over the fit cases: scene's law " << fmt(fit_scene / n_fit, 3) << ", fitted "
          << fmt(fit_fit / n_fit, 3) << ".";
  if (n_held > 0) {
    held_scene /= n_held, held_fit /= n_held;
    verdict << " Over the " << n_held << " held-out cases: scene's law " << fmt(held_scene, 3) << ", fitted " << fmt(held_fit, 3)
            << " (" << (held_fit < held_scene ? "the fitted law is better" : "the fitted law is not better") << ").";
    out["held_out_mean_nrmse"] = {{"scene_law", held_scene}, {"fitted_law", held_fit}};
    out["fitted_law_lowers_held_out_error"] = held_fit < held_scene;
  } else {
    verdict << " No held-out case has a result yet: the fitted law is unchecked.";
  }
  out["fit_mean_nrmse"] = {{"scene_law", fit_scene / n_fit}, {"fitted_law", fit_fit / n_fit}};
  md << "\n" << verdict.str() << "\n\n";

  // The thrust the CFD's rigid web cannot show: both laws with the web opening and closing.
  md << "Mean thrust over the last cycle, N: the CFD's rigid, extended web beside both laws on it, and both laws with "
        "the web opening and closing on the gait's schedule (not in the CFD: the size of what it leaves out).\n\n"
     << "| case | CFD, extended | scene's law, extended | fitted, extended | scene's law, schedule | fitted, schedule "
        "|\n|---|---:|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const WebFitCase& c = cases[i];
    const WebHistory& h = c.history;
    double cfd = 0.0, scene_ext = 0.0, fitted_ext = 0.0, scene_sched = 0.0;
    const std::vector<WebComponents> fitted = fittedLoads(fit, h);
    for (std::size_t k = 0; k < h.poses.size(); ++k) {
      cfd += h.cfd[k][0];
      scene_ext += c.scene_law[k][0];
      fitted_ext += fitted[k][0];
      scene_sched += castorWebLoad(*h.scene, h.foot, h.poses[k], h.inflow_mps).force_B_N.x();
    }
    const double n = static_cast<double>(h.poses.size());
    const double fitted_sched = fittedThrustWithSchedule(fit, h);
    md << "| " << h.id << " | " << fmt(cfd / n, 3) << " | " << fmt(scene_ext / n, 3) << " | " << fmt(fitted_ext / n, 3) << " | "
       << fmt(scene_sched / n, 3) << " | " << fmt(fitted_sched, 3) << " |\n";
    out["cases"][i]["thrust_N"] = {{"cfd_extended", cfd / n},
                                   {"scene_law_extended", scene_ext / n},
                                   {"fitted_law_extended", fitted_ext / n},
                                   {"scene_law_schedule", scene_sched / n},
                                   {"fitted_law_schedule", fitted_sched}};
  }
  md << "\n";

  // The table, a scene's [feet.<link>] coefficients = { model = "table", file = ... } reads; c_a
  // has no scene key, so the header carries it.
  const std::string path = (fs::path(staging_dir) / "web_cfd.csv").string();
  std::ostringstream head;
  head << "# Webbed-foot coefficients fitted to castor cfd's web cases (docs/cfd.md section 6): C_N(alpha) piecewise\n"
       << "# linear on nodes every 15 deg, C_D = C_N sin a, C_L = C_N cos a, with the web's added mass c_a = "
       << fmt(fit.added_mass_factor) << " (+- " << fmt(fit.added_mass_factor_stderr, 2) << ") times the disk's beside it.\n"
       << "# " << verdict.str() << "\n";
  for (const std::string& l : provenance_lines) head << "# " << l << "\n";
  head << "alpha_deg,cd,cl\n";
  const hydro::CoefficientTable t = fittedTable(fit, 1.0);
  for (std::size_t i = 0; i < t.alpha_rad.size(); ++i) {
    char line[96];
    std::snprintf(line, sizeof line, "%.0f,%.8f,%.8f\n", t.alpha_rad[i] * 180.0 / M_PI, t.drag[i], t.lift[i]);
    head << line;
  }
  io::writeFileAtomically(path, head.str(), "the fitted web coefficients");
  return out;
}

}  // namespace castor::cfd
