#include "castor/cfd/case_run.hpp"

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "castor/app/provenance.hpp"
#include "castor/cfd/case_writer.hpp"
#include "castor/cfd/convergence.hpp"
#include "castor/cfd/force_history.hpp"
#include "castor/cfd/harmonic.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/io/csv_writer.hpp"
#include "castor/io/run_folder.hpp"

namespace castor::cfd {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

const char* modelName(FlowModel m) { return m == FlowModel::laminar ? "laminar" : "k_omega_sst"; }
const char* kindName(BodyKind k) { return k == BodyKind::sphere ? "sphere" : k == BodyKind::plate ? "plate" : "hull"; }
const char* statusName(CaseStatus s) {
  return s == CaseStatus::completed ? "completed" : s == CaseStatus::diverged ? "diverged" : "interrupted";
}

// "cells: N" of checkMesh's log; 0 if absent.
long cellCount(const std::string& log) {
  std::ifstream in(log);
  std::string line;
  const std::regex re(R"(^\s*cells:\s+([0-9]+))");
  std::smatch m;
  long cells = 0;
  while (std::getline(in, line))
    if (std::regex_search(line, m, re)) cells = std::stol(m[1]);
  return cells;
}

// The rotation the prescribed motion has turned the body by at time t (body axes to the inertial
// axes the forces function object reports in); the identity for a translation or a steady case.
Mat3 bodyRotation(const CfdCase& c, double t) {
  if (!c.oscillation || c.oscillation->dof < 3) return Mat3::Identity();
  const double q = oscillationDisplacement(*c.oscillation, t);
  return Eigen::AngleAxisd(q, Vec3::Unit(c.oscillation->dof - 3)).toRotationMatrix();
}

// The history in body axes.
std::vector<ForceSample> toBodyAxes(const CfdCase& c, std::vector<ForceSample> h) {
  for (ForceSample& s : h) {
    const Mat3 R_IB = bodyRotation(c, s.time);
    const Mat3 R_BI = R_IB.transpose();
    for (Vec3* v :
         {&s.force_N, &s.pressure_force_N, &s.viscous_force_N, &s.moment_Nm, &s.pressure_moment_Nm, &s.viscous_moment_Nm})
      *v = R_BI * *v;
  }
  return h;
}

// The force that says the solution ran away: 10^4 times the dynamic pressure's on the body at
// the case's largest speed.
double runawayForce_N(const CfdCase& c) {
  double V = c.speed_mps();
  if (c.oscillation) {
    const Oscillation& o = *c.oscillation;
    const double arm = o.dof < 3 ? 1.0 : 0.5 * c.body.length_m;
    V += o.amplitude * arm * 2.0 * M_PI * o.frequency_hz;
  }
  if (c.tabulated) {  // the table's fastest step: translation, and rotation at the body's reach
    double fastest = 0.0;
    const auto& r = c.tabulated->rows;
    for (std::size_t i = 1; i < r.size(); ++i) {
      const double dt = r[i].t_s - r[i - 1].t_s;
      if (!(dt > 0.0)) continue;
      const double turn_rad = (r[i].angles_xyz_deg - r[i - 1].angles_xyz_deg).norm() * M_PI / 180.0;
      fastest = std::max(fastest, ((r[i].translation_m - r[i - 1].translation_m).norm() + turn_rad * c.body.length_m) / dt);
    }
    V += fastest;
  }
  return 1e4 * 0.5 * c.density_kgm3 * std::max(V * V, 1e-6) * c.body.reference_area_m2;
}

void writeForces(const std::string& path, const std::vector<ForceSample>& h, bool steady) {
  io::CsvWriter w(
      path,
      {steady ? "iteration" : "time_s", "fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm", "fx_pressure_N", "fy_pressure_N",
       "fz_pressure_N", "fx_viscous_N", "fy_viscous_N", "fz_viscous_N", "mx_pressure_Nm", "my_pressure_Nm", "mz_pressure_Nm"},
      "the case's force history");
  for (const ForceSample& s : h)
    w.row({s.time, s.force_N.x(), s.force_N.y(), s.force_N.z(), s.moment_Nm.x(), s.moment_Nm.y(), s.moment_Nm.z(),
           s.pressure_force_N.x(), s.pressure_force_N.y(), s.pressure_force_N.z(), s.viscous_force_N.x(), s.viscous_force_N.y(),
           s.viscous_force_N.z(), s.pressure_moment_Nm.x(), s.pressure_moment_Nm.y(), s.pressure_moment_Nm.z()});
  w.close();
}

// Residuals of the fields the solver solved, one column each (initial residual per iteration).
json writeResiduals(const std::string& path, const Residuals& r) {
  std::vector<std::string> cols = {"time"};
  std::vector<const std::vector<double>*> series;
  for (const auto& [name, v] : r.initial) {
    cols.push_back(name);
    series.push_back(&v);
  }
  io::CsvWriter w(path, cols, "the case's residuals");
  std::vector<double> row(cols.size());
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    row[0] = r.times[i];
    for (std::size_t j = 0; j < series.size(); ++j) row[j + 1] = i < series[j]->size() ? (*series[j])[i] : NAN;
    w.row(row);
  }
  w.close();
  json last = json::object();
  for (const auto& [name, v] : r.initial)
    if (!v.empty()) last[name] = v.back();
  return last;
}

json caseJson(const CfdCase& c, const GridSizes& g) {
  json j = {{"id", c.id},
            {"body", kindName(c.body.kind)},
            {"body_source", c.body.source},
            {"reference_length_m", c.body.reference_length_m},
            {"reference_area_m2", c.body.reference_area_m2},
            {"moment_point_B_m", vec(c.body.moment_point_B)},
            {"velocity_B_mps", vec(c.velocity_B)},
            {"speed_mps", c.speed_mps()},
            {"incidence_deg", c.incidence_rad * 180.0 / M_PI},
            {"sideslip_deg", c.sideslip_rad * 180.0 / M_PI},
            {"reynolds", c.reynolds()},
            {"density_kgm3", c.density_kgm3},
            {"kinematic_viscosity_m2ps", c.kinematic_viscosity_m2ps},
            {"model", modelName(c.model)},
            {"turbulence_intensity", c.turbulence_intensity},
            {"eddy_viscosity_ratio", c.eddy_viscosity_ratio},
            {"grid",
             {{"level", c.grid.level},
              {"ratio", c.grid.ratio},
              {"surface_cells_per_length", c.grid.surface_cells_per_length},
              {"prism_layers", c.grid.prism_layers},
              {"surface_cell_m", g.surface_m},
              {"background_cell_m", g.background_m}}}};
  if (!c.body.source_sha256.empty()) j["body_source_sha256"] = c.body.source_sha256;
  if (c.oscillation) {
    const Oscillation& o = *c.oscillation;
    j["oscillation"] = {{"dof", dofName(o.dof)},
                        {"amplitude", o.amplitude},
                        {"amplitude_unit", o.dof < 3 ? "m" : "rad"},
                        {"frequency_hz", o.frequency_hz},
                        {"cycles", o.cycles},
                        {"ramp_cycles", o.ramp_cycles},
                        {"steps_per_cycle", o.steps_per_cycle}};
  } else if (c.tabulated) {
    const TabulatedMotion& m = *c.tabulated;
    j["web"] = {{"foot", m.foot},
                {"period_s", m.period_s},
                {"cycles", m.cycles},
                {"steps_per_cycle", m.steps_per_cycle},
                {"gait_start_s", m.start_s},
                {"motion_centre_B_m", vec(m.centre_B)}};
  } else {
    j["max_iterations"] = c.max_iterations;
  }
  return j;
}

// The generalized force along the oscillated degree of freedom: a force component for a
// translation, a moment component (about moment_point_B) for a rotation.
double alongDof(const ForceSample& s, int dof) { return dof < 3 ? s.force_N[dof] : s.moment_Nm[dof - 3]; }
double pressureAlongDof(const ForceSample& s, int dof) {
  return dof < 3 ? s.pressure_force_N[dof] : s.pressure_moment_Nm[dof - 3];
}

json oscillationResult(const CfdCase& c, const std::vector<ForceSample>& h) {
  const Oscillation& o = *c.oscillation;
  const double w = 2.0 * M_PI * o.frequency_hz, T = 1.0 / o.frequency_hz;
  // Whole cycles after the ramp and one more cycle for the start-up to die away.
  const double t0 = (o.ramp_cycles + 1.0) * T;
  const double cycles = std::floor((h.empty() ? 0.0 : h.back().time - t0) / T + 1e-6);
  json j = {{"analysis_start_s", t0}, {"analysis_cycles", cycles}};
  if (cycles < 1.0) {
    j["error"] = "fewer than one whole cycle after the ramp and one settling cycle";
    return j;
  }
  const double t1 = t0 + cycles * T;
  std::vector<double> t, f, fp;
  for (const ForceSample& s : h) {
    t.push_back(s.time);
    f.push_back(alongDof(s, o.dof));
    fp.push_back(pressureAlongDof(s, o.dof));
  }
  const HarmonicFit fit = fitHarmonic(t, f, w, t0 + 1e-9, t1 + 1e-9);
  const AddedMassDamping ad = addedMassDamping(fit, o.amplitude, w);
  // The pressure's part alone: potential flow has no other, and the shear's in-phase part is the
  // oscillating boundary layer's (Stokes layer) inertia, which potential theory leaves out.
  const AddedMassDamping adp = addedMassDamping(fitHarmonic(t, fp, w, t0 + 1e-9, t1 + 1e-9), o.amplitude, w);
  // Cycle by cycle, for the change between the last two cycles (periodicity reached?).
  json per_cycle = json::array();
  for (int k = 0; k < static_cast<int>(cycles); ++k) {
    const HarmonicFit fk = fitHarmonic(t, f, w, t0 + k * T + 1e-9, t0 + (k + 1) * T + 1e-9);
    const AddedMassDamping a = addedMassDamping(fk, o.amplitude, w);
    per_cycle.push_back({{"added", a.added}, {"damping", a.damping}});
  }
  j["fit"] = {{"mean", fit.mean},
              {"sine", fit.sine},
              {"cosine", fit.cosine},
              {"rms_residual", fit.rms_residual},
              {"samples", fit.samples}};
  j["added"] = ad.added;
  j["damping"] = ad.damping;
  j["pressure_added"] = adp.added;
  j["pressure_damping"] = adp.damping;
  j["added_unit"] = o.dof < 3 ? "kg" : "kg m^2";
  j["damping_unit"] = o.dof < 3 ? "N s/m" : "N m s/rad";
  j["per_cycle"] = per_cycle;
  return j;
}

// A web along the gait: per whole cycle after the first (the start-up), the mean force (body axes)
// and moment about the hip; the change of the mean thrust F_x from one cycle to the next says how
// periodic the flow has become.
json webResult(const CfdCase& c, const std::vector<ForceSample>& h) {
  const TabulatedMotion& m = *c.tabulated;
  const double T = m.period_s;
  const double cycles = std::floor((h.empty() ? 0.0 : h.back().time) / T + 1e-6) - 1.0;
  json j = {{"analysis_start_s", T}, {"analysis_cycles", cycles}};
  if (cycles < 1.0) {
    j["error"] = "fewer than one whole cycle after the first";
    return j;
  }
  json per_cycle = json::array();
  for (int k = 1; k <= static_cast<int>(cycles); ++k) {
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    int n = 0;
    for (const ForceSample& s : h)
      if (s.time > k * T + 1e-9 && s.time <= (k + 1) * T + 1e-9) F += s.force_N, M += s.moment_Nm, ++n;
    if (n > 0) F /= n, M /= n;
    per_cycle.push_back({{"cycle", k}, {"mean_force_N", vec(F)}, {"mean_moment_Nm", vec(M)}, {"samples", n}});
  }
  const json& last = per_cycle.back();
  j["mean_force_N"] = last["mean_force_N"];
  j["mean_moment_Nm"] = last["mean_moment_Nm"];
  j["thrust_N"] = last["mean_force_N"][0];
  if (per_cycle.size() >= 2) {
    const double a = per_cycle[per_cycle.size() - 2]["mean_force_N"][0].get<double>(), b = last["mean_force_N"][0].get<double>();
    j["thrust_change_last_cycle"] = b != 0.0 ? (b - a) / std::abs(b) : NAN;
  }
  j["per_cycle"] = per_cycle;
  return j;
}

json steadyResult(const CfdCase& c, const std::vector<ForceSample>& h) {
  const SteadyValue v = steadyValue(h, c.convergence_window, c.convergence_tolerance);
  const double q = 0.5 * c.density_kgm3 * c.speed_mps() * c.speed_mps();
  const Vec3 along = c.speed_mps() > 0.0 ? Vec3(c.velocity_B / c.speed_mps()) : Vec3::UnitX();
  const double drag = -v.force_N.dot(along);  // opposing the body's motion through the water
  return {{"force_N", vec(v.force_N)},
          {"moment_Nm", vec(v.moment_Nm)},
          {"pressure_force_N", vec(v.pressure_force_N)},
          {"viscous_force_N", vec(v.viscous_force_N)},
          {"drag_N", drag},
          {"drag_coefficient", q > 0.0 ? drag / (q * c.body.reference_area_m2) : 0.0},
          {"window_start", v.window_start},
          {"window_samples", v.window_samples},
          {"change", v.change},
          {"spread", v.spread},
          {"tolerance", c.convergence_tolerance},
          {"converged", v.converged}};
}

}  // namespace

std::string hashOfCase(const CfdCase& c) { return caseHash(caseFiles(c)); }

std::string caseMessage(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "summary.json");
  try {
    const json j = json::parse(in);
    if (j.contains("message") && j["message"].is_string()) return j["message"].get<std::string>();
  } catch (const json::exception&) {
  }
  return "";
}

namespace {

// The status a finished run's summary records.
CaseStatus caseStatusIn(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "summary.json");
  try {
    const json j = json::parse(in);
    if (j.value("status", std::string()) == "diverged") return CaseStatus::diverged;
    if (j.value("status", std::string()) == "interrupted") return CaseStatus::interrupted;
  } catch (const json::exception&) {
  }
  return CaseStatus::completed;
}

}  // namespace

bool caseFinished(const std::string& dir, const std::string& hash) {
  std::ifstream in(fs::path(dir) / "summary.json");
  if (!in) return false;
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception&) {
    return false;
  }
  if (!j.is_object() || !j.contains("status") || !j["status"].is_string() || !j.contains("case_sha256")) return false;
  const std::string status = j["status"].get<std::string>();
  return (status == "completed" || status == "diverged") && j["case_sha256"] == hash;
}

CaseOutcome runCase(const CfdCase& c, const OpenFoam& foam, const std::string& dir, const std::atomic<bool>* stop,
                    const std::string& holder) {
  io::StagedRun stage(dir, holder);
  const CaseFiles files = caseFiles(c);
  const std::string hash = caseHash(files);
  // Another castor cfd on the same folder (a shard, a Dask task, a second study run) may have
  // finished this case since this one planned it: with the folder locked, its result is kept as it
  // is, never run again nor replaced by this run's (an interrupted rerun would publish over it).
  if (caseFinished(dir, hash)) {
    CaseOutcome done;
    done.status = caseStatusIn(dir);
    done.summary_path = (fs::path(dir) / "summary.json").string();
    return done;
  }
  const std::string foam_dir = (fs::path(stage.stagingDir()) / "foam").string();
  writeCaseFiles(files, foam_dir);
  const GridSizes g = gridSizes(c);

  json tools = json::array();
  std::string build;
  CaseOutcome out;
  auto keepLog = [&](const ToolRun& r) {
    std::error_code ec;
    fs::copy_file(r.log_path, fs::path(stage.stagingDir()) / ("log." + r.tool), fs::copy_options::overwrite_existing, ec);
    if (ec) throw WriteError((fs::path(stage.stagingDir()) / ("log." + r.tool)).string(), "a tool's log", ec.message());
    tools.push_back(
        {{"tool", r.tool}, {"wall_s", r.wall_s}, {"cpu_s", r.cpu_s}, {"exit_status", r.exit_status}, {"signal", r.signal}});
    if (build.empty()) build = foamBuild(r.log_path);
  };
  const std::string published_dir = dir;
  auto logName = [&](const std::string& tool) { return (fs::path(published_dir) / ("log." + tool)).string(); };

  const std::string solver = c.steady() ? "simpleFoam" : "pimpleFoam";
  std::vector<std::pair<std::string, std::vector<std::string>>> steps = {
      {"blockMesh", {}}, {"surfaceFeatureExtract", {}}, {"snappyHexMesh", {"-overwrite"}}, {"checkMesh", {}}, {solver, {}}};
  long cells = 0;
  ToolRun solved;
  for (const auto& [tool, args] : steps) {
    const ToolRun r = runTool(foam, foam_dir, tool, args, stop);
    keepLog(r);
    if (r.stopped) {
      out.status = CaseStatus::interrupted;
      out.message = "stopped during " + tool;
      break;
    }
    if (tool == solver) {
      solved = r;
      break;
    }
    if (!r.ok())
      throw std::runtime_error(
          tool + " failed (" +
          (r.signal ? "signal " + std::to_string(r.signal) : "exit status " + std::to_string(r.exit_status)) + "; " +
          logName(tool) + "): " + logTail(r.log_path));
    if (tool == "checkMesh") cells = cellCount(r.log_path);
  }

  json summary = {{"castor", "cfd case"},    {"case", caseJson(c, g)}, {"case_sha256", hash},
                  {"openfoam_build", build}, {"cells", cells},         {"tools", tools}};
  {
    const app::Provenance p = app::provenance();
    summary["provenance"] = {{"castor_version", p.castor_version},
                             {"git_commit", p.git_commit},
                             {"compiler", p.compiler},
                             {"build_type", p.build_type}};
  }
  double wall = 0.0, cpu = 0.0;
  for (const auto& t : tools) {
    wall += t["wall_s"].get<double>();
    cpu += t["cpu_s"].get<double>();
  }
  summary["wall_s"] = wall;
  summary["cpu_s"] = cpu;

  if (out.status != CaseStatus::interrupted) {
    const fs::path pp = fs::path(foam_dir) / "postProcessing";
    const std::string force_dat = (pp / "forces" / "0" / "force.dat").string(),
                      moment_dat = (pp / "forces" / "0" / "moment.dat").string();
    std::vector<ForceSample> history;
    if (fs::exists(force_dat) && fs::exists(moment_dat)) history = toBodyAxes(c, readForceHistory(force_dat, moment_dat));
    // The last row may be half written when the solver died: read what is whole.
    std::string diverged;
    const std::size_t good = firstRunaway(history, runawayForce_N(c));
    if (good < history.size()) {
      const ForceSample& s = history[good];
      const bool finite = s.force_N.allFinite() && s.moment_Nm.allFinite();
      diverged = std::string("the force ") +
                 (finite ? "ran away (|F| = " + numberText(s.force_N.norm()) + " N, over 10^4 times the dynamic pressure's)"
                         : "is not finite") +
                 " at " + (c.steady() ? "iteration " : "t = ") + numberText(s.time) + (c.steady() ? "" : " s");
    }
    // OpenFOAM traps floating-point exceptions (FOAM_SIGFPE): its handler prints the stack and
    // raises SIGFPE again, so the solver ends by that signal.
    if (diverged.empty() &&
        (solved.signal == SIGFPE || (!solved.ok() && logTail(solved.log_path).find("sigFpe") != std::string::npos)))
      diverged = "the solver stopped on a floating-point exception (a NaN or an overflow) after " +
                 std::to_string(history.size()) + (c.steady() ? " iterations" : " time steps");
    if (diverged.empty() && !solved.ok())
      throw std::runtime_error(
          solver + " failed (" +
          (solved.signal ? "signal " + std::to_string(solved.signal) : "exit status " + std::to_string(solved.exit_status)) +
          "; " + logName(solver) + "): " + logTail(solved.log_path));
    history.resize(good);
    writeForces((fs::path(stage.stagingDir()) / "forces.csv").string(), history, c.steady());
    const std::string solver_info = (pp / "residuals" / "0" / "solverInfo.dat").string();
    if (fs::exists(solver_info))
      summary["final_residuals"] =
          writeResiduals((fs::path(stage.stagingDir()) / "residuals.csv").string(), readResiduals(solver_info));
    const std::string yplus = (pp / "yPlus" / "0" / "yPlus.dat").string();
    if (fs::exists(yplus)) {
      const YPlus y = yPlusRange(yplus, "body");
      if (y.found) summary["y_plus"] = {{"min", y.min}, {"max", y.max}, {"average", y.average}};
    }
    summary["iterations"] = history.size();
    if (!diverged.empty()) {
      out.status = CaseStatus::diverged;
      out.message = "case " + c.id + " diverged: " + diverged + "; see " + logName(solver);
      summary["message"] = out.message;
    } else if (history.empty()) {
      throw std::runtime_error(solver + " wrote no forces (" + logName(solver) + "): " + logTail(solved.log_path));
    } else {
      summary["result"] = c.steady()    ? steadyResult(c, history)
                          : c.tabulated ? webResult(c, history)
                                        : oscillationResult(c, history);
    }
  } else {
    summary["message"] = out.message;
  }
  summary["status"] = statusName(out.status);
  stage.writeSummary(summary.dump());
  stage.publish();
  out.summary_path = (fs::path(dir) / "summary.json").string();
  return out;
}

}  // namespace castor::cfd
