// Tests for plugin/src/analysis/posture_stats.cpp: the statistics a sweep's table reports (peak,
// mean angle, mean vertical speed) against closed forms of a sampled sinusoid and a steady climb.
#include "castor/analysis/posture_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace castor::analysis {
namespace {

TEST(PostureStats, PeakMeanAndVerticalSpeedOfASinusoidalSwingWhileClimbing) {
  const double settle = 2.0, f = 0.8, A = 0.12, c = -0.05, w = 0.21;  // Hz, rad, rad, m/s
  PostureStats s(settle);
  const double T = 1.0 / f, dt = T / 400.0;
  // Exactly ten periods after the settle time (4,000 samples), plus samples before it that must not count.
  for (int i = -300; i < 4000; ++i) {
    io::PostureSample p;
    p.t_s = settle + i * dt;
    p.euler.pitch_rad = c + A * std::sin(2.0 * M_PI * f * p.t_s);
    p.euler.roll_rad = i < 0 ? 9.0 : 0.3 * A;  // a large transient before the settle time
    p.p_W.z() = 0.4 + w * p.t_s;
    s.add(p);
  }
  EXPECT_NEAR(s.peak(1), std::abs(c) + A, 1e-4 * A);  // |c - A| at the trough, sampled to within (2 pi / 400)^2 / 2
  EXPECT_NEAR(s.mean(1), c, 1e-12);                   // whole periods: the sine averages out
  EXPECT_NEAR(s.peak(0), 0.3 * A, 1e-15);             // the transient is not counted
  EXPECT_NEAR(s.mean(0), 0.3 * A, 1e-12);             // a sum of 4,000 samples
  EXPECT_NEAR(s.meanVerticalSpeed(), w, 1e-12 * w);
  EXPECT_NEAR(s.pitchAmplitude(), 2.0 * A, 1e-4 * A);
  PostureStats empty(settle);
  EXPECT_EQ(empty.peak(1), 0.0);
  EXPECT_EQ(empty.mean(1), 0.0);
  EXPECT_EQ(empty.meanVerticalSpeed(), 0.0);
}

}  // namespace
}  // namespace castor::analysis
