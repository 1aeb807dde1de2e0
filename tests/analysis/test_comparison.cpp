// Tests plugin/src/analysis/comparison.cpp: two synthetic trajectories with a known difference
// give the known maximum and RMS errors, after the settle time and over the whole run.

#include <gtest/gtest.h>

#include <cmath>

#include "castor/analysis/comparison.hpp"

namespace castor {
namespace {

io::PostureSample sample(double t, double roll, double pitch, double yaw) {
  io::PostureSample s;
  s.t_s = t;
  s.euler = {roll, pitch, yaw};
  return s;
}

// 100 Hz over [0, 12) s, settle 2 s. Reference: roll 0.1 sin(2 pi t), pitch 0.05 cos(2 pi t), yaw
// drifting through +-pi. Theory = reference - e with
//   roll  e = 0.5 before the settle time, 0.01 + 0.02 cos(2 pi 4 t) after (whole 4 Hz periods)
//   pitch e = 0
//   yaw   e = -0.004, with the theory's yaw on another 2 pi branch (must not count)
struct Synthetic {
  std::vector<io::PostureSample> ref, th;
};

Synthetic synthetic() {
  Synthetic s;
  for (int k = 0; k < 1200; ++k) {
    const double t = k / 100.0;
    const double roll = 0.1 * std::sin(2 * M_PI * t), pitch = 0.05 * std::cos(2 * M_PI * t), yaw = -3.0 + 0.6 * t;
    const double e_roll = t < 2.0 ? 0.5 : 0.01 + 0.02 * std::cos(2 * M_PI * 4 * t);
    s.ref.push_back(sample(t, roll, pitch, yaw));
    s.th.push_back(sample(t, roll - e_roll, pitch, yaw + 0.004 + 2 * M_PI));
  }
  return s;
}

TEST(Comparison, SyntheticTrajectoriesGiveTheKnownErrors) {
  const Synthetic s = synthetic();
  const analysis::ComparisonResult r = analysis::compareTrajectories(s.ref, s.th, 2.0);
  const auto& roll = r.after_settle[0];
  EXPECT_EQ(roll.count(), 1000u);
  EXPECT_NEAR(roll.maxAbs(), 0.03, 1e-12);
  EXPECT_NEAR(roll.rms(), std::sqrt(0.01 * 0.01 + 0.02 * 0.02 / 2), 1e-12);
  EXPECT_EQ(r.after_settle[1].maxAbs(), 0.0);
  EXPECT_EQ(r.after_settle[1].rms(), 0.0);
  EXPECT_NEAR(r.after_settle[2].maxAbs(), 0.004, 1e-12);
  EXPECT_NEAR(r.after_settle[2].rms(), 0.004, 1e-12);
  // Whole run: the 0.5 rad start dominates the maximum; the RMS mixes both parts by their counts.
  EXPECT_EQ(r.whole_run[0].count(), 1200u);
  EXPECT_NEAR(r.whole_run[0].maxAbs(), 0.5, 1e-12);
  const double ms_after = 0.01 * 0.01 + 0.02 * 0.02 / 2;
  EXPECT_NEAR(r.whole_run[0].rms(), std::sqrt((200 * 0.25 + 1000 * ms_after) / 1200), 1e-12);
}

TEST(Comparison, OnlineAndBatchAgreeAndTorquesAreCompared) {
  const Synthetic s = synthetic();
  analysis::PostureComparison online(2.0, {"hip", "knee"});
  Eigen::VectorXd tau_ref(2), tau_th(2);
  for (std::size_t i = 0; i < s.ref.size(); ++i) {
    online.add(s.ref[i], s.th[i]);
    const double t = s.ref[i].t_s;
    tau_ref << std::sin(t), 0.3;
    tau_th << std::sin(t) - (t < 2.0 ? 0.2 : 0.05), 0.3;
    online.addTorques(t, tau_ref, tau_th);
  }
  const analysis::ComparisonResult batch = analysis::compareTrajectories(s.ref, s.th, 2.0);
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_EQ(online.result().after_settle[a].rms(), batch.after_settle[a].rms());
    EXPECT_EQ(online.result().whole_run[a].maxAbs(), batch.whole_run[a].maxAbs());
  }
  EXPECT_NEAR(online.result().torque_after_settle[0].maxAbs(), 0.05, 1e-12);
  EXPECT_NEAR(online.result().torque_after_settle[0].rms(), 0.05, 1e-12);
  EXPECT_NEAR(online.result().torque_whole_run[0].maxAbs(), 0.2, 1e-12);
  EXPECT_EQ(online.result().torque_whole_run[1].maxAbs(), 0.0);
}

TEST(Comparison, MisalignedInputsAreRefused) {
  Synthetic s = synthetic();
  s.th[5].t_s += 1e-3;
  EXPECT_THROW(analysis::compareTrajectories(s.ref, s.th, 2.0), std::invalid_argument);
  s.th.pop_back();
  EXPECT_THROW(analysis::compareTrajectories(s.ref, s.th, 2.0), std::invalid_argument);
  analysis::PostureComparison c(1.0, {"hip"});
  EXPECT_THROW(c.addTorques(0.0, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

TEST(Comparison, ThePapersFiguresAreNotedWhenGiven) {
  const Synthetic s = synthetic();
  const analysis::ComparisonResult r = analysis::compareTrajectories(s.ref, s.th, 2.0);
  const std::array<double, 3> amp{0.2, 0.1, 0.3};
  const io::PaperMaxError figures{"synchronous", {0.54, 3.15, 0.54}};
  const std::string paper = analysis::comparisonTable(r, amp, amp, figures);
  EXPECT_NE(paper.find("the paper's ADAMS-vs-MATLAB maxima, roll 0.54, pitch 3.15, yaw 0.54, synchronous"), std::string::npos)
      << paper;
  // Another robot on the same gait is not the paper's scene: its caller gives no figures.
  const std::string other = analysis::comparisonTable(r, amp, amp, std::nullopt);
  EXPECT_EQ(other.find("ADAMS"), std::string::npos) << other;
  EXPECT_EQ(other, paper.substr(0, other.size()));  // the same table otherwise
}

}  // namespace
}  // namespace castor
