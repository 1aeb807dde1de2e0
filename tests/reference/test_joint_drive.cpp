// Tests plugin/src/reference/joint_drive.cpp's target offsets: the filtered offset follows the
// closed-form step response of a critically damped second-order filter, the joints follow the
// gait plus the offset, and without offsets nothing changes.
#include "castor/reference/joint_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "world_fixture.hpp"

using namespace castor;

namespace {

constexpr double kOffsetRad = 0.12;
constexpr double kFilterHz = 4.0;

// c (1 - (1 + w t) e^(-w t)): the response of o'' = w^2 (c - o) - 2 w o' from rest.
double stepResponse(double t_s) {
  const double w = 2.0 * M_PI * kFilterHz;
  return kOffsetRad * (1.0 - (1.0 + w * t_s) * std::exp(-w * t_s));
}

}  // namespace

TEST(JointDrive, OffsetFollowsTheCriticallyDampedStepResponse) {
  const scene::Scene sc = test::sceneWith({"simulation.duration=3", "analysis.settle_time=1"});
  reference::ReferenceSimulation plain(sc), shifted(sc);
  Eigen::VectorXd command = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(sc.robot.numJoints()));
  const Eigen::Index hip = 2;  // left_hip
  ASSERT_EQ(sc.robot.joints[static_cast<std::size_t>(hip)].name, "left_hip");
  command[hip] = kOffsetRad;
  shifted.setJointTargetOffsets(command, kFilterHz);
  double max_filter_error = 0.0, max_joint_error_late = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    plain.step();
    shifted.step();
    const double t = plain.time();
    // The filter is stepped at the start of each step: after k steps it has integrated k dt.
    max_filter_error = std::max(max_filter_error, std::abs(shifted.jointTargetOffsets()[hip] - stepResponse(t)));
    if (t > 1.0) {
      const double dq = shifted.jointPositions()[hip] - plain.jointPositions()[hip];
      max_joint_error_late = std::max(max_joint_error_late, std::abs(dq - kOffsetRad));
    }
  }
  // Semi-implicit Euler at w dt = 0.025: a few per cent of the offset while it rises.
  EXPECT_LT(max_filter_error, 0.03 * kOffsetRad);
  EXPECT_GT(max_filter_error, 0.0);
  // Settled: the joint sits at the gait plus the offset, to the drive's tracking error on two
  // different body motions (measured 2.4e-4 rad on the robot with its hull's CFD damping).
  EXPECT_LT(max_joint_error_late, 5e-4);
  EXPECT_LT(shifted.maxTrackingError(), 0.01);
  // Other joints are not commanded.
  EXPECT_EQ(shifted.jointTargetOffsets()[0], 0.0);
}

TEST(JointDrive, AZeroOffsetCommandChangesNothingMeasurable) {
  const scene::Scene sc = test::sceneWith({"simulation.duration=2", "analysis.settle_time=1"});
  reference::ReferenceSimulation plain(sc), zero(sc);
  zero.setJointTargetOffsets(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(sc.robot.numJoints())), kFilterHz);
  test::runFor(plain, 1.0, sc.dt_s);
  test::runFor(zero, 1.0, sc.dt_s);
  EXPECT_EQ(plain.posture(nullptr).p_WBo, zero.posture(nullptr).p_WBo);
  EXPECT_EQ(plain.jointPositions(), zero.jointPositions());
}

TEST(JointDrive, RejectsBadOffsetCommands) {
  const scene::Scene sc = test::sceneWith({"simulation.duration=1", "analysis.settle_time=0.5"});
  reference::ReferenceSimulation sim(sc);
  const auto n = static_cast<Eigen::Index>(sc.robot.numJoints());
  EXPECT_THROW(sim.setJointTargetOffsets(Eigen::VectorXd::Zero(n - 1), kFilterHz), std::invalid_argument);
  EXPECT_THROW(sim.setJointTargetOffsets(Eigen::VectorXd::Constant(n, NAN), kFilterHz), std::invalid_argument);
  EXPECT_THROW(sim.setJointTargetOffsets(Eigen::VectorXd::Zero(n), 0.0), std::invalid_argument);
}
