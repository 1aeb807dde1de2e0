#include "castor/app/run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "castor/analysis/posture_stats.hpp"
#include "castor/app/progress.hpp"
#include "castor/core/errors.hpp"
#include "castor/io/csv_writer.hpp"
#include "castor/reference/reference_simulation.hpp"

namespace castor::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kRad2Deg = 180.0 / M_PI;

const char* statusName(RunStatus s) {
  switch (s) {
    case RunStatus::completed: return "completed";
    case RunStatus::diverged: return "diverged";
    case RunStatus::interrupted: return "interrupted";
  }
  return "?";
}

json amplitudes(const analysis::PostureStats& s) {
  return {{"roll", s.rollAmplitude() * kRad2Deg}, {"pitch", s.pitchAmplitude() * kRad2Deg}, {"yaw", s.yawAmplitude() * kRad2Deg}};
}

}  // namespace

std::vector<std::string> referenceExtraColumns(const scene::Scene& sc) {
  std::vector<std::string> cols;
  for (const auto& j : sc.robot.joints) cols.push_back("q_" + j.name + "_rad");
  for (const auto& j : sc.robot.joints) cols.push_back("tau_" + j.name + "_Nm");
  if (sc.feet_forces)
    for (const auto& f : sc.feet) {
      const std::string n = sc.robot.links[static_cast<std::size_t>(f.link)].name;
      for (const char* kind : {"drag", "lift"})
        for (const char* axis : {"x", "y", "z"}) cols.push_back(n + "_" + kind + "_" + axis + "_W_N");
      cols.push_back(n + "_alpha_rad");
      cols.push_back(n + "_area_m2");
    }
  return cols;
}

RunResult runScene(const scene::Scene& sc, const RunOptions& opt) {
  std::error_code ec;
  fs::create_directories(opt.out_dir, ec);
  if (ec || !fs::is_directory(opt.out_dir))
    throw InputError(opt.out_dir, "--out", "cannot create the output folder (" + (ec ? ec.message() : std::string("not a folder")) +
                                               "); expected a folder castor can write to");
  // A previous run's results must not be mistaken for this run's if it stops before writing its
  // own: clear them first (files are written under .partial names and renamed when complete).
  for (const char* name : {"reference.csv", "summary.json"}) fs::remove(fs::path(opt.out_dir) / name, ec);

  std::vector<std::string> columns(io::kPostureColumns.begin(), io::kPostureColumns.end());
  const std::vector<std::string> extra = referenceExtraColumns(sc);
  columns.insert(columns.end(), extra.begin(), extra.end());
  io::CsvWriter csv((fs::path(opt.out_dir) / "reference.csv").string(), columns);
  std::vector<double> row(columns.size());

  reference::ReferenceSimulation sim(sc);
  analysis::PostureStats stats(sc.settle_time_s);
  io::PostureSample last = sim.posture(nullptr);
  auto record = [&]() {
    const io::PostureSample s = sim.posture(&last);
    last = s;
    stats.add(s);
    s.toArray(row.data());
    std::size_t c = io::kPostureColumns.size();
    const Eigen::VectorXd q = sim.jointPositions();
    for (Eigen::Index j = 0; j < q.size(); ++j) row[c++] = q[j];
    const Eigen::VectorXd& tau = sim.jointTorques();
    for (Eigen::Index j = 0; j < tau.size(); ++j) row[c++] = tau[j];
    if (sc.feet_forces)
      for (const auto& f : sim.feet()) {
        for (int k = 0; k < 3; ++k) row[c++] = f.drag_N[k];
        for (int k = 0; k < 3; ++k) row[c++] = f.lift_N[k];
        row[c++] = f.alpha_rad;
        row[c++] = f.area_m2;
      }
    csv.row(row);
  };

  RunResult result;
  const std::size_t steps = sc.numSteps(), every = sc.sampleEvery();
  Progress progress("castor run", opt.progress);
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t done = 0;
  record();  // t = 0 (joint torques are zero until the first step has run)
  for (; done < steps; ++done) {
    if (opt.stop && opt.stop->load(std::memory_order_relaxed)) {
      if (done % every != 0) record();  // keep the last state computed
      result.status = RunStatus::interrupted;
      std::ostringstream m;
      m << "interrupted at t = " << sim.time() << " s";
      result.message = m.str();
      break;
    }
    sim.step();
    const std::string div = sim.divergence();
    if (!div.empty()) {
      record();
      result.status = RunStatus::diverged;
      std::ostringstream m;
      m << "diverged at t = " << sim.time() << " s: " << div;
      result.message = m.str();
      ++done;
      break;
    }
    if ((done + 1) % every == 0) record();
    if ((done & 1023) == 0) {
      std::ostringstream d;
      d.precision(1);
      d << std::fixed << "t = " << sim.time() << " / " << sc.duration_s << " s";
      progress.update(static_cast<double>(done) / static_cast<double>(steps), d.str());
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish();
  csv.close();
  result.simulated_s = sim.time();

  json ref = {
      {"amplitude_deg", amplitudes(stats)},
      {"mean_speed_mps", stats.meanForwardSpeed()},
      {"mean_horizontal_speed_mps", stats.meanHorizontalSpeed()},
      {"max_tracking_error_rad", sim.maxTrackingError()},
      {"wall_time_s", wall_s},
      {"steps", done},
      {"steps_per_second", wall_s > 0.0 ? static_cast<double>(done) / wall_s : 0.0},
      {"real_time_factor", wall_s > 0.0 ? sim.time() / wall_s : 0.0},
      {"cfd_fit_extrapolated", sim.hydro().cfdExtrapolated()},
      {"samples_after_settle", stats.count()},
  };
  json summary = {
      {"status", statusName(result.status)},
      {"message", result.message},
      {"scene_file", sc.path},
      {"simulated_time_s", sim.time()},
      {"settle_time_s", sc.settle_time_s},
      {"reference", ref},
      {"scene", json::parse(sc.as_run_json)},
  };
  result.summary_path = (fs::path(opt.out_dir) / "summary.json").string();
  io::writeFileAtomically(result.summary_path, summary.dump(2) + "\n");
  return result;
}

}  // namespace castor::app
