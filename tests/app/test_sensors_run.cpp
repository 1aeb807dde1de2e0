// Tests plugin/src/app/run.cpp's sensors, joint power and cost of transport (physics.md 4.8) on
// shortened runs of the shipped scenes: what the IMU reads at rest, that its gyro is the body
// rates, that power is tau qd, that seeds decide the noise, that sensors never move the physics,
// and that summary.json's cost of transport is the closed form of reference.csv's columns.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <unistd.h>

#include "castor/app/run.hpp"
#include "castor/app/run_session.hpp"
#include "castor/core/euler.hpp"
#include "castor/io/csv_reader.hpp"
#include "reference/world_fixture.hpp"

using namespace castor;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kShort = {"simulation.duration=2", "analysis.settle_time=0.5"};
const std::vector<std::string> kNoNoise = {"sensors.imu.gyro_noise_density=0", "sensors.imu.gyro_bias_instability=0",
                                           "sensors.imu.acc_noise_density=0", "sensors.imu.acc_bias_instability=0",
                                           "sensors.depth.noise_std_m=0"};

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// A finished in-memory run.
struct FinishedRun {
  explicit FinishedRun(const std::vector<std::string>& sets, const std::string& file = "alternate.toml", bool theory = true)
      : sc(test::sceneWith(sets, file)), session(sc, theory, "") {
    session.advance(session.totalSteps());
    session.finish();
  }
  const app::RowTable& ref() const { return session.referenceRows(); }
  const app::RowTable& th() const { return *session.theoryRows(); }
  scene::Scene sc;
  app::RunSession session;
};

std::size_t col(const app::RowTable& t, const std::string& name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}
double at(const app::RowTable& t, std::size_t row, std::size_t c) { return t.values[row * t.columns.size() + c]; }
double at(const app::RowTable& t, std::size_t row, const std::string& name) { return at(t, row, col(t, name)); }

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(SensorsRun, AtRestInStillWaterTheAccelerometerReadsPlusGUp) {
  // beaver.toml without ballast is neutrally buoyant (physics.md 4.3); the hind legs are held at
  // their offsets (zero amplitude), the water is still.
  std::vector<std::string> sets = plus(kShort, {"fluid.current=[0, 0, 0]"});
  for (const char* j : {"left_hip", "left_knee", "left_ankle", "right_hip", "right_knee", "right_ankle"})
    sets.push_back(std::string("gait.joints.") + j + ".amplitude_deg=0");
  const FinishedRun run(sets, "beaver.toml");
  const double g = run.sc.gravity_W.norm();
  for (const app::RowTable* t : {&run.ref(), &run.th()}) {
    Vec3 mean_W = Vec3::Zero();
    std::size_t n = 0;
    for (std::size_t i = 0; i < t->rows(); ++i) {
      if (at(*t, i, "t") < 0.5) continue;  // after the legs have settled on their offsets
      const Mat3 R_WB = rotationFromEuler({at(*t, i, "roll"), at(*t, i, "pitch"), at(*t, i, "yaw")});
      const Vec3 f_S(at(*t, i, "imu_acc_x_mps2"), at(*t, i, "imu_acc_y_mps2"), at(*t, i, "imu_acc_z_mps2"));
      const Vec3 f_W = R_WB * run.sc.sensors.imu->mount.R_BS * f_S;
      // Each sample within 1 % of g (the noise is 0.2 % of g per sample), the mean within 0.2 %.
      EXPECT_NEAR((f_W - Vec3(0, 0, g)).norm(), 0.0, 0.01 * g) << "t = " << at(*t, i, "t");
      mean_W += f_W;
      ++n;
    }
    ASSERT_GT(n, 100u);
    mean_W /= static_cast<double>(n);
    EXPECT_NEAR((mean_W - Vec3(0, 0, g)).norm(), 0.0, 0.002 * g) << mean_W.transpose();
  }
}

TEST(SensorsRun, WithoutNoiseTheGyroReadsTheBodyRates) {
  const FinishedRun run(plus(kShort, kNoNoise));
  for (const app::RowTable* t : {&run.ref(), &run.th()}) {
    double largest = 0.0;
    for (std::size_t i = 0; i < t->rows(); ++i)
      for (const char* a : {"x", "y", "z"}) {
        const char* body = *a == 'x' ? "p" : *a == 'y' ? "q" : "r";
        EXPECT_NEAR(at(*t, i, std::string("imu_gyro_") + a + "_radps"), at(*t, i, body), 1e-12) << "row " << i;
        largest = std::max(largest, std::abs(at(*t, i, body)));
      }
    EXPECT_GT(largest, 0.1);  // the body does turn
  }
  // A sensor turned by 90 degrees about body z: its x axis is the body's y.
  const FinishedRun turned(plus(plus(kShort, kNoNoise), {"sensors.imu.rpy_B_rad=[0, 0, 1.5707963267948966]"}), "alternate.toml",
                           false);
  for (std::size_t i = 0; i < turned.ref().rows(); ++i) {
    EXPECT_NEAR(at(turned.ref(), i, "imu_gyro_x_radps"), at(turned.ref(), i, "q"), 1e-12);
    EXPECT_NEAR(at(turned.ref(), i, "imu_gyro_y_radps"), -at(turned.ref(), i, "p"), 1e-12);
  }
}

TEST(SensorsRun, PowerIsTorqueTimesRateOfTheSameRow) {
  const FinishedRun run(kShort);
  for (const app::RowTable* t : {&run.ref(), &run.th()}) {
    double largest = 0.0;
    for (const auto& j : run.sc.robot.joints) {
      const std::size_t tau = col(*t, "tau_" + j.name + "_Nm"), qd = col(*t, "qd_" + j.name + "_radps"),
                        p = col(*t, "power_" + j.name + "_W");
      for (std::size_t i = 0; i < t->rows(); ++i) {
        EXPECT_EQ(at(*t, i, p), at(*t, i, tau) * at(*t, i, qd)) << j.name << " row " << i;
        largest = std::max(largest, std::abs(at(*t, i, p)));
      }
    }
    EXPECT_GT(largest, 1e-3);  // the drives do work
  }
  // The reference's joint rates are the gait's, tracked (its PD follows the gait closely).
  const gait::Gait gait = run.sc.makeGait();
  const std::size_t hip = col(run.ref(), "qd_left_hip_radps");
  std::size_t j_hip = 0;
  while (run.sc.robot.joints[j_hip].name != "left_hip") ++j_hip;
  for (std::size_t i = 100; i < run.ref().rows(); i += 17)
    EXPECT_NEAR(at(run.ref(), i, hip), gait.joint(j_hip, at(run.ref(), i, "t")).qd_radps, 0.05);
}

TEST(SensorsRun, SameSeedSameSamplesOtherSeedOtherSamples) {
  const FinishedRun a(kShort, "alternate.toml", false), b(kShort, "alternate.toml", false);
  const FinishedRun c(plus(kShort, {"sensors.imu.seed=7", "sensors.depth.seed=8"}), "alternate.toml", false);
  const std::vector<std::string> sensor_cols = {"imu_gyro_x_radps", "imu_gyro_y_radps", "imu_gyro_z_radps", "imu_acc_x_mps2",
                                                "imu_acc_y_mps2",   "imu_acc_z_mps2",   "depth_m"};
  for (const std::string& name : sensor_cols) {
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.ref().rows(); ++i) {
      EXPECT_EQ(at(a.ref(), i, name), at(b.ref(), i, name)) << name << " row " << i;
      if (at(a.ref(), i, name) != at(c.ref(), i, name)) ++differ;
    }
    // Every sample differs (the depth sensor's are held for 10 rows each).
    EXPECT_EQ(differ, a.ref().rows()) << name;
    // The physics does not depend on the seed.
    for (std::size_t k = 0; k < col(a.ref(), "imu_gyro_x_radps"); ++k)
      EXPECT_EQ(at(a.ref(), a.ref().rows() - 1, k), at(c.ref(), c.ref().rows() - 1, k)) << a.ref().columns[k];
  }
}

TEST(SensorsRun, SensorsDoNotPerturbThePhysics) {
  const FinishedRun with(kShort), without(plus(kShort, {"sensors={}"}));
  for (auto [w, wo] : {std::pair{&with.ref(), &without.ref()}, std::pair{&with.th(), &without.th()}}) {
    // Without sensors the columns end before imu_gyro_x_radps; every one of them is bit-identical.
    ASSERT_EQ(wo->columns.size() + 7, w->columns.size());
    ASSERT_EQ(w->rows(), wo->rows());
    for (std::size_t k = 0; k < wo->columns.size(); ++k) {
      ASSERT_EQ(w->columns[k], wo->columns[k]);
      for (std::size_t i = 0; i < w->rows(); ++i) ASSERT_EQ(at(*w, i, k), at(*wo, i, k)) << w->columns[k] << " row " << i;
    }
  }
}

TEST(SensorsRun, CostOfTransportIsTheClosedFormOfTheCsvColumns) {
  const scene::Scene sc = test::sceneWith({"simulation.duration=4", "analysis.settle_time=1"});
  app::RunOptions opt;
  opt.out_dir = (fs::temp_directory_path() / ("castor_sensors_cot_" + std::to_string(::getpid()))).string();
  opt.progress = false;
  fs::remove_all(opt.out_dir);
  app::runScene(sc, opt);
  const nlohmann::json s = nlohmann::json::parse(readAll(fs::path(opt.out_dir) / "summary.json"));
  for (const char* who : {"reference", "theory"}) {
    const io::CsvTable t = io::readCsv((fs::path(opt.out_dir) / (std::string(who) + ".csv")).string());
    double net = 0.0, positive = 0.0, u = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < t.numRows(); ++i) {
      if (t.at(i, t.requireColumn("t")) < sc.settle_time_s) continue;
      for (const auto& j : sc.robot.joints) {
        const double p = t.at(i, t.requireColumn("power_" + j.name + "_W"));
        net += p;
        positive += std::max(p, 0.0);
      }
      u += t.at(i, t.requireColumn("u"));
      ++n;
    }
    ASSERT_EQ(n, 301u);
    net /= n;
    positive /= n;
    u /= n;
    const nlohmann::json& r = s.at(who);
    EXPECT_NEAR(r.at("mean_power_W").at("net").get<double>(), net, 1e-12 * std::abs(net)) << who;
    EXPECT_NEAR(r.at("mean_power_W").at("positive").get<double>(), positive, 1e-12 * positive) << who;
    EXPECT_GT(positive, 0.0);
    EXPECT_GE(positive, net);
    ASSERT_GT(u, 0.0);
    const double m = sc.robot.totalMass_kg(), g = 9.81;
    EXPECT_NEAR(r.at("robot_mass_kg").get<double>(), m, 1e-15 * m);
    EXPECT_GT(m, sc.body_without_ballast.mass_kg);  // the ballast counts
    EXPECT_NEAR(r.at("cost_of_transport").get<double>(), positive / (m * g * u), 1e-12 * positive / (m * g * u)) << who;
  }
  // A robot that does not swim forward has no cost of transport, and says why.
  const scene::Scene still = test::sceneWith(
      {"simulation.duration=1", "analysis.settle_time=0.5", "gait.type=synchronous", "body.tow_force=[-1, 0, 0]"});
  fs::remove_all(opt.out_dir);
  app::runScene(still, opt);
  const nlohmann::json s2 = nlohmann::json::parse(readAll(fs::path(opt.out_dir) / "summary.json"));
  EXPECT_TRUE(s2["reference"]["cost_of_transport"].is_null());
  EXPECT_NE(s2["reference"]["cost_of_transport_note"].get<std::string>().find("mean forward speed"), std::string::npos);
  fs::remove_all(opt.out_dir);
}

TEST(SensorsRun, AccelerometerIsTheSensorPointsAccelerationLessGravityLeverArmIncluded) {
  // A mount far from the body frame origin, noise off: the reading against the second difference
  // of the sensor point's recorded trajectory, p_S = p + R_WB p_BoS, rotated into sensor axes.
  const Vec3 lever(0.12, 0.08, 0.05);
  const FinishedRun run(
      plus(plus({"simulation.duration=4", "analysis.settle_time=1"}, kNoNoise), {"sensors.imu.position_B_m=[0.12, 0.08, 0.05]"}));
  const Vec3 g_W = run.sc.gravity_W;
  for (const app::RowTable* t : {&run.ref(), &run.th()}) {
    const std::size_t n = t->rows();
    const double h = at(*t, 1, "t") - at(*t, 0, "t");
    auto R = [&](std::size_t i) { return rotationFromEuler({at(*t, i, "roll"), at(*t, i, "pitch"), at(*t, i, "yaw")}); };
    auto p = [&](std::size_t i) { return Vec3(at(*t, i, "x"), at(*t, i, "y"), at(*t, i, "z")); };
    auto pS = [&](std::size_t i) { return Vec3(p(i) + R(i) * lever); };
    Vec3 err2 = Vec3::Zero(), signal2 = Vec3::Zero(), lever2 = Vec3::Zero();
    std::size_t m = 0;
    for (std::size_t i = 100; i + 1 < n; ++i) {
      const Vec3 a_S = (pS(i + 1) - 2.0 * pS(i) + pS(i - 1)) / (h * h);
      const Vec3 a_O = (p(i + 1) - 2.0 * p(i) + p(i - 1)) / (h * h);
      const Vec3 expected = R(i).transpose() * (a_S - g_W);
      const Vec3 f(at(*t, i, "imu_acc_x_mps2"), at(*t, i, "imu_acc_y_mps2"), at(*t, i, "imu_acc_z_mps2"));
      err2 += (f - expected).cwiseAbs2();
      signal2 += (expected + R(i).transpose() * g_W).cwiseAbs2();  // what moving adds to +g
      lever2 += (R(i).transpose() * (a_S - a_O)).cwiseAbs2();      // the lever arm's share
      ++m;
    }
    const Vec3 err = (err2 / m).cwiseSqrt(), signal = (signal2 / m).cwiseSqrt(), lever_part = (lever2 / m).cwiseSqrt();
    // Measured: 16-30 mm/s^2 (the reference's acceleration is one step older, and the difference
    // of 10 ms samples has its own error; the webs' added-mass rate, which switches within 50 ms,
    // makes the acceleration change fast), of 0.55-0.7 m/s^2 of signal per axis.
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(err[k], 0.06 * signal[k]) << "axis " << k << ": " << err.transpose() << " vs " << signal.transpose();
      EXPECT_GT(lever_part[k], 20.0 * err[k]) << "axis " << k;  // the lever arm is resolved, not lost in the error
    }
  }
}
