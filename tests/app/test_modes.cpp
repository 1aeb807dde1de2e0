// Tests plugin/src/app/modes.cpp (castor modes): on a lone hull without damping the measured roll
// and pitch periods are the closed-form pendulum periods of castor validate's decay cases, with no
// decay; with linear damping the damping ratio is the closed form's; both simulators agree.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "castor/app/modes.hpp"
#include "castor/core/errors.hpp"
#include "hull_scene.hpp"

namespace castor::validation {

namespace {

HullSpec hull() {
  HullSpec h;
  h.added_mass = true;
  h.added << 0.89, 1.59, 3.77, 0.0017, 0.0067, 0.0011;
  h.centre_of_buoyancy_B = Vec3(0, 0, 0.03);
  return h;
}

std::string dir(const std::string& tag) { return (std::filesystem::temp_directory_path() / ("castor_modes_" + tag)).string(); }

}  // namespace

TEST(Modes, LoneHullHasThePendulumPeriodsAndNoDecay) {
  const HullSpec h = hull();
  const scene::Scene sc = hullScene(h, dir("undamped"));
  app::ModesOptions o;
  o.duration_s = 8.0;
  const app::ModesReport r = app::measureModes(sc, o);
  const double kDeg = M_PI / 180.0, a = o.angle_deg * kDeg;
  EXPECT_NEAR(r.metacentric_height_m, 0.03, 1e-12);
  ASSERT_EQ(r.simulators.size(), 2u);
  for (const app::SimulatorModes& sm : r.simulators)
    for (int axis = 0; axis < 2; ++axis) {
      const app::ModeEstimate& m = sm.modes[static_cast<std::size_t>(axis)];
      const double I = h.inertia_kgm2[axis] + h.added[3 + axis];
      const double T = 2.0 * M_PI * std::sqrt(I / (h.mass_kg * 9.81 * 0.03)) * (1.0 + a * a / 16.0);
      EXPECT_NEAR(m.natural_period_s, T, 0.005 * T) << sm.simulator << " " << m.axis;
      EXPECT_NEAR(m.damping_ratio, 0.0, 2e-3) << sm.simulator << " " << m.axis;
      EXPECT_GE(m.extrema, 10) << sm.simulator << " " << m.axis;
    }
}

TEST(Modes, LinearDampingGivesTheClosedFormDampingRatio) {
  HullSpec h = hull();
  h.body_forces = true;
  h.damping_linear << 0, 0, 0, 0.03, 0.05, 0.08;
  const scene::Scene sc = hullScene(h, dir("damped"));
  const app::ModesReport r = app::measureModes(sc);
  for (const app::SimulatorModes& sm : r.simulators) {
    for (int axis = 0; axis < 2; ++axis) {
      const app::ModeEstimate& m = sm.modes[static_cast<std::size_t>(axis)];
      const double I = h.inertia_kgm2[axis] + h.added[3 + axis];
      const double k = h.mass_kg * 9.81 * 0.03;
      const double zeta = h.damping_linear[3 + axis] / (2.0 * std::sqrt(k * I));
      EXPECT_NEAR(m.damping_ratio, zeta, 0.01 * zeta) << sm.simulator << " " << m.axis;
      EXPECT_NEAR(m.natural_period_s, 2.0 * M_PI * std::sqrt(I / k), 0.005 * 2.0 * M_PI * std::sqrt(I / k)) << sm.simulator;
    }
    // Yaw: no restoring moment; the rate decays as exp(-t d / (I + A)).
    const app::ModeEstimate& yaw = sm.modes[2];
    EXPECT_FALSE(yaw.oscillatory);
    const double tau = (h.inertia_kgm2[2] + h.added[5]) / h.damping_linear[5];
    EXPECT_NEAR(yaw.decay_time_s, tau, 0.01 * tau) << sm.simulator;
  }
}

TEST(Modes, AHeldBodyIsAnInputError) {
  scene::Scene sc = hullScene(hull(), dir("held"));
  sc.fixed_base = true;
  EXPECT_THROW(app::measureModes(sc), InputError);
}

}  // namespace castor::validation
