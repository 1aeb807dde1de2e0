// Tests a robot of four named legs (tests/corpus/scenes/turtle.toml: four one-joint flippers,
// gait.type = "per_leg", each leg with its own phase) in both simulators: the reference's joints
// follow each leg's phase, reference and theory agree on the posture, and the robot swims forward.
//
// Each hip's target is offset - A cos(2 pi f t + phase_k) once the ramp is done (the scene's
// power_stroke_fraction = 0.5 leaves the stroke unwarped), so the phase of the fundamental of the
// reference's measured joint angle over whole cycles is the leg's phase. A tracking error e(t)
// with |e| <= e_max moves the fundamental's Fourier coefficients by at most (4 / pi) e_max, hence
// its phase by at most about (4 / pi) e_max / A: the tolerance, from the run's own tracking error.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "castor/reference/reference_simulation.hpp"
#include "castor/scene/scene_loader.hpp"
#include "castor/theory/theory_simulation.hpp"

namespace castor {
namespace {

const std::string kScene = std::string(CASTOR_SOURCE_DIR) + "/tests/corpus/scenes/turtle.toml";

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

struct Fundamental {
  double cos_sum = 0.0, sin_sum = 0.0;
  int n = 0;
  void add(double q, double omega_t) {
    cos_sum += q * std::cos(omega_t);
    sin_sum += q * std::sin(omega_t);
    ++n;
  }
  // q = -A cos(w t + phi): 2 <q cos> = -A cos phi, 2 <q sin> = A sin phi.
  double phase() const { return std::atan2(sin_sum, -cos_sum); }
  double amplitude() const { return 2.0 * std::hypot(cos_sum, sin_sum) / n; }
};

struct Swim {
  std::vector<Fundamental> hips;        // reference, one per joint, over whole cycles after the ramp
  double max_tracking_error_rad = 0.0;  // reference, over the same span
  Vec3 max_attitude_error = Vec3::Zero(), ref_min = Vec3::Constant(1e9), ref_max = Vec3::Constant(-1e9);
  Vec3 ref_start_W = Vec3::Zero(), ref_end_W = Vec3::Zero(), th_start_W = Vec3::Zero(), th_end_W = Vec3::Zero();
};

Vec3 attitude(const io::PostureSample& s) { return Vec3(s.euler.roll_rad, s.euler.pitch_rad, s.euler.yaw_rad); }

Swim swim(const scene::Scene& sc, double from_s) {
  reference::ReferenceSimulation ref(sc);
  theory::TheorySimulation th(sc);
  Swim r;
  r.hips.resize(sc.robot.numJoints());
  const double omega = 2.0 * M_PI * sc.gait.frequency_hz;
  io::PostureSample ref_prev = ref.posture(nullptr), th_prev = th.posture(nullptr);
  const auto steps = static_cast<long>(std::llround(sc.duration_s / sc.dt_s));
  const auto first = static_cast<long>(std::llround(from_s / sc.dt_s));
  for (long k = 1; k <= steps; ++k) {
    ref.step();
    th.step();
    const io::PostureSample rp = ref.posture(&ref_prev), tp = th.posture(&th_prev);
    ref_prev = rp;
    th_prev = tp;
    if (k == first) {
      r.ref_start_W = rp.p_WBo;
      r.th_start_W = tp.p_WBo;
    }
    if (k <= first) continue;
    const Eigen::VectorXd q = ref.jointPositions();
    for (Eigen::Index j = 0; j < q.size(); ++j) r.hips[static_cast<std::size_t>(j)].add(q[j], omega * ref.time());
    r.max_tracking_error_rad = std::max(r.max_tracking_error_rad, ref.maxTrackingError());
    r.max_attitude_error = r.max_attitude_error.cwiseMax((attitude(rp) - attitude(tp)).cwiseAbs());
    r.ref_min = r.ref_min.cwiseMin(attitude(rp));
    r.ref_max = r.ref_max.cwiseMax(attitude(rp));
    EXPECT_EQ(ref.divergence(), "");
    EXPECT_EQ(th.divergence(), "");
  }
  r.ref_end_W = ref_prev.p_WBo;
  r.th_end_W = th_prev.p_WBo;
  return r;
}

class FourFlipperRobot : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new scene::Scene(scene::loadScene(kScene, {}));
    // Whole cycles, from the end of the ramp (2 cycles in: the ramp's 1 and one to settle).
    run_ = new Swim(swim(*scene_, 2.0 / scene_->gait.frequency_hz));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete scene_;
  }
  static scene::Scene* scene_;
  static Swim* run_;
};

scene::Scene* FourFlipperRobot::scene_ = nullptr;
Swim* FourFlipperRobot::run_ = nullptr;

TEST_F(FourFlipperRobot, SceneNamesFourLegsEachWithItsPhase) {
  const scene::Scene& sc = *scene_;
  ASSERT_EQ(sc.leg_names, (std::vector<std::string>{"front_left", "front_right", "rear_left", "rear_right"}));
  EXPECT_EQ(sc.gait.type, gait::GaitType::per_leg);
  ASSERT_EQ(sc.feet.size(), 4u);
  const gait::Gait g = sc.makeGait();
  EXPECT_EQ(g.numLegs(), 4u);
  // Each joint and each foot on the leg of its own name (the links and joints are named by leg).
  for (std::size_t j = 0; j < sc.robot.numJoints(); ++j)
    EXPECT_EQ(sc.robot.joints[j].name, sc.leg_names[static_cast<std::size_t>(sc.joint_motions[j].leg)] + "_hip");
  for (const scene::FootSpec& f : sc.feet)
    EXPECT_EQ(sc.robot.links[static_cast<std::size_t>(f.link)].name, sc.leg_names[static_cast<std::size_t>(f.leg)] + "_flipper");
}

TEST_F(FourFlipperRobot, EachLegsJointFollowsItsPhase) {
  const scene::Scene& sc = *scene_;
  const Swim& r = *run_;
  ASSERT_GT(r.max_tracking_error_rad, 0.0);
  for (std::size_t j = 0; j < sc.robot.numJoints(); ++j) {
    const gait::JointMotion& m = sc.joint_motions[j];
    ASSERT_GE(m.leg, 0);
    const double tol = 1.3 * r.max_tracking_error_rad / m.amplitude_rad;
    ASSERT_LT(tol, 2.0 * M_PI / 180.0) << "the tracking is too loose for the check to mean anything";
    const double want = sc.gait.leg_phase_rad[static_cast<std::size_t>(m.leg)] - m.phase_lag_rad;
    EXPECT_NEAR(wrapAngle(r.hips[j].phase() - want), 0.0, tol) << sc.robot.joints[j].name;
    EXPECT_NEAR(r.hips[j].amplitude(), m.amplitude_rad, 1.3 * r.max_tracking_error_rad) << sc.robot.joints[j].name;
  }
  // The legs' phases differ (the check above tells them apart).
  for (std::size_t j = 1; j < sc.robot.numJoints(); ++j)
    EXPECT_GT(std::abs(wrapAngle(r.hips[j].phase() - r.hips[0].phase())), 0.5);
}

TEST_F(FourFlipperRobot, ReferenceAndTheoryAgreeOnThePosture) {
  const Swim& r = *run_;
  // Measured: 0.001 deg of roll, 0.004 of pitch and of yaw after the ramp, against p-p of 0.86,
  // 2.05 and 4.48 deg (0.1 to 0.2 % of the motion): 2 % of each angle's p-p.
  for (int a = 0; a < 3; ++a) {
    const double pp = r.ref_max[a] - r.ref_min[a];
    EXPECT_GT(pp, 0.1 * M_PI / 180.0) << "axis " << a << ": the four flippers must rock the body";
    EXPECT_LT(r.max_attitude_error[a], 0.02 * pp) << "axis " << a;
  }
}

TEST_F(FourFlipperRobot, SwimsForward) {
  const Swim& r = *run_;
  const Vec3 ref = r.ref_end_W - r.ref_start_W, th = r.th_end_W - r.th_start_W;
  // It starts facing world +x; the left and right flippers of each pair stroke half a cycle
  // apart, so it keeps its heading: far more forward than sideways (measured: 0.217 m forward,
  // 2.0 mm sideways over the 6 cycles; the theory 0.2 % further).
  EXPECT_GT(ref.x(), 0.0);
  EXPECT_GT(ref.x(), 10.0 * std::abs(ref.y()));
  // Both simulators swim the same distance, within 2 %.
  EXPECT_NEAR(th.x(), ref.x(), 0.02 * ref.x());
}

}  // namespace
}  // namespace castor
