// Tests benchmarks/mujoco_swimmer.cpp: BM_MuJoCoStep compares like with like only if MuJoCo
// simulates the same swimming robot, so its trajectory must follow the Bullet reference's.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "bullet_world.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "mujoco_swimmer.hpp"

namespace castor::bench {
namespace {

void expectSameSwimming(const scene::Scene& sc) {
  reference::ReferenceSimulation bullet(sc);
  MuJoCoSwimmer mujoco(sc);
  const int steps = 3000;  // 3 s: ramp plus two full cycles
  double max_dq = 0.0;
  for (int k = 0; k < steps; ++k) {
    bullet.step();
    mujoco.step();
    for (int j = 0; j < static_cast<int>(sc.robot.numJoints()); ++j)
      max_dq = std::max(max_dq, std::abs(bullet.robot().jointPosition(j) - mujoco.jointPosition(j)));
  }
  EXPECT_NEAR(mujoco.time(), bullet.time(), 1e-9);
  const Vec3 p_bullet = bullet.robot().rootPose_W().translation(), p_mujoco = mujoco.rootPosition_W();
  // The robot swims some centimetres in 3 s; two engines integrating the same model with the
  // same forces agree to a small fraction of that.
  const double travelled = p_bullet.norm();
  EXPECT_GT(travelled, 0.02);
  EXPECT_LT((p_bullet - p_mujoco).norm(), 0.01 * travelled)
      << "bullet " << p_bullet.transpose() << ", mujoco " << p_mujoco.transpose();
  EXPECT_LT(max_dq, 1e-4);  // both drives track the same gait
  std::cout << "travelled " << travelled << " m, engines differ by " << (p_bullet - p_mujoco).norm() << " m in position and "
            << max_dq << " rad in joint angle\n";
}

TEST(MuJoCoSwimmer, FollowsTheBulletReferenceAlternate) { expectSameSwimming(paperScene()); }
TEST(MuJoCoSwimmer, FollowsTheBulletReferenceSynchronous) { expectSameSwimming(paperScene({"gait.type=synchronous"})); }

TEST(MuJoCoSwimmer, GeneratedMjcfCarriesTheFoldedAddedMassOnTheRoot) {
  const scene::Scene sc = paperScene();
  const std::string xml = robotMjcf(sc, 1.25, Vec3(0.01, 0.02, 0.03));
  EXPECT_NE(xml.find("<freejoint"), std::string::npos);
  std::ostringstream mass;
  mass << "mass=\"" << std::setprecision(17) << sc.robot.links[0].inertial.mass_kg + 1.25 << "\"";
  EXPECT_NE(xml.find(mass.str()), std::string::npos) << mass.str();
  for (const robot::Joint& j : sc.robot.joints) EXPECT_NE(xml.find("joint=\"" + j.name + "\""), std::string::npos) << j.name;
}

}  // namespace
}  // namespace castor::bench
