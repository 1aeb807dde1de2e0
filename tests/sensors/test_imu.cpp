// Tests of plugin/src/sensors/imu.cpp and noise.cpp: the IMU's readings against a numerical
// differentiation of the sensor point's trajectory, and the noise's statistics and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "castor/sensors/imu.hpp"

namespace castor::sensors {
namespace {

const Vec3 kG_W(0.0, 0.0, -9.81);

// A body that translates, accelerates and turns about a wandering axis: analytic pose only.
Vec3 bodyOrigin_W(double t) { return Vec3(0.3 * t + 0.05 * t * t, -0.2 * std::sin(1.3 * t), 0.1 * std::cos(0.7 * t)); }
Mat3 bodyRotation_WB(double t) {
  return (Eigen::AngleAxisd(0.4 * std::sin(0.9 * t), Vec3::UnitZ()) * Eigen::AngleAxisd(0.3 * t, Vec3::UnitY()) *
          Eigen::AngleAxisd(0.25 * std::cos(1.1 * t), Vec3::UnitX()))
      .toRotationMatrix();
}
// omega_B from R^T R' (central difference), the skew matrix's axial vector.
Vec3 omega_B(double t, double h) {
  const Mat3 S = bodyRotation_WB(t).transpose() * (bodyRotation_WB(t + h) - bodyRotation_WB(t - h)) / (2 * h);
  return Vec3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1)) / 2.0;
}

TEST(Imu, AccelerometerReadsSpecificForceOfATurningAcceleratingBodyWithItsLeverArm) {
  ImuMount mount;
  mount.p_BoS_B = Vec3(0.07, -0.03, 0.045);
  mount.R_BS = (Eigen::AngleAxisd(0.6, Vec3(1, 2, -1).normalized())).toRotationMatrix();
  for (double t : {0.4, 1.7, 3.1}) {
    const double h = 1e-4;
    BodyMotion b;
    b.R_WB = bodyRotation_WB(t);
    b.a_Bo_W = (bodyOrigin_W(t + h) - 2 * bodyOrigin_W(t) + bodyOrigin_W(t - h)) / (h * h);
    b.omega_B = omega_B(t, 1e-6);
    b.alpha_B = (omega_B(t + h, 1e-6) - omega_B(t - h, 1e-6)) / (2 * h);
    const ImuReading r = idealImuReading(mount, b, kG_W);
    // Independent reference: the sensor point's world position differentiated twice.
    auto p_S_W = [&](double s) { return Vec3(bodyOrigin_W(s) + bodyRotation_WB(s) * mount.p_BoS_B); };
    const Vec3 a_S_W = (p_S_W(t + h) - 2 * p_S_W(t) + p_S_W(t - h)) / (h * h);
    const Mat3 R_WS = b.R_WB * mount.R_BS;
    const Vec3 expected_f_S = R_WS.transpose() * (a_S_W - kG_W);
    EXPECT_LT((r.specific_force_mps2_S - expected_f_S).norm(), 1e-5 * expected_f_S.norm()) << "t = " << t;
    EXPECT_LT((r.gyro_radps_S - mount.R_BS.transpose() * b.omega_B).norm(), 1e-14);
    // The lever arm matters here: without it the reading is off by far more than the tolerance.
    ImuMount at_origin = mount;
    at_origin.p_BoS_B.setZero();
    EXPECT_GT((idealImuReading(at_origin, b, kG_W).specific_force_mps2_S - expected_f_S).norm(), 1e-3);
  }
}

TEST(Imu, AtRestReadsPlusGAlongTheWorldsUpAndNoRate) {
  ImuMount mount;
  mount.p_BoS_B = Vec3(0.1, 0.02, -0.03);
  BodyMotion b;
  b.R_WB = Eigen::AngleAxisd(0.3, Vec3(0.2, 1, 0.4).normalized()).toRotationMatrix();
  const ImuReading r = idealImuReading(mount, b, kG_W);
  EXPECT_LT((b.R_WB * mount.R_BS * r.specific_force_mps2_S - Vec3(0, 0, 9.81)).norm(), 1e-12);
  EXPECT_EQ(r.gyro_radps_S, Vec3::Zero());
}

TEST(Imu, CentripetalReadingOfASpinningBodyIsOmegaSquaredR) {
  ImuMount mount;
  mount.p_BoS_B = Vec3(0.12, 0.0, 0.0);
  BodyMotion b;
  b.omega_B = Vec3(0, 0, 2.5);
  b.alpha_B = Vec3(0, 0, 0.8);
  const ImuReading r = idealImuReading(mount, b, kG_W);
  EXPECT_NEAR(r.specific_force_mps2_S.x(), -2.5 * 2.5 * 0.12, 1e-12);  // towards the axis
  EXPECT_NEAR(r.specific_force_mps2_S.y(), 0.8 * 0.12, 1e-12);         // tangential
  EXPECT_NEAR(r.specific_force_mps2_S.z(), 9.81, 1e-12);
}

TEST(Imu, WhiteNoiseHasTheConfiguredDensity) {
  AxisNoiseSpec spec;
  spec.density = 0.0023;  // units/sqrt(Hz)
  const double rate = 250.0;
  AxisNoise n(spec, rate, 77);
  const int N = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < N; ++i) {
    const double x = n.next();
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / N, sd = std::sqrt(sum2 / N - mean * mean);
  // The standard error of a standard deviation from N samples is sd / sqrt(2N) (0.16 % here).
  EXPECT_NEAR(sd / (spec.density * std::sqrt(rate)), 1.0, 0.01);
  EXPECT_NEAR(mean, 0.0, 4 * sd / std::sqrt(N));
}

TEST(Imu, BiasIsStationaryWithItsCorrelationTime) {
  AxisNoiseSpec spec;
  spec.bias_instability = 0.004;
  spec.bias_time_s = 0.5;
  const double rate = 100.0;  // 50 samples per correlation time
  AxisNoise n(spec, rate, 5);
  const int N = 400000;
  std::vector<double> b(N);
  for (int i = 0; i < N; ++i) b[static_cast<std::size_t>(i)] = n.next();  // no white part: the bias alone
  double s2 = 0, lag = 0;
  for (int i = 0; i < N; ++i) s2 += b[static_cast<std::size_t>(i)] * b[static_cast<std::size_t>(i)];
  const int k = 50;  // one correlation time
  for (int i = 0; i + k < N; ++i) lag += b[static_cast<std::size_t>(i)] * b[static_cast<std::size_t>(i + k)];
  const double var = s2 / N, rho = (lag / (N - k)) / var;
  // 8000 correlation times in the record: a few per cent of sampling error.
  EXPECT_NEAR(std::sqrt(var) / spec.bias_instability, 1.0, 0.06);
  EXPECT_NEAR(rho, std::exp(-1.0), 0.05);
}

TEST(Imu, SameSeedSameSamplesAndHeldBetweenSamples) {
  ImuSpec spec;
  spec.rate_hz = 50.0;
  spec.gyro.density = 1e-3;
  spec.accel.density = 2e-3;
  spec.accel.bias_instability = 1e-3;
  spec.seed = 42;
  Imu a(spec), b(spec);
  spec.seed = 43;
  Imu c(spec);
  BodyMotion m;
  int differs = 0, changes = 0;
  ImuReading prev;
  for (int k = 0; k < 1000; ++k) {  // 1 kHz steps, 20 steps per sample
    const double t = k * 1e-3;
    const ImuReading ra = a.sample(t, m, kG_W), rb = b.sample(t, m, kG_W), rc = c.sample(t, m, kG_W);
    EXPECT_EQ(ra.gyro_radps_S, rb.gyro_radps_S);
    EXPECT_EQ(ra.specific_force_mps2_S, rb.specific_force_mps2_S);
    if (ra.gyro_radps_S != rc.gyro_radps_S) ++differs;
    if (k > 0 && ra.gyro_radps_S != prev.gyro_radps_S) ++changes;
    prev = ra;
  }
  EXPECT_EQ(changes, 49);  // a new sample every 20 ms over 1 s, after the first at t = 0
  EXPECT_GT(differs, 900);
}

TEST(Depth, ReadsTheMountPointsDepthBelowTheSurface) {
  DepthSpec spec;
  spec.p_BoS_B = Vec3(0.0, 0.0, 0.05);
  spec.surface_z_m = 0.5;
  DepthSensor d(spec);
  // Rolled 90 degrees: body z points along world -y, so the mount point is at the origin's height.
  const Mat3 R_WB = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();
  EXPECT_NEAR(d.sample(0.0, Vec3(0.3, 0.1, -1.2), R_WB), 1.7, 1e-12);
}

}  // namespace
}  // namespace castor::sensors
