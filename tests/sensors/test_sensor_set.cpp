// Tests of plugin/src/sensors/sensor_set.cpp and plugin/src/analysis/joint_power.cpp: the body's
// motion over a step, the set's columns and zero-order hold, joint power and the cost of transport.
#include <gtest/gtest.h>

#include <cmath>

#include "castor/analysis/joint_power.hpp"
#include "castor/sensors/sensor_set.hpp"

namespace castor {
namespace {

const Vec3 kG_W(0.0, 0.0, -9.81);

TEST(SensorSet, MotionOverAStepIsTheVelocityDifferenceOverDt) {
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const sensors::BodyMotion m =
      sensors::motionOverStep(R, Vec3(1, 2, 3), Vec3(1.001, 2.0, 2.998), Vec3(0.1, 0, 0), Vec3(0.1, 0.002, 0), 0.001);
  EXPECT_NEAR((m.a_Bo_W - Vec3(1.0, 0.0, -2.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((R * m.omega_B - Vec3(0.1, 0.002, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((R * m.alpha_B - Vec3(0.0, 2.0, 0.0)).norm(), 0.0, 1e-9);
}

TEST(SensorSet, ColumnsFollowTheMountedSensors) {
  sensors::SensorSetSpec spec;
  EXPECT_TRUE(sensors::SensorSet::columns(spec).empty());
  EXPECT_FALSE(spec.any());
  spec.depth = sensors::DepthSpec{};
  EXPECT_EQ(sensors::SensorSet::columns(spec), std::vector<std::string>{"depth_m"});
  spec.imu = sensors::ImuSpec{};
  const std::vector<std::string> all = {"imu_gyro_x_radps", "imu_gyro_y_radps", "imu_gyro_z_radps", "imu_acc_x_mps2",
                                        "imu_acc_y_mps2",   "imu_acc_z_mps2",   "depth_m"};
  EXPECT_EQ(sensors::SensorSet::columns(spec), all);
  EXPECT_EQ(sensors::SensorSet(spec, kG_W).size(), 7u);
}

TEST(SensorSet, ReadingsAreHeldBetweenSamplesAtEachSensorsOwnRate) {
  sensors::SensorSetSpec spec;
  spec.imu = sensors::ImuSpec{};
  spec.imu->rate_hz = 100.0;  // noise-free
  spec.depth = sensors::DepthSpec{};
  spec.depth->rate_hz = 10.0;
  spec.depth->p_BoS_B = Vec3(0.1, 0.0, 0.0);
  sensors::SensorSet set(spec, kG_W);
  double out[7];
  const double dt = 0.001;
  for (int n = 0; n <= 250; ++n) {
    const double t = n * dt;
    sensors::BodyMotion m;
    m.omega_B = Vec3(0.0, 0.0, t);   // yaw rate ramps: each gyro sample shows when it was taken
    const Vec3 p_WBo(0.0, 0.0, -t);  // sinking: depth = t
    const bool due = set.due(t);
    EXPECT_EQ(due, n % 10 == 0) << t;
    set.sample(t, p_WBo, m);
    set.write(out);
    EXPECT_DOUBLE_EQ(out[2], std::floor(n / 10) * 10 * dt) << t;      // 100 Hz
    EXPECT_NEAR(out[6], std::floor(n / 100) * 100 * dt, 1e-15) << t;  // 10 Hz
    EXPECT_NEAR(out[5], 9.81, 1e-12);                                 // at rest: +g up
  }
}

TEST(JointPower, PowerIsTorqueTimesRateAndItsMeansStartAtTheSettleTime) {
  Eigen::VectorXd tau(2), qd(2);
  tau << 2.0, -1.0;
  qd << 0.5, 3.0;
  const Eigen::VectorXd p = analysis::jointPower_W(tau, qd);
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[1], -3.0);
  analysis::JointPowerStats s(1.0);
  s.add(0.5, Eigen::VectorXd::Constant(2, 100.0));  // before the settle time: left out
  s.add(1.0, p);                                    // net -2, positive 1
  Eigen::VectorXd p2(2);
  p2 << 4.0, 2.0;
  s.add(1.5, p2);  // net 6, positive 6
  EXPECT_EQ(s.count(), 2u);
  EXPECT_DOUBLE_EQ(s.meanNet_W(), 2.0);
  EXPECT_DOUBLE_EQ(s.meanPositive_W(), 3.5);
}

TEST(JointPower, CostOfTransportIsPositivePowerOverWeightTimesSpeed) {
  const std::optional<double> cot = analysis::costOfTransport(3.0, 2.0, 9.81, 0.5);
  ASSERT_TRUE(cot.has_value());
  EXPECT_DOUBLE_EQ(*cot, 3.0 / (2.0 * 9.81 * 0.5));
  EXPECT_FALSE(analysis::costOfTransport(3.0, 2.0, 9.81, 0.0).has_value());
  EXPECT_FALSE(analysis::costOfTransport(3.0, 2.0, 9.81, -0.1).has_value());
  EXPECT_FALSE(analysis::costOfTransport(3.0, 2.0, 0.0, 0.1).has_value());
}

}  // namespace
}  // namespace castor
