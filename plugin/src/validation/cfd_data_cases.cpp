// Validation against castor's own shipped CFD (docs/cfd.md; no CFD runs here):
// - hull_added_mass_cfd: the added mass and added inertia the shipped hull carries, as the
//   reference simulator applies them, against the in-phase force OpenFOAM found on the hull
//   oscillated in still water (data/cfd/results/validation/cfd.json). The castor side is the
//   limbless hull: towed from rest by a force in surge, sway and heave, where without damping
//   (m + A) a = F; released tilted in roll and pitch, where T = 2 pi sqrt((I + A) / (m g h)).
// - hull_drag_cfd: the shipped hull's drag as the reference simulator applies it, F = -(m + A) dv/dt
//   of the limbless hull coasting from each speed of the CFD's straight-ahead cases, against their
//   drag (data/cfd/results/hull/cfd.json). A calibration check: the shipped fit was fitted to
//   these points; it shows the coefficients file reaches the simulator and how well two terms
//   carry seven speeds.
// - web_history_cfd: the shipped feet's law on the motions the web's fit held out, against the
//   CFD's force histories there (data/cfd/results/web/): a validation, those motions never
//   entered the fit.

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cases.hpp"
#include "castor/cfd/history_comparison.hpp"
#include "castor/cfd/study.hpp"
#include "castor/cfd/web_law.hpp"
#include "castor/cfd/web_trajectory.hpp"
#include "castor/core/errors.hpp"
#include "castor/io/csv_reader.hpp"
#include "castor/scene/scene_loader.hpp"
#include "hull_scene.hpp"
#include "signals.hpp"

namespace castor::validation {

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

struct CfdAdded {
  double added = 0.0;  // the whole in-phase force's: pressure and shear
  std::string case_id;
};

// The hull oscillations' added mass and inertia per dof, from the shipped validation report.
nlohmann::json readReport(const std::string& path, const std::string& study) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the shipped CFD report (castor cfd " + study + " writes it)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, "", std::string("is not JSON: ") + e.what());
  }
}

std::map<int, CfdAdded> shippedCfdAddedMass(const std::string& source_dir) {
  const std::string path = source_dir + "/data/cfd/results/validation/cfd.json";
  const nlohmann::json j = readReport(path, "data/cfd/studies/validation.toml");
  std::map<int, CfdAdded> out;
  for (const auto& g : j.value("groups", nlohmann::json::array())) {
    if (g.value("kind", "") != "hull_oscillation") continue;
    for (const auto& r : g.value("runs", nlohmann::json::array())) {
      for (int d = 0; d < 6; ++d)
        if (r.value("dof", "") == kDof[d] && r.contains("added") && r["added"].is_number())
          out[d] = {r["added"].get<double>(), r.value("case", "")};
    }
  }
  if (out.empty()) throw InputError(path, "groups", "has no hull_oscillation runs with an added mass");
  return out;
}

Vec6 shippedAddedMass(const std::string& source_dir) {
  return scene::loadScene(source_dir + "/scenes/beaver.toml").body.added_mass;
}

std::string source(const CfdAdded& c, const std::string& castor_side) {
  return "OpenFOAM (castor cfd, laminar, grid level 1, 1 Hz) case " + c.case_id +
         " in data/cfd/results/validation/cfd.json, the in-phase force's added mass; castor: " + castor_side;
}

std::vector<Row> hullAddedMassCfd(const CaseContext& ctx) {
  const std::map<int, CfdAdded> cfd = shippedCfdAddedMass(ctx.source_dir);
  const Vec6 shipped = shippedAddedMass(ctx.source_dir);
  const Vec6 applied = ctx.corrupt ? Vec6(0.5 * shipped) : shipped;
  std::vector<Row> rows;
  // Translations: towed from rest by F along the axis, no damping, no gravity: v = F t / (m + A).
  for (int d = 0; d < 3; ++d) {
    if (!cfd.count(d)) continue;
    HullSpec h;
    h.gravity_W = Vec3::Zero();
    h.buoyancy = false;
    h.added_mass = true;
    h.added = applied;
    const double F = 0.5;
    h.tow_force_B[d] = F;
    h.duration_s = 0.2;
    const std::string dir = ctx.work_dir + "/" + kDof[d];
    const Recording rec = record(hullScene(h, dir));
    const double a = rec.s.back().v_B[d] / rec.t.back();
    const double A = F / a - h.mass_kg;
    const double ref = cfd.at(d).added;
    rows.push_back(
        {"", std::string(kDof[d]) + " added mass, kg", A, ref, 0.10 * ref,
         source(cfd.at(d), "F / a - m of the limbless hull towed from rest by 0.5 N with scenes/beaver.toml's added mass")});
  }
  // Rotations: released 2 deg tilted, neutrally buoyant with the centre of buoyancy 30 mm above the
  // centre of mass, no damping: A = (T / (2 pi f(a)))^2 m g h - I.
  for (int d = 3; d < 5; ++d) {
    if (!cfd.count(d)) continue;
    HullSpec h;
    h.added_mass = true;
    h.added = applied;
    const double a0_deg = 2.0, hcb = 0.03;
    h.centre_of_buoyancy_B = Vec3(0, 0, hcb);
    h.initial_rpy_deg = d == 3 ? Vec3(a0_deg, 0, 0) : Vec3(0, a0_deg, 0);
    const double I = h.inertia_kgm2[d - 3], k = h.mass_kg * 9.81 * hcb;
    h.duration_s = 5.0 * 2.0 * kPi * std::sqrt((I + 2.0 * shipped[d]) / k);
    const std::string dir = ctx.work_dir + "/" + kDof[d];
    const Recording rec = record(hullScene(h, dir));
    const double T = meanPeriod(rec.t, d == 3 ? rec.roll() : rec.pitch()) / amplitudeFactor(a0_deg * kPi / 180.0);
    const double A = std::pow(T / (2.0 * kPi), 2) * k - I;
    const double ref = cfd.at(d).added;
    std::ostringstream side;
    side << "(T / 2 pi)^2 m g h - I from the free " << kDof[d] << " period of the limbless hull (I = " << I
         << " kg m^2, m g h = " << k << " N m, released at 2 deg) with scenes/beaver.toml's added inertia";
    rows.push_back({"", std::string(kDof[d]) + " added inertia, kg m^2", A, ref, 0.10 * ref, source(cfd.at(d), side.str())});
  }
  return rows;
}

// The straight-ahead cases' drag, from the hull report's fit points.
struct CfdDrag {
  double speed_mps = 0.0, drag_N = 0.0;
  std::string case_id;
};

std::vector<CfdDrag> shippedCfdDrag(const std::string& source_dir) {
  const std::string path = source_dir + "/data/cfd/results/hull/cfd.json";
  const nlohmann::json j = readReport(path, "data/cfd/studies/hull.toml");
  std::vector<CfdDrag> out;
  for (const auto& g : j.value("groups", nlohmann::json::array())) {
    if (g.value("kind", "") != "hull" || !g.contains("fit") || !g["fit"].is_object()) continue;
    for (const auto& p : g["fit"].value("points", nlohmann::json::array()))
      out.push_back({p.at("speed_mps").get<double>(), p.at("drag_N").get<double>(), p.value("case", "")});
  }
  if (out.empty()) throw InputError(path, "groups", "has no hull group with a straight-ahead fit");
  return out;
}

std::vector<Row> hullDragCfd(const CaseContext& ctx) {
  const scene::Scene shipped = scene::loadScene(ctx.source_dir + "/scenes/beaver.toml");
  std::vector<Row> rows;
  for (const CfdDrag& c : shippedCfdDrag(ctx.source_dir)) {
    HullSpec h;
    h.gravity_W = Vec3::Zero();
    h.buoyancy = false;
    h.body_forces = true;
    h.cfd_x = shipped.body.cfd.x;
    if (ctx.corrupt) h.cfd_x = {0.0, 0.0, 11.2};  // the paper's quadratic term: a flat disc's drag
    h.added_mass = true;
    h.added = shipped.body.added_mass;
    h.initial_velocity_W = Vec3(c.speed_mps, 0.0, 0.0);
    h.duration_s = 0.01;  // dv/dt over 10 ms, where the speed falls by 0.1 % at most
    std::ostringstream dir;
    dir << ctx.work_dir << "/u" << c.speed_mps;
    const Recording rec = record(hullScene(h, dir.str()));
    const double dvdt = (rec.s.back().v_B.x() - rec.s.front().v_B.x()) / (rec.t.back() - rec.t.front());
    const double drag = -(h.mass_kg + h.added[0]) * dvdt;
    std::ostringstream q, src;
    q << "hull drag at " << c.speed_mps << " m/s, N";
    src << "OpenFOAM (castor cfd, k-omega SST, grid level 1) case " << c.case_id
        << " in data/cfd/results/hull/cfd.json; castor: -(m + A_x) dv/dt of the limbless hull coasting from that speed "
           "with scenes/beaver.toml's hull coefficients (a calibration check: the fit was fitted to these points)";
    rows.push_back({"", q.str(), drag, c.drag_N, 0.15 * c.drag_N, src.str()});
  }
  return rows;
}

// The web's history CSV of the shipped report: the CFD's forces over the analysed cycle.
struct WebHistory {
  std::vector<double> t_s, fx_N, fz_N, my_hip_Nm;
};

WebHistory readWebHistory(const std::string& path) {
  const io::CsvTable csv = io::readCsv(path);
  const std::size_t ct = csv.requireColumn("time_s"), cx = csv.requireColumn("cfd_fx_N"), cz = csv.requireColumn("cfd_fz_N"),
                    cm = csv.requireColumn("cfd_my_hip_Nm");
  WebHistory h;
  for (std::size_t i = 0; i < csv.numRows(); ++i) {
    h.t_s.push_back(csv.at(i, ct));
    h.fx_N.push_back(csv.at(i, cx));
    h.fz_N.push_back(csv.at(i, cz));
    h.my_hip_Nm.push_back(csv.at(i, cm));
  }
  if (h.t_s.size() < 2) throw InputError(path, "", "has fewer than two rows of the web's force history");
  return h;
}

std::vector<Row> webHistoryCfd(const CaseContext& ctx) {
  const std::string study_path = ctx.source_dir + "/data/cfd/studies/web.toml";
  const cfd::Study study = cfd::loadStudy(study_path);
  const scene::Scene shipped = scene::loadScene(ctx.source_dir + "/scenes/beaver.toml");
  std::vector<Row> rows;
  for (const cfd::StudyGroup& g : study.groups) {
    if (g.kind != cfd::GroupKind::web || g.role != cfd::WebRole::hold_out) continue;
    for (std::size_t idx : g.cases) {
      const cfd::CfdCase& c = study.cases[idx];
      const cfd::TabulatedMotion& m = *c.tabulated;
      // The motion's gait with the shipped feet's law (the study's scenes keep the law it was fitted toward).
      scene::Scene sc = scene::loadScene(m.scene_path);
      for (scene::FootSpec& f : sc.feet) {
        f.coefficients = hydro::CoefficientLaw{};  // the two-dimensional flat plate, C_N = 2 sin(alpha)
        if (ctx.corrupt) continue;
        bool found = false;
        for (const scene::FootSpec& s : shipped.feet)
          if (s.link == f.link) f.coefficients = s.coefficients, found = true;
        if (!found)
          throw InputError(m.scene_path, "feet",
                           "has a foot (robot link " + std::to_string(f.link) + ") scenes/beaver.toml has not");
      }
      const std::string csv = ctx.source_dir + "/data/cfd/results/web/web_" + c.id + ".csv";
      const WebHistory h = readWebHistory(csv);
      std::vector<double> law[3];
      for (double t : h.t_s) {
        const cfd::WebLawLoad l = cfd::castorWebLoad(sc, m.foot_index, cfd::webPoseAt(sc, m.foot_index, m.start_s + t),
                                                     c.speed_mps(), cfd::WebArea::extended);
        law[0].push_back(l.force_B_N.x());
        law[1].push_back(l.force_B_N.z());
        law[2].push_back(l.moment_hip_B_Nm.y());
      }
      const std::vector<double>* cfd_hist[3] = {&h.fx_N, &h.fz_N, &h.my_hip_Nm};
      const char* names[3] = {"thrust F_x", "vertical F_z", "hip moment M_y"};
      for (int q = 0; q < 3; ++q) {
        const cfd::ComponentComparison cc = cfd::compareComponent(*cfd_hist[q], law[q]);
        std::ostringstream qty, src;
        qty << c.id << ": " << names[q] << " normalized RMS error";
        src << "OpenFOAM (castor cfd, laminar, grid level 1) web history " << csv.substr(ctx.source_dir.size() + 1)
            << ", a motion the fit of data/foot_coefficients/web_cfd.csv held out; castor: the shipped feet's law "
               "(lift, drag, the webs' whole added mass) on the same motion, extended web; error by the CFD's range";
        rows.push_back({"", qty.str(), cc.nrmse, 0.0, 0.12, src.str()});
      }
    }
  }
  if (rows.empty()) throw InputError(study_path, "web", "has no held-out web motion");
  return rows;
}

}  // namespace

std::vector<Case> cfdDataCases() {
  return {
      {"hull_added_mass_cfd",
       "shipped hull's added mass and inertia as applied vs castor's own CFD of the hull oscillated in still water", true,
       hullAddedMassCfd},
      {"hull_drag_cfd", "shipped hull's drag as applied vs castor's own CFD straight ahead (calibration check)", true,
       hullDragCfd},
      {"web_history_cfd", "shipped feet's law vs castor's own CFD of the web on motions its fit held out", true, webHistoryCfd}};
}

}  // namespace castor::validation
