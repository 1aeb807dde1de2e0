// Tests plugin/src/reference/swimmer.cpp: castor::addToWorld in a world the test builds itself.
#include "castor/reference/swimmer.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/reference/bullet_robot.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/water_loads.hpp"
#include "world_fixture.hpp"

namespace castor {
namespace {

struct UserWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  UserWorld() { world.setGravity(btVector3(0, 0, -9.81)); }
  void run(double seconds, double dt = 0.001) {
    for (long i = 0, n = std::lround(seconds / dt); i < n; ++i) world.stepSimulation(dt, 0, dt);
  }
};

double speed(const Swimmer& s) { return s.posture().v_B.norm(); }

int g_user_calls = 0;
void userCallback(btDynamicsWorld*, btScalar) { ++g_user_calls; }

}  // namespace

// The neutrally buoyant robot, legs held, in still water: the folded added mass is in the
// multibody, so nothing lifts it (built by hand without it, it rose at 0.6 m/s).
TEST(Swimmer, StillRobotStaysAtRest) {
  UserWorld w;
  auto swimmer = addToWorld(w.world, test::sceneWith({"gait.type=none", "ballast.mass=0"}));
  w.run(5.0);
  EXPECT_LT(speed(*swimmer), 1e-3);
  EXPECT_NEAR(swimmer->time(), 5.0, 1e-9);
}

// Towed at 0.5 N with the feet off, it reaches the CFD fit's terminal speed, with the paper's fit
// (scenes/paper_body.toml's) 11.2 u^2 + 0.2 u = 0.5 N (docs/physics.md §4.2), written out here.
TEST(Swimmer, TowedRobotReachesTheCfdFitsSpeed) {
  UserWorld w;
  auto swimmer = addToWorld(
      w.world, test::sceneWith({"gait.type=none", "hydro.feet=false", "hydro.limb_drag=false", "hydro.munk_moment=false",
                                "ballast.mass=0", "body.tow_force=[0.5, 0, 0]", "body.cfd_fit_x=[0.0, 0.2, 11.2]"}));
  w.run(20.0);
  const double u_fit = (-0.2 + std::sqrt(0.04 + 4 * 11.2 * 0.5)) / (2 * 11.2);
  EXPECT_NEAR(swimmer->posture().v_B.x(), u_fit, 0.005 * u_fit);
}

// stepSimulation in the user's world and ReferenceSimulation's lean stepper run the same hooks
// on the same robot: the same trajectory to the last bit.
TEST(Swimmer, MatchesTheReferenceSimulationExactly) {
  const scene::Scene sc = test::sceneWith({});
  reference::ReferenceSimulation sim(sc);
  UserWorld w;
  auto swimmer = addToWorld(w.world, sc);
  for (int i = 0; i < 500; ++i) {
    sim.step();
    w.world.stepSimulation(sc.dt_s, 0, sc.dt_s);
  }
  const io::PostureSample a = sim.posture(nullptr), b = swimmer->posture();
  double ra[13], rb[13];
  a.toArray(ra);
  b.toArray(rb);
  for (int i = 0; i < 13; ++i) EXPECT_EQ(ra[i], rb[i]) << "column " << i;
  EXPECT_GT(a.p_WBo.norm(), 1e-4);  // it moved (0.7 mm in the first half second of the ramp)
}

TEST(Swimmer, GravityThatDisagreesWithTheSceneIsAnError) {
  UserWorld w;
  w.world.setGravity(btVector3(0, 0, -9.8));
  try {
    addToWorld(w.world, test::sceneWith({}));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "simulation.gravity");
    EXPECT_NE(std::string(e.what()).find("the world's gravity is [0, 0, -9.8] m/s^2 but the scene's is [0, 0, -9.81]"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(w.world.getNumMultibodies(), 0);
}

// Going out of scope takes the multibody and the hooks out of the world; a callback the program
// had keeps running throughout.
TEST(Swimmer, LeavesTheWorldAsItFoundIt) {
  UserWorld w;
  w.world.setInternalTickCallback(&userCallback, nullptr, /*isPreTick=*/true);
  g_user_calls = 0;
  {
    auto swimmer = addToWorld(w.world, test::sceneWith({"gait.type=none", "ballast.mass=0"}));
    EXPECT_EQ(w.world.getNumMultibodies(), 1);
    w.run(0.003);
    EXPECT_EQ(g_user_calls, 3);
  }
  EXPECT_EQ(w.world.getNumMultibodies(), 0);
  w.run(0.002);
  EXPECT_EQ(g_user_calls, 5);
}

// Two swimmers in one world: each gets its water (without it a robot falls at g).
TEST(Swimmer, TwoInOneWorldBothGetWater) {
  UserWorld w;
  scene::Scene a = test::sceneWith({"gait.type=none", "ballast.mass=0"}), b = a;
  b.initial_position_W = Vec3(0.0, 2.0, 0.0);
  auto first = addToWorld(w.world, a);
  auto second = addToWorld(w.world, b);
  w.run(0.5);
  EXPECT_LT(speed(*first), 1e-3);
  EXPECT_LT(speed(*second), 1e-3);
  first.reset();  // the older one goes first; the newer keeps its water
  w.run(0.5);
  EXPECT_LT(speed(*second), 1e-3);
  EXPECT_NEAR(second->posture().p_WBo.y(), 2.0, 1e-3);
}

// However the user steps the world, the robot follows castor run's trajectory (the reference
// simulator's single steps of simulation.dt): each internal step gets the water's and the drive's
// loads once. Compared after every call, over 3 s of the alternate gait (the ramp and a cycle and
// a half of full strokes).
struct Stepping {
  double time_step_s;
  int max_substeps;
  double fixed_step_s;
  const char* name;
};

class AddToWorldStepping : public testing::TestWithParam<Stepping> {};

TEST_P(AddToWorldStepping, FollowsCastorRunsTrajectory) {
  const Stepping st = GetParam();
  const scene::Scene sc = test::sceneWith({});
  reference::ReferenceSimulation sim(sc);
  UserWorld w;
  auto swimmer = addToWorld(w.world, sc);
  double worst = 0.0;
  long steps = 0;
  for (int call = 0; swimmer->time() < 3.0; ++call) {
    w.world.stepSimulation(st.time_step_s, st.max_substeps, st.fixed_step_s);
    const long done = std::lround(swimmer->time() / sc.dt_s);
    for (; steps < done; ++steps) sim.step();
    const io::PostureSample a = sim.posture(nullptr), b = swimmer->posture();
    double ra[13], rb[13];
    a.toArray(ra);
    b.toArray(rb);
    for (int i = 0; i < 13; ++i) worst = std::max(worst, std::abs(ra[i] - rb[i]));
  }
  EXPECT_EQ(worst, 0.0) << st.name;                   // to the last bit: each internal step adds the same numbers
  EXPECT_GT(sim.posture(nullptr).p_WBo.norm(), 0.1);  // it swam (0.27 m in 3 s)
}

INSTANTIATE_TEST_SUITE_P(UserCalls, AddToWorldStepping,
                         testing::Values(Stepping{1e-3, 1, 1e-3, "OneMsOneSubstep"}, Stepping{1e-3, 0, 0.0, "OneMsVariable"},
                                         Stepping{2e-3, 2, 1e-3, "TwoMsTwoSubsteps"},
                                         Stepping{1.0 / 60, 20, 1e-3, "SixtiethWithOneMsSubsteps"}),
                         [](const testing::TestParamInfo<Stepping>& i) { return std::string(i.param.name); });

// A variable step of 1/60 s is past the joint drive's limit: refused, naming the limit, before
// anything moved; the world then steps on within it.
TEST(Swimmer, VariableStepPastTheLimitIsRefusedNamingIt) {
  const scene::Scene sc = test::sceneWith({});
  const reference::StepLimit limit = reference::stepLimit(sc);
  EXPECT_GT(limit.max_step_s, sc.dt_s);
  EXPECT_LT(limit.max_step_s, 1.0 / 60);
  UserWorld w;
  auto swimmer = addToWorld(w.world, sc);
  const io::PostureSample before = swimmer->posture();
  try {
    w.world.stepSimulation(1.0 / 60, 0);
    FAIL() << "a 16.7 ms step passed";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("stepSimulation: the world's internal step is 0.01666666667 s, longer than the " +
                        numberText(limit.max_step_s, 3) +
                        " s that the joint drive's PD (drive.bandwidth_hz = " + numberText(sc.drive.bandwidth_hz)),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("fixed_step <= " + numberText(limit.max_step_s, 3) + " s"), std::string::npos) << what;
  }
  EXPECT_EQ(swimmer->time(), 0.0);
  EXPECT_EQ(swimmer->posture().p_WBo, before.p_WBo);
  EXPECT_EQ(swimmer->multiBody()->getBaseForce().length(), 0.0);
  w.world.stepSimulation(1.0 / 60, 20, 1e-3);
  EXPECT_NEAR(swimmer->time(), 0.016, 1e-12);
}

// A world already stepped with Bullet's default fixed step, 1/60 s, is refused at attach.
TEST(Swimmer, WorldSteppedPastTheLimitIsRefusedAtAttach) {
  UserWorld w;
  w.world.stepSimulation(1.0 / 60);
  try {
    addToWorld(w.world, test::sceneWith({}));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "castor::addToWorld");
    EXPECT_NE(std::string(e.what()).find("the world was last stepped with a fixed step of 0.01666666667 s, longer than"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(w.world.getNumMultibodies(), 0);
}

// What a program assembling the parts by hand could get wrong is now an error.
TEST(RobotWater, RobotWithoutTheFoldedAddedMassIsAnError) {
  const scene::Scene sc = test::sceneWith({});
  const gait::Gait gait = sc.makeGait();
  UserWorld w;
  reference::BulletRobot robot(sc.robot, false, robot::Pose::Identity());  // folded mass forgotten
  w.world.addMultiBody(robot.multiBody());
  try {
    Water water(w.world, robot, scene::waterLoads(sc), gait, reference::webCounterInertia_L(sc));
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "castor::Water: the robot's folded added mass");
    EXPECT_NE(std::string(e.what()).find("folds 0.893 kg of added mass into the body, but the BulletRobot was built with 0 kg"),
              std::string::npos)
        << e.what();
  }
  w.world.removeMultiBody(robot.multiBody());
}

TEST(RobotWater, LinkIndexOutOfRangeIsAnError) {
  const scene::Scene sc = test::sceneWith({"hydro.added_mass=false", "hydro.foot_added_mass=false"});
  const gait::Gait gait = sc.makeGait();
  UserWorld w;
  reference::BulletRobot robot(sc.robot, false, robot::Pose::Identity());
  w.world.addMultiBody(robot.multiBody());
  hydro::WaterLoads loads = scene::waterLoads(sc);
  loads.feet[1].link = 11;
  try {
    Water water(w.world, robot, loads, gait, Vec3::Zero());
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "castor::Water: loads.feet[1].link: is 11; the robot's model links are 0 (the body) to 10");
  }
  w.world.removeMultiBody(robot.multiBody());
}

// The specs' web schedules hold their own copy of the gait, and give the one web-area function's
// areas (hydro::WebSchedule::area_m2).
TEST(RobotWater, WebSchedulesAreTheWebAreaFunctionsOnTheirOwnGait) {
  const scene::Scene sc = test::sceneWith({"hydro.foot_added_mass=false"}, "paper_inertia.toml");
  WaterSpecs specs;
  {
    auto mb = std::make_unique<reference::BulletRobot>(sc.robot, false, robot::Pose::Identity());
    std::map<std::string, int> index;
    for (std::size_t i = 0; i < sc.robot.links.size(); ++i)
      index[sc.robot.links[i].name] = reference::BulletRobot::bulletIndex(static_cast<int>(i));
    specs = waterSpecsFromScene(sc, *mb->multiBody(), index);
  }
  const gait::Gait fresh = sc.makeGait();
  const scene::FootSpec& f = sc.feet[0];
  const LinkWater* foot = nullptr;
  for (const LinkWater& l : specs.links)
    if (l.foot && l.name == sc.robot.links[static_cast<std::size_t>(f.link)].name) foot = &l;
  ASSERT_NE(foot, nullptr);
  for (double t : {0.1, 0.37, 0.8, 1.45})
    EXPECT_EQ(foot->foot->area_schedule_m2(t),
              gait::webArea(f.area_contracted_m2, f.area_extended_m2, fresh.webExtension(f.leg, t)));
}

}  // namespace castor
