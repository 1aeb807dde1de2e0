// Tests plugin/src/control/controllers.cpp with legs other than the beaver's left and right:
// heading_hold finds its pair by name, the hip-bias controllers and the loop's columns take any
// number of legs.
#include "castor/control/controllers.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace castor;
using namespace castor::control;

namespace {

// A proportional controller on the true attitude, so one update gives u = kp (setpoint - y).
ControlSpec proportional(ControllerType type, std::vector<std::string> legs) {
  ControlSpec s;
  s.type = type;
  s.rate_hz = 50.0;
  s.ideal_sensors = true;
  s.cycle_average = false;
  s.setpoint = 0.2;
  s.setpoint_given = true;
  s.pid = PidGains{0.7, 0.0, 0.0, 0.3};
  s.leg_names = std::move(legs);
  return s;
}

SensorReadings attitude(const Vec3& rpy) {
  SensorReadings r;
  r.rpy_rad = rpy;
  return r;
}

}  // namespace

TEST(Controllers, HeadingHoldSteersTheLegsNamedLeftAndRightWhateverTheirOrder) {
  // Heading 0.05 rad below the setpoint 0.2: u = 0.7 * 0.15; the right leg strengthens.
  const double u = 0.7 * (0.2 - 0.05);
  for (const std::vector<std::string>& legs : {std::vector<std::string>{"left", "right"}, {"right", "left"}}) {
    auto c = makeController(proportional(ControllerType::heading_hold, legs), 1.0);
    const GaitModulation m = c->update(0.0, attitude(Vec3(0.0, 0.0, 0.05)));
    ASSERT_EQ(m.numLegs(), 2u);
    const std::size_t right = legs[0] == "right" ? 0 : 1;
    EXPECT_NEAR(m.amplitude_scale[right], 1.0 + u, 1e-12);
    EXPECT_NEAR(m.amplitude_scale[1 - right], 1.0 - u, 1e-12);
  }
  // Legs without a left and right pair: no heading_hold (the loader says so at control.type).
  EXPECT_THROW(
      makeController(proportional(ControllerType::heading_hold, {"front_left", "front_right", "rear_left", "rear_right"}), 1.0),
      std::invalid_argument);
  EXPECT_THROW(makeController(proportional(ControllerType::heading_hold, {"left", "middle", "right"}), 1.0),
               std::invalid_argument);
}

TEST(Controllers, PitchHoldBiasesEveryLegsHipAlike) {
  const std::vector<std::string> legs = {"a", "b", "c", "d", "e"};
  auto c = makeController(proportional(ControllerType::pitch_hold, legs), 1.0);
  const GaitModulation m = c->update(0.0, attitude(Vec3(0.0, 0.1, 0.0)));
  ASSERT_EQ(m.numLegs(), legs.size());
  for (std::size_t k = 0; k < legs.size(); ++k) {
    EXPECT_NEAR(m.hip_bias_rad[k], -0.7 * (0.2 - 0.1), 1e-12) << k;
    EXPECT_EQ(m.amplitude_scale[k], 1.0) << k;
  }
}

TEST(Controllers, TheLoopRecordsEachLegsCommandsUnderItsName) {
  const std::vector<std::string> legs = {"fore", "mid", "aft"};
  EXPECT_EQ(
      ControlLoop::columns(legs),
      (std::vector<std::string>{"cmd_amplitude_fore", "cmd_amplitude_mid", "cmd_amplitude_aft", "cmd_hip_bias_fore_rad",
                                "cmd_hip_bias_mid_rad", "cmd_hip_bias_aft_rad", "cmd_phase_offset_rad", "cmd_frequency_hz"}));
  const ControlSpec spec = proportional(ControllerType::depth_hold, legs);
  ControlLoop loop(spec, makeController(spec, 1.0), 1.0, nullptr);
  ASSERT_EQ(loop.size(), ControlLoop::columns(legs).size());
  SensorReadings r;
  r.depth_m = 0.5;  // 0.3 m deeper than the setpoint: every hip forward by u = 0.7 * 0.3 rad
  loop.advance(0.0, 0.02, r);
  std::vector<double> out(loop.size(), -1.0);
  loop.write(out.data());
  for (std::size_t k = 0; k < legs.size(); ++k) {
    EXPECT_EQ(out[k], 1.0) << k;
    EXPECT_NEAR(out[legs.size() + k], -0.7 * (0.5 - 0.2), 1e-12) << k;
  }
  EXPECT_EQ(out[2 * legs.size()], 0.0);
  EXPECT_EQ(out[2 * legs.size() + 1], 1.0);
}
