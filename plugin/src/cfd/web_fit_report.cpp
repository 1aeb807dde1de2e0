#include "web_fit_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "castor/cfd/history_comparison.hpp"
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
     << "Two laws fitted by linear least squares to the fit cases' F_x, F_z and M_y (each over its CFD range) and their "
        "cycle-mean thrust (cfd/web_fit.hpp): **N**, the scene's form, C_N(α) piecewise linear on nodes every 15° "
        "(C_N(0) = 0; drag C_N sin α, lift C_N cos α) and the factor c_a on the disk's added mass (whole law); **N+T**, "
        "the same and a tangential force C_T cos²α along the web's in-plane flow. Every parameter is held to the scene's "
        "law with "
     << pct(prior.strength)
     << " of the best-determined one's weight, so a node with a far smaller share of the fit's weight than that stays "
        "at the scene's value: the data do not determine it. The held-out cases are predicted with each law, not "
        "refitted, and the law with the lower held-out error is the one written to web_cfd.csv.\n\n";
  WebFit fits[2];
  const char* const names[2] = {"N", "N+T"};
  try {
    fits[0] = fitWebLaw(fit_on, webFitNodes(), &prior, false);
    fits[1] = fitWebLaw(fit_on, webFitNodes(), &prior, true);
  } catch (const std::invalid_argument& e) {
    md << "No fit: " << e.what() << ".\n\n";
    return json({{"error", e.what()}});
  }
  md << "| α deg | C_N, N | C_N, N+T | scene's C_N | share of the fit's weight |\n|---:|---:|---:|---:|---:|\n";
  json laws = json::array();
  for (int v = 0; v < 2; ++v) {
    const WebFit& f = fits[v];
    json nodes = json::array();
    for (std::size_t k = 0; k < f.cn.size(); ++k)
      nodes.push_back({{"alpha_deg", f.node_alpha_deg[k]},
                       {"cn", f.cn[k]},
                       {"cn_stderr", f.cn_stderr[k]},
                       {"scene_cn", sceneCn(f.node_alpha_deg[k])},
                       {"weight", f.node_weight[k]}});
    laws.push_back({{"law", names[v]},
                    {"nodes", nodes},
                    {"tangential", f.tangential},
                    {"tangential_stderr", f.tangential_stderr},
                    {"added_mass_factor", f.added_mass_factor},
                    {"added_mass_factor_stderr", f.added_mass_factor_stderr},
                    {"equations", f.equations},
                    {"rms_residual", f.rms_residual}});
  }
  for (std::size_t k = 0; k < fits[0].cn.size(); ++k)
    md << "| " << fmt(fits[0].node_alpha_deg[k]) << " | " << fmt(fits[0].cn[k]) << " ± " << fmt(fits[0].cn_stderr[k], 2) << " | "
       << fmt(fits[1].cn[k]) << " ± " << fmt(fits[1].cn_stderr[k], 2) << " | " << fmt(sceneCn(fits[0].node_alpha_deg[k])) << " | "
       << pct(fits[1].node_weight[k]) << " |\n";
  md << "\nN: c_a = " << fmt(fits[0].added_mass_factor) << " ± " << fmt(fits[0].added_mass_factor_stderr, 2)
     << ", RMS normalized residual " << fmt(fits[0].rms_residual, 3) << ". N+T: C_T = " << fmt(fits[1].tangential) << " ± "
     << fmt(fits[1].tangential_stderr, 2) << ", c_a = " << fmt(fits[1].added_mass_factor) << " ± "
     << fmt(fits[1].added_mass_factor_stderr, 2) << ", RMS normalized residual " << fmt(fits[1].rms_residual, 3)
     << ". The scene's law: C_T = 0, c_a = 1. " << fits[0].equations << " equations.\n\n"
     << "| case | role | law | NRMSE F_x | F_y | F_z | M_y | mean of F_x, F_z, M_y | thrust mean error | peak error F_x | "
        "F_z | M_y |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  json rows = json::array();
  double fit_err[3] = {0, 0, 0}, held_err[3] = {0, 0, 0};  // scene's, N, N+T
  int n_held = 0, n_fit = 0;
  std::vector<std::vector<WebComponents>> fitted_loads[2];
  for (const WebFitCase& c : cases) {
    Errors e[3];
    e[0] = compare(c.history, c.scene_law);
    for (int v = 0; v < 2; ++v) {
      fitted_loads[v].push_back(fittedLoads(fits[v], c.history));
      e[v + 1] = compare(c.history, fitted_loads[v].back());
    }
    const char* role = c.role == WebRole::fit ? "fit" : "held out";
    const char* law_names[3] = {"scene's", "N", "N+T"};
    for (int w = 0; w < 3; ++w) {
      md << "| " << (w ? "" : c.history.id) << " | " << (w ? "" : role) << " | " << law_names[w] << " | "
         << fmt(e[w].c[0].nrmse, 3) << " | " << fmt(e[w].c[1].nrmse, 3) << " | " << fmt(e[w].c[2].nrmse, 3) << " | "
         << fmt(e[w].c[3].nrmse, 3) << " | " << fmt(e[w].mean_nrmse, 3) << " | " << pct(e[w].c[0].mean_error) << " | "
         << pct(e[w].c[0].peak_error) << " | " << pct(e[w].c[2].peak_error) << " | " << pct(e[w].c[3].peak_error) << " |\n";
      (c.role == WebRole::fit ? fit_err : held_err)[w] += e[w].mean_nrmse;
    }
    (c.role == WebRole::fit ? n_fit : n_held) += 1;
    rows.push_back({{"case", c.history.id},
                    {"role", c.role == WebRole::fit ? "fit" : "hold_out"},
                    {"inflow_mps", c.history.inflow_mps},
                    {"scene_law", errorsJson(e[0])},
                    {"fitted_N", errorsJson(e[1])},
                    {"fitted_N+T", errorsJson(e[2])}});
  }
  // The law written: of those a scene can take (a table's C_D may not be negative: a negative C_T
  // makes it so at small angles, a thrust from a plate held edgewise), the lower held-out error;
  // without held-out cases, the one of fewer parameters.
  bool admissible[2];
  for (int v = 0; v < 2; ++v) {
    const hydro::CoefficientTable t = fittedTable(fits[v], 1.0);
    admissible[v] = std::all_of(t.drag.begin(), t.drag.end(), [](double cd) { return cd >= 0.0; });
  }
  int chosen = 0;
  std::ostringstream verdict;
  verdict << "Mean sagittal NRMSE over the fit cases: scene's law " << fmt(fit_err[0] / n_fit, 3) << ", N "
          << fmt(fit_err[1] / n_fit, 3) << ", N+T " << fmt(fit_err[2] / n_fit, 3) << ".";
  json out = {{"laws", laws}, {"cases", rows}, {"table", "web_cfd.csv"}};
  out["fit_mean_nrmse"] = {{"scene_law", fit_err[0] / n_fit}, {"N", fit_err[1] / n_fit}, {"N+T", fit_err[2] / n_fit}};
  if (n_held > 0) {
    for (double& x : held_err) x /= n_held;
    chosen = admissible[1] && (!admissible[0] || held_err[2] < held_err[1]) ? 1 : 0;
    const bool better = held_err[chosen + 1] < held_err[0];
    verdict << " Over the " << n_held << " held-out cases: scene's law " << fmt(held_err[0], 3) << ", N " << fmt(held_err[1], 3)
            << ", N+T " << fmt(held_err[2], 3) << ": web_cfd.csv is " << names[chosen]
            << (admissible[1] ? "" : " (N+T's C_D is negative at small angles, which no scene takes)") << ", "
            << (better ? "better than the scene's law on motions it never saw" : "not better than the scene's law") << ".";
    out["held_out_mean_nrmse"] = {{"scene_law", held_err[0]}, {"N", held_err[1]}, {"N+T", held_err[2]}};
    out["fitted_law_lowers_held_out_error"] = better;
  } else {
    verdict << " No held-out case has a result yet: web_cfd.csv is N, unchecked.";
  }
  out["table_law"] = names[chosen];
  out["admissible"] = {{"N", admissible[0]}, {"N+T", admissible[1]}};
  md << "\n" << verdict.str() << "\n\n";
  const WebFit& fit = fits[chosen];
  for (std::size_t i = 0; i < cases.size(); ++i) {  // The written law's history, for tools/plot_cfd.py.
    const WebFitCase& c = cases[i];
    const auto& fitted = fitted_loads[chosen][i];
    io::CsvWriter w((fs::path(staging_dir) / ("web_fitted_" + c.history.id + ".csv")).string(),
                    {"time_s", "fitted_fx_N", "fitted_fy_N", "fitted_fz_N", "fitted_my_hip_Nm"}, "the fitted law's history");
    for (std::size_t k = 0; k < fitted.size(); ++k)
      w.row({c.history.times_s.empty() ? c.history.poses[k].t_s : c.history.times_s[k], fitted[k][0], fitted[k][1], fitted[k][2],
             fitted[k][3]});
    w.close();
  }

  // The thrust the CFD's rigid web cannot show: the laws with the web opening and closing.
  md << "Mean thrust over the last cycle, N: the CFD's rigid, extended web beside the scene's law and the written law ("
     << names[chosen]
     << ") on it, and both laws with the web opening and closing on the gait's schedule (not in the CFD: the size of what "
        "it leaves out).\n\n"
     << "| case | CFD, extended | scene's law, extended | fitted, extended | scene's law, schedule | fitted, schedule "
        "|\n|---|---:|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const WebFitCase& c = cases[i];
    const WebHistory& h = c.history;
    double cfd = 0.0, scene_ext = 0.0, fitted_ext = 0.0;
    for (std::size_t k = 0; k < h.poses.size(); ++k) {
      cfd += h.cfd[k][0];
      scene_ext += c.scene_law[k][0];
      fitted_ext += fitted_loads[chosen][i][k][0];
    }
    const double n = static_cast<double>(h.poses.size()), scene_sched = c.scene_law_thrust_schedule_N;
    const double fitted_sched = fittedThrustWithSchedule(fit, h);
    md << "| " << h.id << " | " << fmt(cfd / n, 3) << " | " << fmt(scene_ext / n, 3) << " | " << fmt(fitted_ext / n, 3) << " | "
       << fmt(scene_sched, 3) << " | " << fmt(fitted_sched, 3) << " |\n";
    out["cases"][i]["thrust_N"] = {{"cfd_extended", cfd / n},
                                   {"scene_law_extended", scene_ext / n},
                                   {"fitted_law_extended", fitted_ext / n},
                                   {"scene_law_schedule", scene_sched},
                                   {"fitted_law_schedule", fitted_sched}};
  }
  md << "\n";

  // The table, a scene's [feet.<link>] coefficients = { model = "table", file = ... } reads; c_a
  // has no scene key, so the header carries it.
  std::ostringstream head;
  head << "# Webbed-foot coefficients fitted to castor cfd's web cases (docs/cfd.md section 6), law " << names[chosen]
       << ": C_N(alpha) piecewise\n# linear on nodes every 15 deg and C_T = " << fmt(fit.tangential) << " (+- "
       << fmt(fit.tangential_stderr, 2)
       << "): C_D = C_N sin a + C_T cos^3 a, C_L = C_N cos a - C_T cos^2 a sin a, with the web's added mass c_a = "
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
  io::writeFileAtomically((fs::path(staging_dir) / "web_cfd.csv").string(), head.str(), "the fitted web coefficients");
  return out;
}

}  // namespace castor::cfd
