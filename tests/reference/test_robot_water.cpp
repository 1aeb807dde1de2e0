// Tests plugin/src/reference/water.cpp on castor's own robot, bullet_robot.cpp and tick_hooks.cpp:
// the water in a user's own Bullet world, its hook running every internal step, and the link
// velocities it reads agreeing with an independent Newton-Euler outward pass.
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <gtest/gtest.h>

#include "castor/dynamics/newton_euler.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/water_loads.hpp"
#include "castor/reference/bullet_robot.hpp"
#include "castor/reference/water.hpp"
#include "castor/reference/tick_hooks.hpp"
#include "world_fixture.hpp"

using namespace castor;
using namespace castor::reference;

namespace {

struct UserWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

int g_user_callback_calls = 0;
void userCallback(btDynamicsWorld*, btScalar) { ++g_user_callback_calls; }

}  // namespace

TEST(RobotWater, RunsBeforeEveryInternalStepAndKeepsTheUsersCallback) {
  const scene::Scene sc = test::sceneWith({});
  const gait::Gait gait = sc.makeGait();
  UserWorld w;
  int user_data = 42;
  w.world.setInternalTickCallback(&userCallback, &user_data, /*isPreTick=*/true);
  BulletRobot robot(sc.robot, false, robot::Pose::Identity());
  w.world.addMultiBody(robot.multiBody());
  {
    TickHooks hooks(w.world);
    Water hydro(w.world, robot, hydro::WaterLoads{}, gait, Vec3::Zero());
    int calls = 0;
    hooks.add([&](double t, double dt) {
      hydro.apply(t, dt);
      ++calls;
    });
    g_user_callback_calls = 0;
    w.world.stepSimulation(4 * 0.001, 4, 0.001);  // four internal substeps
    EXPECT_EQ(calls, 4);
    EXPECT_EQ(g_user_callback_calls, 4);
    EXPECT_NEAR(hooks.time(), 0.004, 1e-15);
    EXPECT_EQ(w.world.getWorldUserInfo(), &user_data);
  }
  w.world.removeMultiBody(robot.multiBody());
}

TEST(BulletRobot, LinkVelocitiesAgreeWithNewtonEulerKinematics) {
  const scene::Scene sc = test::sceneWith({});
  robot::Pose T = robot::Pose::Identity();
  T.linear() = rotationFromEuler({0.2, -0.3, 0.7});
  T.translation() = Vec3(0.3, -0.2, 0.1);
  BulletRobot robot(sc.robot, false, T);
  const auto n = static_cast<Eigen::Index>(sc.robot.numJoints());
  Eigen::VectorXd q(n), qd(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    q[j] = 0.1 * static_cast<double>(j) - 0.3;
    qd[j] = 0.7 - 0.13 * static_cast<double>(j);
    robot.setJointState(static_cast<int>(j), q[j], qd[j]);
  }
  robot.multiBody()->setBaseVel(btVector3(0.11, -0.05, 0.02));
  robot.multiBody()->setBaseOmega(btVector3(0.3, 0.2, -0.4));
  std::vector<LinkState> states;
  robot.linkStates(states);

  dynamics::BaseMotion base;
  base.T_W_root = robot.rootPose_W();
  base.v_W = robot.rootOriginVelocity_W();
  base.omega_W = robot.rootOmega_W();
  dynamics::NewtonEuler ne(sc.robot);
  ne.kinematics(base, q, qd, Eigen::VectorXd::Zero(n));
  for (std::size_t i = 0; i < states.size(); ++i) {
    const dynamics::LinkKinematics& k = ne.links()[i];
    EXPECT_TRUE(states[i].p_WPo.isApprox(k.p_com_W, 1e-12)) << sc.robot.links[i].name;
    EXPECT_TRUE(states[i].v_W.isApprox(k.v_com_W, 1e-12)) << sc.robot.links[i].name;
    EXPECT_TRUE(states[i].omega_W.isApprox(k.omega_W, 1e-12)) << sc.robot.links[i].name;
    const Mat3 R_WL = states[i].R_WP * robot.T_LP(static_cast<int>(i)).linear().transpose();
    EXPECT_TRUE(R_WL.isApprox(k.T_WL.linear(), 1e-12)) << sc.robot.links[i].name;
  }
}

TEST(BulletRobot, CurrentLinkStatesFollowEveryChangeOfBulletsState) {
  const scene::Scene sc = test::sceneWith({});
  robot::Pose T = robot::Pose::Identity();
  T.linear() = rotationFromEuler({-0.4, 0.25, 1.1});
  T.translation() = Vec3(-0.1, 0.4, 0.2);
  BulletRobot robot(sc.robot, false, T);
  for (int j = 0; j < static_cast<int>(sc.robot.numJoints()); ++j) robot.setJointState(j, 0.2 - 0.07 * j, 0.09 * j - 0.5);
  robot.multiBody()->setBaseVel(btVector3(-0.2, 0.07, 0.03));
  robot.multiBody()->setBaseOmega(btVector3(-0.1, 0.5, 0.25));
  // Same operations in the same order as a fresh linkStates: equal to the last bit.
  auto expectFresh = [&robot, &sc](const char* after) {
    std::vector<LinkState> fresh;
    robot.linkStates(fresh);
    const std::vector<LinkState>& cur = robot.currentLinkStates();
    ASSERT_EQ(cur.size(), fresh.size());
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      EXPECT_TRUE(cur[i].R_WP == fresh[i].R_WP && cur[i].p_WPo == fresh[i].p_WPo && cur[i].v_W == fresh[i].v_W &&
                  cur[i].omega_W == fresh[i].omega_W)
          << sc.robot.links[i].name << " after " << after;
    }
  };
  expectFresh("the first call");
  const auto moved = static_cast<std::size_t>(sc.robot.joints[3].child_link);
  const Vec3 omega_before = robot.currentLinkStates()[moved].omega_W;
  expectFresh("no change");
  robot.setJointState(3, 0.31, -1.2);
  expectFresh("a joint's position and speed");
  EXPECT_FALSE(robot.currentLinkStates()[moved].omega_W == omega_before);
  robot.multiBody()->setJointVel(7, 2.5);
  expectFresh("a joint speed alone");
  robot.multiBody()->setBaseOmega(btVector3(0.4, -0.3, 0.1));
  expectFresh("the base's angular velocity");
  robot.multiBody()->setBasePos(btVector3(1.0, 2.0, -3.0));
  expectFresh("the base's position");
  robot.multiBody()->setWorldToBaseRot(btQuaternion(btVector3(1, 1, 0).normalized(), 0.6));
  expectFresh("the base's orientation");
  robot.multiBody()->stepPositionsMultiDof(1e-3);
  expectFresh("a position step");
}

// The joint drive's feed-forward runs Newton-Euler on the link states Bullet's state gives
// (currentLinkStates) instead of on the joint positions: two kinematics that must give the same
// torques, for a general state with fluid wrenches on every link.
TEST(BulletRobot, NewtonEulerOnBulletsLinkStatesGivesTheTorquesOfTheJointPositions) {
  const scene::Scene sc = test::sceneWith({});
  robot::Pose T = robot::Pose::Identity();
  T.linear() = rotationFromEuler({0.35, 0.2, -0.8});
  T.translation() = Vec3(0.2, 0.1, -0.4);
  BulletRobot robot(sc.robot, false, T);
  const auto n = static_cast<Eigen::Index>(sc.robot.numJoints());
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    q[j] = 0.45 - 0.11 * static_cast<double>(j);
    qd[j] = 0.08 * static_cast<double>(j) - 0.6;
    qdd[j] = 3.0 - 0.7 * static_cast<double>(j);
    robot.setJointState(static_cast<int>(j), q[j], qd[j]);
  }
  robot.multiBody()->setBaseVel(btVector3(0.21, -0.04, 0.06));
  robot.multiBody()->setBaseOmega(btVector3(-0.35, 0.15, 0.5));
  std::vector<Wrench> ext(sc.robot.links.size());
  for (std::size_t i = 0; i < ext.size(); ++i) {
    const double s = static_cast<double>(i) + 1.0;
    ext[i].force_N = Vec3(0.3 * s, -0.2, 0.1 * s - 0.5);
    ext[i].moment_Nm = Vec3(0.01, -0.004 * s, 0.002 * s);
  }
  const Vec3 g(0.0, 0.0, -9.81);

  dynamics::BaseMotion base;
  base.T_W_root = robot.rootPose_W();
  base.v_W = robot.rootOriginVelocity_W();
  base.omega_W = robot.rootOmega_W();
  dynamics::NewtonEuler from_q(sc.robot);
  from_q.inverseDynamics(base, q, qd, qdd, ext, g);

  const std::vector<LinkState>& states = robot.currentLinkStates();
  std::vector<dynamics::LinkMotion> motion(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    motion[i].R_WL = states[i].R_WP * robot.T_LP(static_cast<int>(i)).linear().transpose();
    motion[i].p_com_W = states[i].p_WPo;
    motion[i].v_com_W = states[i].v_W;
    motion[i].omega_W = states[i].omega_W;
  }
  dynamics::NewtonEuler from_states(sc.robot);
  from_states.inverseDynamics(motion, qd, qdd, Vec3::Zero(), Vec3::Zero(), ext, g);

  const Eigen::VectorXd tau = from_q.torques();
  EXPECT_GT(tau.cwiseAbs().minCoeff(), 1e-4);  // every joint loaded: nothing compared trivially
  EXPECT_LT((from_states.torques() - tau).cwiseAbs().maxCoeff(), 1e-11 * tau.cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < states.size(); ++i) {
    EXPECT_TRUE(from_states.links()[i].a_com_W.isApprox(from_q.links()[i].a_com_W, 1e-11)) << sc.robot.links[i].name;
    EXPECT_TRUE(from_states.links()[i].alpha_W.isApprox(from_q.links()[i].alpha_W, 1e-11)) << sc.robot.links[i].name;
  }
}

TEST(RobotWater, FootWrenchIsTheForceLawAtTheFootsVelocity) {
  const scene::Scene sc = test::sceneWith({});
  const gait::Gait gait = sc.makeGait();
  UserWorld w;
  BulletRobot robot(sc.robot, true, robot::Pose::Identity());
  w.world.addMultiBody(robot.multiBody());
  const int ankle = sc.robot.jointIndex("left_ankle");
  robot.setJointState(ankle, 0.3, 2.1);
  hydro::WaterLoads cfg;
  cfg.density_kgm3 = 1003.0;
  cfg.current.mean_W = Vec3(0.05, 0.02, 0.0);
  hydro::WaterLoads::Foot foot;
  foot.link = sc.robot.linkIndex("left_foot");
  foot.geometry_L = sc.feet[0].geometry;
  foot.geometry_L.centre_L = Vec3(0.004, 0.002, -0.05);  // off the centre of mass, so moments differ
  foot.geometry_L.blade_elements = 3;
  foot.web = {0, 0.0041, 0.0041};  // the same area whatever the web's extension
  cfg.feet.push_back(foot);
  Water plugin(w.world, robot, cfg, gait, Vec3::Zero());
  plugin.compute(0.0, 0.001);

  // Independent: the foot rotates about the ankle at 2.1 rad/s; evaluate the force law there.
  dynamics::NewtonEuler ne(sc.robot);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(10), qd = Eigen::VectorXd::Zero(10);
  q[ankle] = 0.3;
  qd[ankle] = 2.1;
  ne.kinematics(dynamics::BaseMotion{}, q, qd, Eigen::VectorXd::Zero(10));
  const dynamics::LinkKinematics& k = ne.links()[static_cast<std::size_t>(foot.link)];
  RigidState s;
  s.p_WLo = k.T_WL.translation();
  s.R_WL = k.T_WL.linear();
  s.omega_W = k.omega_W;
  s.v_W = k.v_com_W + k.omega_W.cross(k.T_WL.translation() - k.p_com_W);  // velocity of the link origin
  const hydro::FootLoad expected = hydro::footLoad(foot.geometry_L, s, cfg.current.mean_W, 0.0041, 1003.0, foot.law);
  const Wrench& got = plugin.wrenches_W()[static_cast<std::size_t>(foot.link)];
  ASSERT_GT(expected.wrench_W.force_N.norm(), 0.01);
  EXPECT_TRUE(got.force_N.isApprox(expected.wrench_W.force_N, 1e-12));
  // Moments: the plugin's is about the centre of mass, the law's about the link origin.
  const Vec3 r_origin_com = k.p_com_W - k.T_WL.translation();
  const Vec3 expected_moment = expected.wrench_W.moment_Nm - r_origin_com.cross(expected.wrench_W.force_N);
  ASSERT_GT(expected_moment.norm(), 1e-4);
  EXPECT_TRUE(got.moment_Nm.isApprox(expected_moment, 1e-12));
  w.world.removeMultiBody(robot.multiBody());
}

// Buoyancy per link: -rho V g at the centre of buoyancy, as a force at the centre of mass and a
// moment about it, checked against the link poses of an independent Newton-Euler pass. Gravity
// along z (the plugin's two-row shortcut) and tilted (the general cross product).
TEST(RobotWater, BuoyancyIsTheDisplacedWeightAtEachCentreOfBuoyancy) {
  const scene::Scene sc = test::sceneWith({});
  const gait::Gait gait = sc.makeGait();
  robot::Pose T = robot::Pose::Identity();
  T.linear() = rotationFromEuler({0.3, -0.2, 0.5});
  T.translation() = Vec3(0.1, -0.3, 0.2);
  const auto n = static_cast<Eigen::Index>(sc.robot.numJoints());
  Eigen::VectorXd q(n);
  for (Eigen::Index j = 0; j < n; ++j) q[j] = 0.15 * static_cast<double>(j) - 0.6;
  for (const Vec3& g_W : {Vec3(0.0, 0.0, -9.81), Vec3(1.2, -0.7, -9.7)}) {
    UserWorld w;
    w.world.setGravity(btVector3(g_W.x(), g_W.y(), g_W.z()));  // what the water's buoyancy opposes
    BulletRobot robot(sc.robot, false, T);
    w.world.addMultiBody(robot.multiBody());
    for (Eigen::Index j = 0; j < n; ++j) robot.setJointState(static_cast<int>(j), q[j], 0.0);
    hydro::WaterLoads cfg;
    cfg.density_kgm3 = 1012.0;
    for (std::size_t i = 0; i < sc.robot.links.size(); ++i) {
      // General centres: off every principal axis, different per link.
      const double s = static_cast<double>(i);
      cfg.buoyancy.push_back(
          {static_cast<int>(i), 1e-5 * (2.0 + s), Vec3(0.01 - 0.002 * s, 0.004 + 0.001 * s, -0.03 + 0.005 * s)});
    }
    Water plugin(w.world, robot, cfg, gait, Vec3::Zero());
    plugin.compute(0.0, 0.001);

    dynamics::BaseMotion base;
    base.T_W_root = robot.rootPose_W();
    dynamics::NewtonEuler ne(sc.robot);
    ne.kinematics(base, q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    for (const hydro::WaterLoads::Buoyancy& b : cfg.buoyancy) {
      const dynamics::LinkKinematics& k = ne.links()[static_cast<std::size_t>(b.link)];
      const Vec3 F_W = -cfg.density_kgm3 * b.volume_m3 * g_W;
      const Vec3 M_W = (k.T_WL * b.centre_L - k.p_com_W).cross(F_W);
      const Wrench& got = plugin.wrenches_W()[static_cast<std::size_t>(b.link)];
      const std::string& name = sc.robot.links[static_cast<std::size_t>(b.link)].name;
      EXPECT_TRUE(got.force_N.isApprox(F_W, 1e-14)) << name;
      ASSERT_GT(M_W.norm(), 1e-5) << name;
      EXPECT_LT((got.moment_Nm - M_W).norm(), 1e-12 * M_W.norm()) << name << " g = " << g_W.transpose();
    }
    w.world.removeMultiBody(robot.multiBody());
  }
}
