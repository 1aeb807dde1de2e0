#include "castor/validation/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "castor/analysis/posture_stats.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/theory/theory_simulation.hpp"

namespace castor::validation {

namespace {

constexpr double kRad2Deg = 180.0 / M_PI;

template <class Sim>
std::array<double, 3> amplitudes(Sim& sim, const scene::Scene& sc, std::string& note) {
  analysis::PostureStats stats(sc.settle_time_s);
  io::PostureSample last = sim.posture(nullptr);
  stats.add(last);
  const std::size_t every = sc.sampleEvery();
  for (std::size_t k = 0; k < sc.numSteps(); ++k) {
    sim.step();
    if (const std::string d = sim.divergence(); !d.empty()) {
      note = "diverged at t = " + std::to_string(sim.time()) + " s: " + d;
      break;
    }
    if ((k + 1) % every == 0) {
      last = sim.posture(&last);
      stats.add(last);
    }
  }
  return {stats.rollAmplitude() * kRad2Deg, stats.pitchAmplitude() * kRad2Deg, stats.yawAmplitude() * kRad2Deg};
}

std::array<double, 3> theoryAmplitudes(const scene::Scene& sc, std::string& note) {
  theory::TheorySimulation sim(sc);
  return amplitudes(sim, sc, note);
}

std::array<double, 3> referenceAmplitudes(const scene::Scene& sc, std::string& note) {
  reference::ReferenceSimulation sim(sc);
  return amplitudes(sim, sc, note);
}

}  // namespace

std::vector<SensitivityInput> standardSensitivityInputs() {
  std::vector<SensitivityInput> in;
  in.push_back({"body inertia", [](scene::Scene& sc, double k) { sc.robot.links[0].inertial.inertia_com_L *= k; }});
  in.push_back({"foot coefficients", [](scene::Scene& sc, double k) {
                  for (scene::FootSpec& f : sc.feet) {
                    hydro::CoefficientLaw& law = f.coefficients;
                    if (law.model == hydro::CoefficientModel::flat_plate) {
                      // flat_plate is C_D = 2 sin^2 a, C_L = 2 sin a cos a: the same as a table.
                      law.model = hydro::CoefficientModel::table;
                      law.table = {};
                      for (int d = 0; d <= 90; ++d) {
                        const double a = d * M_PI / 180.0;
                        law.table.alpha_rad.push_back(a);
                        law.table.drag.push_back(2.0 * std::sin(a) * std::sin(a));
                        law.table.lift.push_back(2.0 * std::sin(a) * std::cos(a));
                      }
                    }
                    law.constant.drag *= k;
                    law.constant.lift *= k;
                    for (double& c : law.table.drag) c *= k;
                    for (double& c : law.table.lift) c *= k;
                  }
                }});
  in.push_back({"hull damping, linear", [](scene::Scene& sc, double k) { sc.body.damping.linear *= k; }});
  in.push_back({"hull damping, quadratic", [](scene::Scene& sc, double k) { sc.body.damping.quadratic *= k; }});
  in.push_back({"added mass", [](scene::Scene& sc, double k) { sc.body.added_mass *= k; }});
  in.push_back({"limb drag", [](scene::Scene& sc, double k) {
                  // Every limb segment's cross-flow drag coefficient (docs/physics.md §4.6).
                  for (scene::LimbDragSpec& l : sc.limb_drag_segments) l.segment.drag_coefficient *= k;
                }});
  in.push_back({"centre-of-buoyancy height", [](scene::Scene& sc, double k) {
                  // The hull's centre of buoyancy above the body's centre of mass, scaled.
                  Vec3& c = sc.link_buoyancy[0].centre_L;
                  const double z_com = sc.robot.links[0].inertial.com_L.z();
                  c.z() = z_com + k * (c.z() - z_com);
                }});
  in.push_back({"gait frequency", [](scene::Scene& sc, double k) { sc.gait.frequency_hz *= k; }});
  return in;
}

SensitivityResult runSensitivity(const std::vector<scene::Scene>& scenes, const std::vector<SensitivityInput>& inputs,
                                 std::size_t confirm) {
  SensitivityResult res;
  for (const scene::Scene& sc : scenes) {
    res.scenes.push_back(std::filesystem::path(sc.path).filename().string());
    std::string note;
    const std::array<double, 3> a = theoryAmplitudes(sc, note);
    res.baseline_theory_deg.push_back(a);
    res.baseline_reference_deg.push_back(referenceAmplitudes(sc, note));
    res.dominant_axis.push_back(static_cast<int>(std::max_element(a.begin(), a.end()) - a.begin()));
  }
  std::vector<std::pair<double, std::string>> effect;  // largest relative change of a dominant swing
  for (const SensitivityInput& in : inputs) {
    double worst = 0.0;
    for (double k : {0.5, 1.5}) {
      SensitivityRow row;
      row.input = in.name;
      row.factor = k;
      try {
        for (std::size_t s = 0; s < scenes.size(); ++s) {
          scene::Scene sc = scenes[s];
          in.scale(sc, k);
          row.theory_deg.push_back(theoryAmplitudes(sc, row.note));
          const int ax = res.dominant_axis[s];
          const double base = res.baseline_theory_deg[s][static_cast<std::size_t>(ax)];
          worst = std::max(worst, std::abs(row.theory_deg.back()[static_cast<std::size_t>(ax)] / base - 1.0));
        }
      } catch (const std::exception& e) {
        row.theory_deg.clear();
        row.note = e.what();
      }
      res.rows.push_back(row);
    }
    if (!res.rows.back().theory_deg.empty()) effect.push_back({worst, in.name});
  }
  std::sort(effect.begin(), effect.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; i < effect.size() && i < confirm; ++i) res.confirmed.push_back(effect[i].second);
  for (SensitivityRow& row : res.rows) {
    if (std::find(res.confirmed.begin(), res.confirmed.end(), row.input) == res.confirmed.end()) continue;
    for (const SensitivityInput& in : inputs)
      if (in.name == row.input)
        for (const scene::Scene& base : scenes) {
          scene::Scene sc = base;
          in.scale(sc, row.factor);
          std::string note;
          row.reference_deg.push_back(referenceAmplitudes(sc, note));
          if (!note.empty()) row.note += (row.note.empty() ? "" : "; ") + std::string("reference ") + note;
        }
  }
  return res;
}

std::string sensitivityMarkdown(const SensitivityResult& r) {
  static const char* kAxis[3] = {"roll", "pitch", "yaw"};
  std::ostringstream md;
  char cell[96];
  md << "Posture amplitude (peak-to-peak after the settle time, degrees) with one input scaled, theory at full "
        "fidelity; in brackets the reference, for the "
     << r.confirmed.size() << " inputs that move the dominant swing most. Change of the dominant swing in %.\n\n| input | x |";
  for (std::size_t s = 0; s < r.scenes.size(); ++s)
    for (int a = 0; a < 3; ++a)
      md << " " << r.scenes[s] << " " << kAxis[a] << (a == r.dominant_axis[s] ? " (dominant)" : "") << " |";
  md << "\n|---|---:|";
  for (std::size_t i = 0; i < 3 * r.scenes.size(); ++i) md << "---:|";
  md << "\n| shipped | 1 |";
  for (std::size_t s = 0; s < r.scenes.size(); ++s)
    for (std::size_t a = 0; a < 3; ++a) {
      std::snprintf(cell, sizeof cell, " %.2f [%.2f] |", r.baseline_theory_deg[s][a], r.baseline_reference_deg[s][a]);
      md << cell;
    }
  md << "\n";
  for (const SensitivityRow& row : r.rows) {
    std::snprintf(cell, sizeof cell, "| %s | %.1f |", row.input.c_str(), row.factor);
    md << cell;
    if (row.theory_deg.empty()) {
      md << " " << row.note << " |";
      for (std::size_t i = 1; i < 3 * r.scenes.size(); ++i) md << " |";
      md << "\n";
      continue;
    }
    for (std::size_t s = 0; s < r.scenes.size(); ++s)
      for (std::size_t a = 0; a < 3; ++a) {
        const double v = row.theory_deg[s][a];
        std::string text;
        std::snprintf(cell, sizeof cell, " %.2f", v);
        text = cell;
        if (!row.reference_deg.empty()) {
          std::snprintf(cell, sizeof cell, " [%.2f]", row.reference_deg[s][a]);
          text += cell;
        }
        if (static_cast<int>(a) == r.dominant_axis[s]) {
          std::snprintf(cell, sizeof cell, " (%+.0f %%)", 100.0 * (v / r.baseline_theory_deg[s][a] - 1.0));
          text += cell;
        }
        md << text << " |";
      }
    md << "\n";
  }
  for (const SensitivityRow& row : r.rows)
    if (!row.note.empty() && !row.theory_deg.empty()) md << "\n- " << row.input << " x" << row.factor << ": " << row.note;
  md << "\nLargest effect on the dominant swings, confirmed in the reference:";
  for (std::size_t i = 0; i < r.confirmed.size(); ++i) md << (i ? ", " : " ") << r.confirmed[i];
  md << ".\n";
  return md.str();
}

}  // namespace castor::validation
