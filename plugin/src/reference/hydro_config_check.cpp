#include <cmath>
#include <string>

#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/reference/hydro_plugin.hpp"

namespace castor::reference {

namespace {

// Values checked against others are shown to ten digits, where a near miss still shows.
constexpr int kDigits = 10;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError("", "HydroPlugin: config." + where, what);
}

void checkLink(int link, std::size_t n, const std::string& where) {
  if (link < 0 || static_cast<std::size_t>(link) >= n)
    fail(where, "is " + std::to_string(link) + "; the robot's model links are 0 (the body) to " + std::to_string(n - 1));
}

}  // namespace

void checkHydroConfig(const BulletRobot& robot, const HydroConfig& cfg) {
  const std::size_t n = robot.model().links.size();
  if (!(std::isfinite(cfg.density_kgm3) && cfg.density_kgm3 > 0.0))
    fail("density_kgm3", "is " + numberText(cfg.density_kgm3, kDigits) + "; expected a positive density in kg/m^3");
  if (!cfg.gravity_W.allFinite()) fail("gravity_W", "is not finite");
  for (std::size_t k = 0; k < cfg.feet.size(); ++k) {
    const HydroConfig::Foot& f = cfg.feet[k];
    const std::string at = "feet[" + std::to_string(k) + "]";
    checkLink(f.link, n, at + ".link");
    if (!f.area_m2) fail(at + ".area_m2", "is empty; expected the web area as a function of time");
    if (std::abs(f.geometry_L.normal_L.norm() - 1.0) > 1e-6)
      fail(at + ".geometry_L.normal_L",
           "has length " + numberText(f.geometry_L.normal_L.norm(), kDigits) + "; expected a unit vector");
    if (f.geometry_L.blade_elements < 1)
      fail(at + ".geometry_L.blade_elements", "is " + std::to_string(f.geometry_L.blade_elements) + "; expected >= 1");
  }
  for (std::size_t k = 0; k < cfg.buoyancy.size(); ++k) {
    const std::string at = "buoyancy[" + std::to_string(k) + "]";
    checkLink(cfg.buoyancy[k].link, n, at + ".link");
    if (!(std::isfinite(cfg.buoyancy[k].volume_m3) && cfg.buoyancy[k].volume_m3 >= 0.0))
      fail(at + ".volume_m3", "is " + numberText(cfg.buoyancy[k].volume_m3, kDigits) + "; expected a volume >= 0 in m^3");
  }
  // The plugin cancels the weight of the folded added mass, so that mass must be in the robot.
  const double m_fold = cfg.added_mass.folded_mass_kg;
  const Mat3 I_fold = cfg.foldedBodyInertia_L();
  if (std::abs(m_fold - robot.foldedBodyMass_kg()) > 1e-12 * std::max(1.0, m_fold) ||
      (I_fold - robot.foldedBodyInertia_L()).norm() > 1e-12 * std::max(1.0, I_fold.norm()))
    fail("added_mass", "folds " + numberText(m_fold, kDigits) +
                           " kg of added mass into the body, but the BulletRobot was built with " +
                           numberText(robot.foldedBodyMass_kg(), kDigits) +
                           " kg (and the folded inertia must match too); build it with BulletRobot(model, fixed_base, T_W_root, "
                           "config.added_mass.folded_mass_kg, config.foldedBodyInertia_L()), or use "
                           "castor::addToWorld, which does");
}

}  // namespace castor::reference
