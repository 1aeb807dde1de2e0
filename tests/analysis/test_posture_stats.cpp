// Tests plugin/src/analysis/posture_stats.cpp: peak-to-peak, peak |angle|, and the means over
// whole gait cycles against closed forms of synthetic series; the statistics a sweep's table
// reports (peak, mean angle, mean vertical speed) against a sampled sinusoid and a steady climb.
#include "castor/analysis/posture_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor;

namespace {

// z = w t + A sin(2 pi t / T) + a sin(4 pi t / T), pitch = p0 + B sin(2 pi t / T + 0.3),
// roll = -0.02 + 0.05 cos(2 pi t / T), yaw = 0.1 sin(6 pi t / T), sampled every dt.
io::PostureSample sample(double t, double T) {
  const double w = 2 * M_PI / T;
  io::PostureSample s;
  s.t_s = t;
  s.p_WBo = Vec3(0.2 * t, 0.0, 0.013 * t + 0.04 * std::sin(w * t) + 0.01 * std::sin(2 * w * t));
  s.euler.roll_rad = -0.02 + 0.05 * std::cos(w * t);
  s.euler.pitch_rad = 0.031 + 0.07 * std::sin(w * t + 0.3);
  s.euler.yaw_rad = 0.1 * std::sin(3 * w * t);
  s.v_B = Vec3(0.2, 0.0, 0.0);
  return s;
}

}  // namespace

TEST(PostureStats, MeansOverWholeCyclesMatchTheClosedForm) {
  const double T = 0.8, dt = 0.01, settle = 2.0;
  analysis::PostureStats st(settle, T);
  // 7.35 cycles after the settle time: the partial cycle at the end must not bias the means.
  for (int i = 0; i * dt <= settle + 7.35 * T + 1e-12; ++i) st.add(sample(i * dt, T));
  EXPECT_EQ(st.wholeCycles(), 7u);
  // Over whole periods the sines average out: the sample mean of a sampled sinusoid over whole
  // periods is exact (80 samples a period).
  const auto mean = st.meanAngles();
  EXPECT_NEAR(mean[0], -0.02, 1e-12);
  EXPECT_NEAR(mean[1], 0.031, 1e-12);
  EXPECT_NEAR(mean[2], 0.0, 1e-12);
  EXPECT_NEAR(st.meanVerticalSpeed(), 0.013, 1e-12);
  const auto peak = st.peakAbs();
  EXPECT_NEAR(peak[0], 0.07, 1e-4);
  EXPECT_NEAR(peak[1], 0.101, 1e-4);
  EXPECT_NEAR(peak[2], 0.1, 1e-4);
  EXPECT_NEAR(st.pitchAmplitude(), 0.14, 2e-4);
}

TEST(PostureStats, WithoutAPeriodTheMeansCoverEverySample) {
  const double T = 0.8, dt = 0.01;
  analysis::PostureStats whole(0.0, T), all(0.0);
  for (int i = 0; i * dt <= 1.3 * T + 1e-12; ++i) {
    whole.add(sample(i * dt, T));
    all.add(sample(i * dt, T));
  }
  EXPECT_EQ(whole.wholeCycles(), 1u);
  EXPECT_EQ(all.wholeCycles(), 0u);
  // The partial cycle biases the plain mean, not the whole-cycle one.
  EXPECT_NEAR(whole.meanAngles()[1], 0.031, 1e-12);
  EXPECT_GT(std::abs(all.meanAngles()[1] - 0.031), 1e-3);
  EXPECT_NE(all.meanVerticalSpeed(), 0.013);
}

TEST(PostureStats, NothingBeforeTheSettleTimeCounts) {
  analysis::PostureStats st(5.0, 1.0);
  for (int i = 0; i < 400; ++i) st.add(sample(i * 0.01, 1.0));
  EXPECT_EQ(st.count(), 0u);
  EXPECT_EQ(st.wholeCycles(), 0u);
  EXPECT_EQ(st.meanVerticalSpeed(), 0.0);
  EXPECT_EQ(st.peakAbs()[1], 0.0);
}

// The statistics a sweep's table reports.
TEST(PostureStats, PeakMeanAndVerticalSpeedOfASinusoidalSwingWhileClimbing) {
  const double settle = 2.0, f = 0.8, A = 0.12, c = -0.05, w = 0.21;  // Hz, rad, rad, m/s
  analysis::PostureStats s(settle);
  const double T = 1.0 / f, dt = T / 400.0;
  // Exactly ten periods after the settle time (4,000 samples), plus samples before it that must not count.
  for (int i = -300; i < 4000; ++i) {
    io::PostureSample p;
    p.t_s = settle + i * dt;
    p.euler.pitch_rad = c + A * std::sin(2.0 * M_PI * f * p.t_s);
    p.euler.roll_rad = i < 0 ? 9.0 : 0.3 * A;  // a large transient before the settle time
    p.p_WBo.z() = 0.4 + w * p.t_s;
    s.add(p);
  }
  EXPECT_NEAR(s.peak(1), std::abs(c) + A, 1e-4 * A);  // |c - A| at the trough, sampled to within (2 pi / 400)^2 / 2
  EXPECT_NEAR(s.mean(1), c, 1e-12);                   // whole periods: the sine averages out
  EXPECT_NEAR(s.peak(0), 0.3 * A, 1e-15);             // the transient is not counted
  EXPECT_NEAR(s.mean(0), 0.3 * A, 1e-12);             // a sum of 4,000 samples
  EXPECT_NEAR(s.meanVerticalSpeed(), w, 1e-12 * w);
  EXPECT_NEAR(s.pitchAmplitude(), 2.0 * A, 1e-4 * A);
  analysis::PostureStats empty(settle);
  EXPECT_EQ(empty.peak(1), 0.0);
  EXPECT_EQ(empty.mean(1), 0.0);
  EXPECT_EQ(empty.meanVerticalSpeed(), 0.0);
}
