// Tests plugin/src/reference/multibody_stepper.cpp: the lean step is stepSimulation without the
// work a multibody-only world does not need, so the two must give bit-identical trajectories.
// (The worlds are the benchmarks' (benchmarks/bullet_world.hpp), which this makes comparable;
// BM_ReferenceStep_StepSimulation measures what the lean step saves.)

#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <cstring>

#include "bullet_world.hpp"

namespace castor::bench {
namespace {

// Every state variable of every multibody, compared bit for bit.
void expectIdenticalState(btMultiBodyDynamicsWorld& a, btMultiBodyDynamicsWorld& b) {
  ASSERT_EQ(a.getNumMultibodies(), b.getNumMultibodies());
  for (int i = 0; i < a.getNumMultibodies(); ++i) {
    const btMultiBody* ma = a.getMultiBody(i);
    const btMultiBody* mb = b.getMultiBody(i);
    const auto same = [](const btVector3& x, const btVector3& y) { return std::memcmp(&x, &y, 3 * sizeof(btScalar)) == 0; };
    EXPECT_TRUE(same(ma->getBasePos(), mb->getBasePos())) << "robot " << i;
    EXPECT_TRUE(same(ma->getBaseVel(), mb->getBaseVel())) << "robot " << i;
    EXPECT_TRUE(same(ma->getBaseOmega(), mb->getBaseOmega())) << "robot " << i;
    const btQuaternion qa = ma->getWorldToBaseRot(), qb = mb->getWorldToBaseRot();
    EXPECT_EQ(std::memcmp(&qa, &qb, 4 * sizeof(btScalar)), 0) << "robot " << i;
    for (int j = 0; j < ma->getNumLinks(); ++j) {
      const double pa = ma->getJointPos(j), pb = mb->getJointPos(j), va = ma->getJointVel(j), vb = mb->getJointVel(j);
      EXPECT_EQ(std::memcmp(&pa, &pb, sizeof(double)), 0) << "robot " << i << " joint " << j;
      EXPECT_EQ(std::memcmp(&va, &vb, sizeof(double)), 0) << "robot " << i << " joint " << j;
    }
  }
}

void compareOver(const scene::Scene& sc, int robots, bool fluid, int steps) {
  SwimmerWorld lean(sc, robots, fluid), full(sc, robots, fluid);
  for (int k = 0; k < steps; ++k) {
    lean.step();
    full.stepSimulation();
  }
  expectIdenticalState(lean.world(), full.world());
  EXPECT_GT(lean.world().getMultiBody(0)->getBaseVel().length(), 1e-3);  // it swam: the check is not of a state at rest
}

TEST(MultiBodyStepper, AlternateSceneIsBitIdenticalToStepSimulation) { compareOver(paperScene(), 1, true, 2500); }

TEST(MultiBodyStepper, SynchronousSceneWithTwoRobotsIsBitIdentical) {
  scene::Scene sc = paperScene({"gait.type=synchronous"});
  compareOver(sc, 2, true, 2500);
}

TEST(MultiBodyStepper, BareRobotWithoutFluidIsBitIdentical) { compareOver(paperScene(), 1, false, 1500); }

TEST(MultiBodyStepper, FallsBackToStepSimulationWhenTheWorldHasACollisionObject) {
  const scene::Scene sc = paperScene();
  SwimmerWorld world(sc, 1, true);
  reference::TickHooks hooks(world.world());  // a second hook set only to build a stepper on the same world
  reference::MultiBodyStepper stepper(world.world(), hooks);
  EXPECT_TRUE(stepper.lean());
  btSphereShape shape(0.1);
  btCollisionObject object;
  object.setCollisionShape(&shape);
  world.world().addCollisionObject(&object);
  EXPECT_FALSE(stepper.lean());
  world.world().removeCollisionObject(&object);
  EXPECT_TRUE(stepper.lean());
}

}  // namespace
}  // namespace castor::bench
