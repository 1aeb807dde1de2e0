#include "castor/app/ablation.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "castor/analysis/posture_stats.hpp"
#include "castor/app/paper_figures.hpp"
#include "castor/core/errors.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/theory/theory_simulation.hpp"

namespace castor::app {

namespace {

constexpr double kRad2Deg = 180.0 / M_PI;

const char* gaitName(gait::GaitType t) {
  switch (t) {
    case gait::GaitType::alternate: return "alternate";
    case gait::GaitType::synchronous: return "synchronous";
    case gait::GaitType::phase_offset: return "phase offset";
    case gait::GaitType::per_leg: return "per-leg phases";
    case gait::GaitType::none: return "no gait";
  }
  return "?";
}

scene::Scene theoryScene(const scene::Scene& sc, const AblationVariant& v) {
  scene::Scene out = sc;
  if (v.theory_scene) v.theory_scene(out);
  return out;
}

struct Track {
  Track(const scene::Scene& sc, const AblationVariant& v)
      : scene(theoryScene(sc, v)), sim(scene, v.spec), stats(sc.settle_time_s), comparison(sc.settle_time_s) {
    row.variant = v;
    last = sim.posture(nullptr);
  }
  scene::Scene scene;  // the theory's scene: the reference's, or changed by the variant
  theory::TheorySimulation sim;
  analysis::PostureStats stats;
  analysis::PostureComparison comparison;
  io::PostureSample last;
  AblationRow row;
  bool running = true;
};

}  // namespace

std::vector<AblationVariant> standardAblationVariants() {
  using TS = scene::TheorySpec;
  const TS full;  // the defaults are the theory at full fidelity
  std::vector<AblationVariant> v;
  auto add = [&](std::string name, std::string description, auto change) {
    TS s = full;
    change(s);
    AblationVariant a;
    a.name = std::move(name);
    a.description = std::move(description);
    a.spec = s;
    v.push_back(std::move(a));
  };
  add("full fidelity", "M_RB from the URDF at the current joint angles, legs on the moving body, eta' = J(eta) nu, hydrostatics",
      [](TS&) {});
  add("point-mass limbs (2-1...2-3)",
      "limb inertias about their centres of mass dropped; the shipped URDF's slender limbs carry almost none, so on "
      "the shipped scenes this stays within 0.01 deg of full fidelity by construction",
      [](TS& s) { s.point_masses = true; });
  add("constant diagonal M_RB (3-32)", "the paper's constant diagonal M_RB instead of the robot's composite inertia",
      [](TS& s) { s.mass_matrix = TS::MassMatrix::paper_diagonal; });
  add("constant full M_RB (3-31, as printed)", "the paper's constant full M_RB, as printed",
      [](TS& s) { s.mass_matrix = TS::MassMatrix::paper_full; });
  add("legs on a still base (3-1...3-3)", "leg kinematics see a still base moving forward at v_c0, not the body's motion",
      [](TS& s) { s.body_motion_feedback = false; });
  add("small-angle integration (3-41)", "body-frame velocities integrated straight into posture",
      [](TS& s) { s.kinematics = TS::Kinematics::small_angle; });
  add("one foot point at the web centre (3-20)",
      "one blade element per foot; the shipped scenes already use one (blade_elements = 1), so on them this equals "
      "full fidelity by construction",
      [](TS& s) { s.foot_force_at_centre = true; });
  add("no weight or buoyancy, legs included",
      "no gravity and no buoyancy on any link: the body's (the paper's neutral body) and the legs' too, which the "
      "paper's (3-4), (3-8), (3-9) do contain",
      [](TS& s) { s.hydrostatics = false; });
  add("no limb drag", "the thighs', calves' and forelimbs' cross-flow drag left out (physics.md 4.6)",
      [](TS& s) { s.limb_drag = false; });
  add("no foot added mass", "the webs' added mass normal to the web left out (physics.md 4.6)",
      [](TS& s) { s.foot_added_mass = false; });
  add("no Munk moment", "the hull's added-mass Coriolis wrench left out (physics.md 4.6)", [](TS& s) { s.munk_moment = false; });
  auto five = [](TS& s) {
    s.point_masses = true;
    s.mass_matrix = TS::MassMatrix::paper_diagonal;
    s.body_motion_feedback = false;
    s.kinematics = TS::Kinematics::small_angle;
    s.foot_force_at_centre = true;
  };
  add("paper's 5 simplifications, hydrostatics kept",
      "point-mass limbs, constant diagonal M_RB, legs on a still base, small-angle integration and one foot point "
      "together; hull damping, added mass and hydrostatics kept as in the reference. What the paper's ADAMS-vs-MATLAB "
      "errors are compared against",
      five);
  v.back().compare_with_paper = true;
  add("paper's 5 simplifications, no weight or buoyancy", "the same without weight and buoyancy on any link", [&](TS& s) {
    five(s);
    s.hydrostatics = false;
  });
  add("paper's model term for term (3-36...3-41)",
      "M_RB nu' = tau_shell + tau_hip with the 5 simplifications, no weight or buoyancy, no hull damping, added mass, "
      "limb drag, feet added mass or Munk moment (the paper has none); only the slips of docs/physics.md §5 corrected. Still not "
      "the paper's: the "
      "rigid-body gyroscopic terms stay (the theory balances momentum in world axes)",
      [&](TS& s) {
        five(s);
        s.hydrostatics = false;
        s.limb_drag = false;
        s.foot_added_mass = false;
        s.munk_moment = false;
      });
  v.back().theory_scene = [](scene::Scene& sc) {
    sc.body.damping = hydro::HullDamping{};
    sc.added_mass = false;
  };
  return v;
}

AblationResult runAblation(const scene::Scene& sc, const std::vector<AblationVariant>& variants, const std::atomic<bool>* stop) {
  if (const std::string why = theory::theoryUnsupported(sc); !why.empty()) throw InputError(sc.path, "drive.enabled", why);
  AblationResult res;
  res.scene_path = sc.path;
  res.gait = sc.gait.type;
  res.paper_scene = sc.paper_scene;
  res.paper = paperFigures(sc.gait.type, sc.paper_scene);
  res.settle_s = sc.settle_time_s;
  reference::ReferenceSimulation ref(sc);
  std::vector<std::unique_ptr<Track>> tracks;
  for (const AblationVariant& v : variants) tracks.push_back(std::make_unique<Track>(sc, v));
  analysis::PostureStats ref_stats(sc.settle_time_s);
  io::PostureSample ref_last = ref.posture(nullptr);
  auto record = [&]() {
    const io::PostureSample r = ref.posture(&ref_last);
    ref_last = r;
    ref_stats.add(r);
    for (auto& tr : tracks) {
      if (!tr->running) continue;
      const io::PostureSample s = tr->sim.posture(&tr->last);
      tr->last = s;
      tr->stats.add(s);
      tr->comparison.add(r, s);
    }
  };
  record();
  const std::size_t steps = sc.numSteps(), every = sc.sampleEvery();
  for (std::size_t k = 0; k < steps; ++k) {
    if (stop && stop->load(std::memory_order_relaxed)) {
      res.reference_message = "interrupted at t = " + std::to_string(ref.time()) + " s";
      break;
    }
    ref.step();
    for (auto& tr : tracks) {
      if (!tr->running) continue;
      tr->sim.step();
      const std::string d = tr->sim.divergence();
      if (!d.empty()) {
        tr->row.message = "diverged at t = " + std::to_string(tr->sim.time()) + " s: " + d;
        tr->running = false;
      }
    }
    const std::string d = ref.divergence();
    if (!d.empty()) {
      res.reference_message = "the reference diverged at t = " + std::to_string(ref.time()) + " s: " + d;
      break;
    }
    if ((k + 1) % every == 0) record();
  }
  res.reference_amplitude_rad = {ref_stats.rollAmplitude(), ref_stats.pitchAmplitude(), ref_stats.yawAmplitude()};
  for (auto& tr : tracks) {
    tr->row.comparison = tr->comparison.result();
    tr->row.theory_amplitude_rad = {tr->stats.rollAmplitude(), tr->stats.pitchAmplitude(), tr->stats.yawAmplitude()};
    res.rows.push_back(tr->row);
  }
  return res;
}

std::string ablationMarkdown(const std::vector<AblationResult>& results) {
  std::ostringstream md;
  char cell[64];
  auto header = [&](const char* first_cell) {  // e.g. "| theory variant |"
    md << first_cell;
    for (const AblationResult& r : results)
      for (const char* a : {"roll", "pitch", "yaw"}) md << " " << gaitName(r.gait) << " " << a << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < 3 * results.size(); ++i) md << "---:|";
    md << "\n";
  };
  // The paper's ADAMS-vs-MATLAB maxima measure what its simplifications cost: they are printed
  // only beside the variant that makes those simplifications (docs/physics.md §7).
  auto paperRow = [&]() {
    md << "| *paper, ADAMS vs MATLAB (compare with the row above)* |";
    for (const AblationResult& r : results) {
      for (std::size_t a = 0; a < 3; ++a) {
        if (r.paper)
          std::snprintf(cell, sizeof cell, " *%.2f* |", r.paper->roll_pitch_yaw_deg[a]);
        else
          std::snprintf(cell, sizeof cell, " |");
        md << cell;
      }
    }
    md << "\n";
  };
  auto table = [&](bool rms) {
    header("| theory variant |");
    if (results.empty()) return;
    for (std::size_t v = 0; v < results.front().rows.size(); ++v) {
      md << "| " << results.front().rows[v].variant.name << " |";
      for (const AblationResult& r : results) {
        const AblationRow& row = r.rows[v];
        for (std::size_t a = 0; a < 3; ++a) {
          const analysis::ErrorAccumulator& e = row.comparison.after_settle[a];
          std::snprintf(cell, sizeof cell, " %.2f%s |", (rms ? e.rms() : e.maxAbs()) * kRad2Deg,
                        row.message.empty() ? "" : " (diverged)");
          md << cell;
        }
      }
      md << "\n";
      const bool any_paper_scene =
          std::any_of(results.begin(), results.end(), [](const AblationResult& r) { return r.paper_scene; });
      if (!rms && any_paper_scene && results.front().rows[v].variant.compare_with_paper) paperRow();
    }
  };
  std::ostringstream settle;
  settle << (results.empty() ? 0.0 : results.front().settle_s);
  md << "Maximum |reference - theory| posture error after t = " << settle.str() << " s, degrees:\n\n";
  table(false);
  md << "\nRMS posture error after t = " << settle.str() << " s, degrees:\n\n";
  table(true);
  md << "\nPeak-to-peak amplitude after t = " << settle.str() << " s, degrees (reference, then each variant):\n\n";
  header("| |");
  md << "| reference |";
  for (const AblationResult& r : results)
    for (double a : r.reference_amplitude_rad) {
      std::snprintf(cell, sizeof cell, " %.2f |", a * kRad2Deg);
      md << cell;
    }
  md << "\n";
  if (!results.empty())
    for (std::size_t v = 0; v < results.front().rows.size(); ++v) {
      md << "| " << results.front().rows[v].variant.name << " |";
      for (const AblationResult& r : results)
        for (double a : r.rows[v].theory_amplitude_rad) {
          std::snprintf(cell, sizeof cell, " %.2f |", a * kRad2Deg);
          md << cell;
        }
      md << "\n";
    }
  md << "\nVariants:\n\n";
  if (!results.empty())
    for (const AblationRow& row : results.front().rows)
      md << "- **" << row.variant.name << "**: " << row.variant.description << "\n";
  md << "\nScenes:";
  for (const AblationResult& r : results) {
    md << " `" << std::filesystem::path(r.scene_path).filename().string() << "` (" << gaitName(r.gait) << ")";
    if (!r.reference_message.empty()) md << " [" << r.reference_message << "]";
  }
  md << ".\n";
  bool first_divergence = true;
  for (const AblationResult& r : results)
    for (const AblationRow& row : r.rows)
      if (!row.message.empty()) {
        if (first_divergence) md << "\n";
        first_divergence = false;
        md << "- " << gaitName(r.gait) << ", " << row.variant.name << ": " << row.message << "\n";
      }
  return md.str();
}

}  // namespace castor::app
