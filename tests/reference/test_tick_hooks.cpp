// Tests plugin/src/reference/tick_hooks.cpp: several TickHooks on one world, destroyed in any order;
// forces that last one internal step however stepSimulation is called; step limits.
#include "castor/reference/tick_hooks.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "castor/core/errors.hpp"

namespace castor::reference {
namespace {

struct World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  void step() { world.stepSimulation(0.001, 0, 0.001); }
};

std::string g_log;
void userCallback(btDynamicsWorld*, btScalar) { g_log += "u"; }
void userPostCallback(btDynamicsWorld*, btScalar) { g_log += "p"; }

// A free body of 2 kg (a base without links) and a pendulum-like second link on a revolute
// joint, so base forces, link forces and joint torques are all exercised.
std::unique_ptr<btMultiBody> twoLinkBody() {
  auto mb = std::make_unique<btMultiBody>(1, 2.0, btVector3(0.02, 0.03, 0.04), /*fixedBase=*/false, /*canSleep=*/false);
  mb->setupRevolute(0, 0.5, btVector3(0.001, 0.002, 0.003), -1, btQuaternion::getIdentity(), btVector3(0, 0, 1),
                    btVector3(0.1, 0, 0), btVector3(0.1, 0, 0), /*disableParentCollision=*/true);
  mb->finalizeMultiDof();
  mb->setLinearDamping(0.0);
  mb->setAngularDamping(0.0);
  return mb;
}

}  // namespace

TEST(TickHooks, SeveralOnOneWorldRunNewestFirstThenTheWorldsOwn) {
  World w;
  w.world.setInternalTickCallback(&userCallback, nullptr, true);
  g_log.clear();
  auto a = std::make_unique<TickHooks>(w.world);
  a->add([](double, double) { g_log += "a"; });
  auto b = std::make_unique<TickHooks>(w.world);
  b->add([](double, double) { g_log += "b"; });
  auto c = std::make_unique<TickHooks>(w.world);
  c->add([](double, double) { g_log += "c"; });
  w.step();
  EXPECT_EQ(g_log, "cbau");
  // Out of order: the middle one, then the oldest, then the newest.
  b.reset();
  g_log.clear();
  w.step();
  EXPECT_EQ(g_log, "cau");
  a.reset();
  g_log.clear();
  w.step();
  EXPECT_EQ(g_log, "cu");
  EXPECT_NEAR(c->time(), 0.003, 1e-15);
  c.reset();
  g_log.clear();
  w.step();
  EXPECT_EQ(g_log, "u");  // the world's own callback is back
}

TEST(TickHooks, NewestGoingFirstHandsTheWorldBackToTheOlder) {
  World w;
  g_log.clear();
  auto a = std::make_unique<TickHooks>(w.world);
  a->add([](double, double) { g_log += "a"; });
  {
    TickHooks b(w.world);
    b.add([](double, double) { g_log += "b"; });
    w.step();
  }
  w.step();
  EXPECT_EQ(g_log, "baa");
  a.reset();
  g_log.clear();
  w.step();
  EXPECT_EQ(g_log, "");
}

// A hook adding a constant force, torque and joint torque before every internal step: with the
// multibody's forces kept per step, stepSimulation(4 ms, 4, 1 ms) gives what four single steps of
// 1 ms give, to the last bit (without, the k-th substep feels k times the load), and a force the
// program applied before the call acts in all four substeps, as Bullet has it.
TEST(TickHooks, KeptForcesActOncePerInternalStep) {
  const btVector3 F(0.3, -0.2, 0.7), T(0.01, 0.02, -0.03), U(-0.1, 0.05, 0.0);
  auto run = [&](bool substeps, bool keep) {
    World w;
    w.world.setGravity(btVector3(0, 0, -9.81));
    auto mb = twoLinkBody();
    w.world.addMultiBody(mb.get());
    btVector3 v, omega;
    double qd = 0.0;
    {
      TickHooks hooks(w.world);
      if (keep) hooks.keepForcesPerStep(*mb);
      hooks.add([&](double, double) {
        mb->addBaseForce(F);
        mb->addLinkTorque(0, T);
        mb->addJointTorque(0, 0.05);
      });
      for (int call = 0; call < 25; ++call) {
        if (substeps) {
          mb->addBaseForce(U);  // the program's own, for the whole call
          w.world.stepSimulation(0.004, 4, 0.001);
        } else {
          for (int k = 0; k < 4; ++k) {
            mb->addBaseForce(U);
            w.world.stepSimulation(0.001, 0, 0.001);
          }
        }
      }
      EXPECT_NEAR(hooks.time(), 0.1, 1e-12);
      // The centre of mass's velocity: the base's and the link's, weighted by their masses.
      btAlignedObjectArray<btVector3> link_omega, link_v;
      link_omega.resize(2);
      link_v.resize(2);
      mb->compTreeLinkVelocities(&link_omega[0], &link_v[0]);
      v = (mb->getBaseMass() * mb->getBaseVel() + mb->getLinkMass(0) * mb->localDirToWorld(0, link_v[1])) /
          (mb->getBaseMass() + mb->getLinkMass(0));
      omega = mb->getBaseOmega();
      qd = mb->getJointVel(0);
    }
    w.world.removeMultiBody(mb.get());
    return std::array<double, 7>{v.x(), v.y(), v.z(), omega.x(), omega.y(), omega.z(), qd};
  };
  const auto single = run(false, true), kept = run(true, true), piled = run(true, false);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(kept[i], single[i]) << i;
  EXPECT_GT(std::abs(piled[0] - single[0]), 0.5 * std::abs(single[0]));  // 2.5 times the hook's force on average
  // The centre of mass under the constant net force: v_x = (F_x + U_x) t / (m_base + m_link), to
  // the first-order drift of momentum that an explicit step of the spinning two-body system has.
  EXPECT_NEAR(single[0], (F.x() + U.x()) * 0.1 / 2.5, 1e-3 * 0.008);
}

// A post-tick callback the program had, or set after castor's, keeps running after ours.
TEST(TickHooks, TheProgramsPostTickCallbackKeepsRunning) {
  World w;
  w.world.setInternalTickCallback(&userPostCallback, nullptr, /*isPreTick=*/false);
  g_log.clear();
  {
    TickHooks a(w.world);
    a.add([](double, double) { g_log += "a"; });
    w.step();
    EXPECT_EQ(g_log, "ap");
    w.world.setInternalTickCallback(&userCallback, nullptr, /*isPreTick=*/false);  // replaces ours
    w.step();
    EXPECT_EQ(g_log, "apau");  // taken behind ours from the next step on
  }
  g_log.clear();
  w.step();
  EXPECT_EQ(g_log, "u");
}

// An internal step past a limit throws before any hook runs or anything moves, and leaves no
// force behind; steps within it go on.
TEST(TickHooks, StepPastTheLimitIsRefusedBeforeAnythingMoves) {
  World w;
  w.world.setGravity(btVector3(0, 0, -9.81));
  auto mb = twoLinkBody();
  w.world.addMultiBody(mb.get());
  {
    TickHooks hooks(w.world);
    hooks.keepForcesPerStep(*mb);
    int calls = 0;
    hooks.add([&](double, double) { ++calls; });
    hooks.limitStep(0.002, "the test's hooks", "the test's spring", "Step with at most 2 ms.");
    EXPECT_EQ(hooks.maxStep_s(), 0.002);
    try {
      w.world.stepSimulation(1.0 / 60, 0);
      FAIL() << "a 16.7 ms step passed";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                "the test's hooks: stepSimulation: the world's internal step is 0.01666666667 s, longer than the 0.002 s "
                "that the test's spring is stable for; refused before anything moved. Step with at most 2 ms.");
    }
    EXPECT_EQ(calls, 0);
    EXPECT_EQ(mb->getBaseVel().length(), 0.0);
    EXPECT_EQ(mb->getBaseForce().length(), 0.0);  // gravity, added before the substeps, went with the call
    w.world.stepSimulation(0.004, 2, 0.002);
    EXPECT_EQ(calls, 2);
    EXPECT_NEAR(mb->getBaseVel().z(), -9.81 * 0.004, 1e-12);
  }
  w.world.removeMultiBody(mb.get());
}

}  // namespace castor::reference
