// Validation against castor's own shipped CFD (docs/cfd.md §4; no CFD runs here): the added mass
// and added inertia the shipped hull carries (scenes/beaver.toml's [body] added_mass), as the
// reference simulator applies them, against the in-phase force OpenFOAM found on the hull
// oscillated in still water (data/cfd/results/validation/cfd.json, written by `castor cfd
// data/cfd/studies/validation.toml`). The castor side is the limbless hull: towed from rest by a
// force in surge, sway and heave, where without damping (m + A) a = F; released tilted in roll and
// pitch, where T = 2 pi sqrt((I + A) / (m g h)). Each gives castor's effective A to set beside the CFD's.

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cases.hpp"
#include "castor/core/errors.hpp"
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
std::map<int, CfdAdded> shippedCfdAddedMass(const std::string& source_dir) {
  const std::string path = source_dir + "/data/cfd/results/validation/cfd.json";
  std::ifstream in(path);
  if (!in)
    throw InputError(path, "", "cannot open the shipped CFD report (castor cfd data/cfd/studies/validation.toml writes it)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, "", std::string("is not JSON: ") + e.what());
  }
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

}  // namespace

std::vector<Case> cfdDataCases() {
  return {{"hull_added_mass_cfd",
           "shipped hull's added mass and inertia as applied vs castor's own CFD of the hull oscillated in still water", true,
           hullAddedMassCfd}};
}

}  // namespace castor::validation
