// Tests plugin/src/reference/water.cpp: castor::addWater on multibodies the tests build with
// Bullet's own API, against forces written out here.
#include "castor/reference/water.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <tuple>

#include "castor/core/errors.hpp"
#include "castor/reference/bullet_robot.hpp"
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
};

constexpr double kBoxMass = 2.0, kFinMass = 0.1;

// A 0.4 x 0.2 x 0.1 m box (the base) with one fin fixed 0.25 m behind its centre (link 0).
std::unique_ptr<btMultiBody> boxWithFin() {
  auto box = [](double m, double a, double b, double c) {
    return btVector3(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12);
  };
  auto mb = std::make_unique<btMultiBody>(1, kBoxMass, box(kBoxMass, 0.4, 0.2, 0.1), /*fixedBase=*/false, /*canSleep=*/false);
  mb->setupFixed(0, kFinMass, box(kFinMass, 0.004, 0.1, 0.1), -1, btQuaternion::getIdentity(), btVector3(-0.2, 0, 0),
                 btVector3(-0.05, 0, 0));
  mb->finalizeMultiDof();
  mb->setLinearDamping(0.0);
  mb->setAngularDamping(0.0);
  return mb;
}

// The same box alone: a multibody without links.
std::unique_ptr<btMultiBody> bareBox() {
  auto mb = std::make_unique<btMultiBody>(0, kBoxMass, boxWithFin()->getBaseInertia(), /*fixedBase=*/false, /*canSleep=*/false);
  mb->finalizeMultiDof();
  mb->setLinearDamping(0.0);
  mb->setAngularDamping(0.0);
  return mb;
}

LinkWater fin(double cd, const Vec3& normal) {
  LinkWater l;
  l.link = 0;
  l.name = "fin";
  l.mass_kg = kFinMass;
  FootWater f;
  f.geometry.centre_L = Vec3::Zero();
  f.geometry.normal_L = normal;
  f.law.model = hydro::CoefficientModel::constant;
  f.law.constant = {cd, 0.0};
  f.area_m2 = 0.02;
  l.foot = f;
  return l;
}

}  // namespace

// Moving at u = 0.5 m/s with the fin facing the flow: drag 1/2 rho C_D A u^2 on the fin, and as
// the fin is on the box's axis the whole body decelerates by F dt / (m_box + m_fin).
TEST(Water, BoxWithOneFinGetsTheFinsDrag) {
  UserWorld w;
  w.world.setGravity(btVector3(0, 0, 0));
  auto mb = boxWithFin();
  mb->setBaseVel(btVector3(0.5, 0, 0));
  w.world.addMultiBody(mb.get());
  {
    WaterSpecs specs;
    specs.density_kgm3 = 1000.0;
    specs.links.push_back(fin(1.5, Vec3::UnitX()));
    auto water = addWater(w.world, *mb, specs);
    const double dt = 0.001;
    w.world.stepSimulation(dt, 0, dt);
    const double F = 0.5 * 1000.0 * 1.5 * 0.02 * 0.5 * 0.5;  // 3.75 N
    const Wrench& got = water->wrenches_W()[0];
    EXPECT_NEAR(got.force_N.x(), -F, 1e-12);
    EXPECT_NEAR(got.force_N.tail<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(got.moment_Nm.norm(), 0.0, 1e-12);
    EXPECT_NEAR(mb->getBaseVel().x(), 0.5 - F * dt / (kBoxMass + kFinMass), 1e-12);
    EXPECT_NEAR(mb->getBaseOmega().norm(), 0.0, 1e-12);
  }
  w.world.removeMultiBody(mb.get());
}

// A fin at 30 degrees to the flow, flat-plate law: the force is normal to the plate,
// -rho A |v| (n . v) n (docs/physics.md §4.1), and it turns the body about the box's centre.
TEST(Water, TiltedFlatPlateFinPushesNormalToItself) {
  UserWorld w;
  w.world.setGravity(btVector3(0, 0, 0));
  auto mb = boxWithFin();
  mb->setBaseVel(btVector3(0.4, 0, 0));
  w.world.addMultiBody(mb.get());
  {
    const double a = 30.0 * M_PI / 180.0;
    const Vec3 n(std::sin(a), std::cos(a), 0.0);  // plate at 30 deg to the x flow
    WaterSpecs specs;
    LinkWater l = fin(0.0, n);
    l.foot->law = hydro::CoefficientLaw{};  // flat plate
    specs.links.push_back(l);
    auto water = addWater(w.world, *mb, specs);
    water->apply(0.0);
    const Vec3 v(0.4, 0, 0);
    const Vec3 expected = -1000.0 * 0.02 * v.norm() * n.dot(v) * n;
    EXPECT_TRUE(water->wrenches_W()[0].force_N.isApprox(expected, 1e-12)) << water->wrenches_W()[0].force_N.transpose();
    w.world.stepSimulation(0.001, 0, 0.001);  // (apply above added forces too; Bullet clears them each step)
    EXPECT_GT(std::abs(mb->getBaseOmega().z()), 0.0);
  }
  w.world.removeMultiBody(mb.get());
}

// A slender segment on the fin's link, broadside to the flow: cross-flow drag 1/2 rho C_D d L u^2
// (docs/physics.md §4.6), at the segment's middle. Spinning the body adds to each point the
// velocity omega x r, and the force is the integral of the law along the segment.
TEST(Water, LimbSegmentGetsItsCrossFlowDrag) {
  UserWorld w;
  w.world.setGravity(btVector3(0, 0, 0));
  auto mb = boxWithFin();
  mb->setBaseVel(btVector3(0.6, 0, 0));
  w.world.addMultiBody(mb.get());
  {
    WaterSpecs specs;
    LinkWater l;
    l.link = 0;
    l.name = "fin";
    hydro::LimbSegment seg;
    seg.start_L = Vec3(0.0, 0.0, 0.03);  // from 3 cm above the fin's centre of mass, upwards
    seg.axis_L = Vec3::UnitZ();
    seg.length_m = 0.12;
    seg.diameter_m = 0.02;
    seg.drag_coefficient = 1.1;
    l.limbs.push_back(seg);
    specs.links.push_back(l);
    auto water = addWater(w.world, *mb, specs);
    water->apply(0.0);
    const double F = 0.5 * 1000.0 * 1.1 * 0.02 * 0.12 * 0.6 * 0.6;  // 0.4752 N
    const Wrench& got = water->wrenches_W()[0];
    EXPECT_NEAR(got.force_N.x(), -F, 1e-12);
    EXPECT_NEAR(got.force_N.tail<2>().norm(), 0.0, 1e-12);
    // About the fin's centre of mass, the force acts at the segment's middle, z = 0.09 m.
    EXPECT_NEAR(got.moment_Nm.y(), -0.09 * F, 1e-12);
    EXPECT_NEAR(got.moment_Nm.x(), 0.0, 1e-12);
    EXPECT_NEAR(got.moment_Nm.z(), 0.0, 1e-12);

    // Spinning about x at rest: the point at height z moves at w z along -y (the fin sits on the
    // box's axis), and the drag per length 1/2 rho C_D d (w z)^2 pushes it along +y. Over the
    // segment it integrates to k (z2^3 - z1^3) / 3 with k = 1/2 rho C_D d w^2, and its moment
    // about the centre of mass, -k (z2^4 - z1^4) / 4 about x.
    mb->setBaseVel(btVector3(0, 0, 0));
    mb->setBaseOmega(btVector3(2.0, 0, 0));
    water->apply(0.0);
    const double z1 = 0.03, z2 = 0.15, k = 0.5 * 1000.0 * 1.1 * 0.02 * 4.0;
    const double integral = k * (z2 * z2 * z2 - z1 * z1 * z1) / 3.0;
    EXPECT_NEAR(water->wrenches_W()[0].force_N.y(), integral, 1e-14);
    EXPECT_NEAR(water->wrenches_W()[0].moment_Nm.x(), -k * (std::pow(z2, 4) - std::pow(z1, 4)) / 4.0, 1e-14);
  }
  w.world.removeMultiBody(mb.get());
}

// Buoyancy equal to the weight holds the body still; a hull's CFD fit opposes its motion.
TEST(Water, BuoyancyAndHullOnTheBase) {
  UserWorld w;
  w.world.setGravity(btVector3(0, 0, -9.81));
  auto mb = boxWithFin();
  w.world.addMultiBody(mb.get());
  {
    WaterSpecs specs;
    LinkWater base;
    base.link = -1;
    base.mass_kg = kBoxMass;
    base.volume_m3 = (kBoxMass + kFinMass) / 1000.0;  // the fin's weight carried by the box's volume
    // Centre of buoyancy over the whole body's centre of mass, 0.25 m * 0.1 / 2.1 behind the box's.
    base.centre_of_buoyancy = Vec3(-0.25 * kFinMass / (kBoxMass + kFinMass), 0, 0);
    base.hull = HullWater{};
    base.hull->cfd.x = {0.0, 0.0, 10.0};
    base.hull->cfd.z = {0.0, 0.0, 0.0};
    specs.links.push_back(base);
    auto water = addWater(w.world, *mb, specs);
    for (int i = 0; i < 1000; ++i) w.world.stepSimulation(0.001, 0, 0.001);
    EXPECT_LT(mb->getBaseVel().norm(), 1e-9);
    EXPECT_LT(mb->getBaseOmega().norm(), 1e-9);
    mb->setBaseVel(btVector3(0.3, 0, 0));
    water->apply(0.0);
    EXPECT_NEAR(water->wrenches_W()[0].force_N.x(), -10.0 * 0.09, 1e-12);
  }
  w.world.removeMultiBody(mb.get());
}

// A neutrally buoyant box with a fin, its centre of buoyancy above its centre of mass, set off
// tilted and moving at z = -0.5 m: buoyancy, a damped hull and the fin's drag. Stepped as a user
// might, it follows the trajectory of single 1 ms steps (each internal step gets the water's
// loads once) and keeps its depth; with the loads piled up over substeps it rose 7 m in 10 s.
struct BoxRun {
  btVector3 p, v, omega;
  double t_s = 0.0;  // the water's time: the internal steps taken
};

// Calls stepSimulation(time_step_s, max_substeps, fixed_step_s) until the water has seen
// duration_s of internal steps.
BoxRun runNeutralBox(double time_step_s, int max_substeps, double fixed_step_s, double duration_s, bool towed = false) {
  UserWorld w;
  w.world.setGravity(btVector3(0, 0, -9.81));
  auto mb = boxWithFin();
  mb->setBasePos(btVector3(0, 0, -0.5));
  mb->setWorldToBaseRot(btQuaternion(btVector3(1, 0, 0), 0.2));
  mb->setBaseVel(btVector3(towed ? 0.0 : 0.3, 0.0, 0.0));
  w.world.addMultiBody(mb.get());
  BoxRun out;
  {
    WaterSpecs specs;
    LinkWater base;
    base.link = -1;
    base.mass_kg = kBoxMass;
    base.volume_m3 = (kBoxMass + kFinMass) / 1000.0;
    base.centre_of_buoyancy = Vec3(-0.25 * kFinMass / (kBoxMass + kFinMass), 0, 0.02);
    base.hull = HullWater{};
    base.hull->damping.linear << 2.0, 4.0, 4.0, 0.05, 0.05, 0.05;
    base.hull->damping.quadratic << 5.0, 10.0, 10.0, 0.0, 0.0, 0.0;
    if (towed) base.hull->tow_force_N = Vec3(0.5, 0, 0);
    specs.links.push_back(base);
    if (!towed) specs.links.push_back(fin(1.2, Vec3::UnitX()));
    auto water = addWater(w.world, *mb, specs);
    while (water->time() < duration_s - 1e-9) w.world.stepSimulation(time_step_s, max_substeps, fixed_step_s);
    out = {mb->getBasePos(), mb->getBaseVel(), mb->getBaseOmega(), water->time()};
  }
  w.world.removeMultiBody(mb.get());
  return out;
}

TEST(Water, NeutralBoxFollowsSingleStepsHoweverTheWorldIsStepped) {
  const BoxRun start = runNeutralBox(1e-3, 0, 1e-3, 1e-3);
  for (const auto& [dt, n, h] : {std::tuple{1e-3, 1, 1e-3}, {2e-3, 2, 1e-3}, {1.0 / 60, 20, 1e-3}, {0.01, 10, 1e-3}}) {
    const BoxRun r = runNeutralBox(dt, n, h, 3.0);
    const BoxRun single = runNeutralBox(1e-3, 0, 1e-3, r.t_s);  // as many 1 ms steps
    EXPECT_NEAR(single.t_s, r.t_s, 1e-12);
    EXPECT_EQ(r.p, single.p) << dt << " " << n;  // to the last bit
    EXPECT_EQ(r.v, single.v) << dt << " " << n;
    EXPECT_EQ(r.omega, single.omega) << dt << " " << n;
    EXPECT_GT(r.p.x() - start.p.x(), 0.1);  // it coasted forward
    EXPECT_NEAR(r.p.z(), -0.5, 0.01);       // and kept its depth
  }
}

// HullWater's default has no CFD fit (the beaver's lifts a hull moving forward): a neutral box
// towed at 0.5 N for 10 s keeps its depth.
TEST(Water, TowedBoxWithDefaultHullDoesNotLift) {
  EXPECT_EQ(HullWater{}.cfd.z[2], 0.0);
  const BoxRun r = runNeutralBox(1.0 / 60, 20, 1e-3, 10.0, /*towed=*/true);
  EXPECT_GT(r.v.x(), 0.1);  // towed to 0.5 N = 2 u + 5 u^2: u = 0.14 m/s
  EXPECT_NEAR(r.p.z(), -0.5, 1e-6);
}

// A hull whose damping is too stiff for the world's step: a variable 1/60 s step is refused,
// naming the hull and the limit.
TEST(Water, StepPastTheHullsLimitIsRefused) {
  UserWorld w;
  w.world.setGravity(btVector3(0, 0, -9.81));
  auto mb = boxWithFin();
  w.world.addMultiBody(mb.get());
  {
    WaterSpecs specs;
    LinkWater base;
    base.link = -1;
    base.name = "box";
    base.hull = HullWater{};
    base.hull->damping.linear[2] = 300.0;  // heave: 2 m / c = 13 ms on the 2 kg box
    specs.links.push_back(base);
    EXPECT_NEAR(waterStepLimit(*mb, specs).max_step_s, 2.0 * kBoxMass / 300.0, 1e-15);
    auto water = addWater(w.world, *mb, specs);
    try {
      w.world.stepSimulation(1.0 / 60, 0);
      ADD_FAILURE() << "a 16.7 ms step passed";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                "castor::addWater: stepSimulation: the world's internal step is 0.01666666667 s, longer than the 0.0133 s "
                "that the heave damping of the hull of specs.links[0] ('box') (300 N s/m at specs.max_speed_mps = 20 m/s, "
                "on the link's 2 kg, applied explicitly) is stable for; refused before anything moved. Step the world with "
                "stepSimulation(dt, max_substeps, fixed_step) and fixed_step <= 0.0133 s, or lower specs.max_speed_mps");
    }
    EXPECT_NO_THROW(w.world.stepSimulation(1.0 / 60, 2, 1.0 / 120));
  }
  w.world.removeMultiBody(mb.get());
}

TEST(Water, SpecsAreCheckedAgainstTheMultibody) {
  UserWorld w;
  auto mb = boxWithFin();
  auto expectError = [&](WaterSpecs specs, const std::string& message) {
    try {
      addWater(w.world, *mb, std::move(specs));
      ADD_FAILURE() << "expected: " << message;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  WaterSpecs ok;
  ok.links.push_back(fin(1.0, Vec3::UnitX()));
  expectError(ok, "castor::addWater: multibody: is not in this world (add it with world.addMultiBody first)");
  w.world.addMultiBody(mb.get());
  WaterSpecs s = ok;
  s.links[0].link = 1;
  expectError(s, "castor::addWater: specs.links[0] ('fin').link: is 1; the multibody has links -1 (base) to 0");
  s = ok;
  s.links[0].mass_kg = 0.2;
  expectError(s,
              "castor::addWater: specs.links[0] ('fin').mass_kg: is 0.2 kg but the multibody's link 0 has 0.1 kg: is the "
              "spec meant for another link?");
  s = ok;
  s.links.push_back(s.links[0]);
  s.links[1].name = "";
  expectError(s, "castor::addWater: specs.links[1].link: link 0 has a spec already; give one spec per link");
  s = ok;
  s.links[0].foot->geometry.normal_L = Vec3(1, 1, 0);
  expectError(s,
              "castor::addWater: specs.links[0] ('fin').foot.geometry.normal_L: has length 1.414213562; expected a unit vector");
  s = ok;
  s.links[0].foot->area_m2 = 0.0;
  expectError(s,
              "castor::addWater: specs.links[0] ('fin').foot.area_m2: is 0; expected a positive area in m^2 (or an "
              "area_schedule_m2)");
  s = ok;
  s.density_kgm3 = -1.0;
  expectError(s, "castor::addWater: specs.density_kgm3: is -1; expected a positive density in kg/m^3");
  s = ok;
  s.links[0].limbs.push_back(hydro::LimbSegment{});
  s.links[0].limbs[0].axis_L = Vec3(0, 0, 2);
  expectError(s, "castor::addWater: specs.links[0] ('fin').limbs[0].axis_L: has length 2; expected a unit vector");
  s.links[0].limbs[0].axis_L = Vec3::UnitZ();
  s.links[0].limbs[0].diameter_m = 0.0;
  expectError(s, "castor::addWater: specs.links[0] ('fin').limbs[0].diameter_m: is 0; expected a positive diameter in m");
  s.links[0].limbs[0].diameter_m = 0.02;
  s.links[0].limbs[0].length_m = -0.1;
  expectError(s, "castor::addWater: specs.links[0] ('fin').limbs[0].length_m: is -0.1; expected a positive length in m");
  w.world.removeMultiBody(mb.get());
}

// The beaver read from its scene by link name gets from addWater what castor's own robot gets
// from its water (the same loads moved into Bullet's frames by BulletRobot's principal frames,
// read from Bullet link by link instead of from the robot's shared pass), link by link, in a
// general state; with the hull's added mass on, the user's copy of the robot folds it itself.
class SceneSpecsByLinkName : public testing::TestWithParam<bool> {};

TEST_P(SceneSpecsByLinkName, MatchCastorsOwnRobot) {
  const bool added_mass = GetParam();
  const scene::Scene sc = test::sceneWith({std::string("hydro.added_mass=") + (added_mass ? "true" : "false"),
                                           "hydro.foot_added_mass=false", "fluid.current=[0.05, -0.02, 0.01]"},
                                          "paper_inertia.toml");  // its body inertia is diagonal in the URDF frame
  const gait::Gait gait = sc.makeGait();
  const hydro::WaterLoads loads = scene::waterLoads(sc);
  const hydro::AddedMassSplit split = hydro::splitAddedMass(loads.hull.added_mass);
  UserWorld w;
  w.world.setGravity(btVector3(0, 0, -9.81));
  robot::Pose T = robot::Pose::Identity();
  T.linear() = rotationFromEuler({0.1, -0.2, 0.3});
  // castor's (built with the folded added mass) and the user's (without: addWater folds it).
  reference::BulletRobot own(sc.robot, false, T, split.folded_mass_kg, Mat3(split.folded_inertia_kgm2.asDiagonal()));
  reference::BulletRobot users(sc.robot, false, T);
  for (reference::BulletRobot* r : {&own, &users}) {
    for (int j = 0; j < static_cast<int>(sc.robot.numJoints()); ++j) r->setJointState(j, 0.1 * j - 0.4, 0.7 - 0.2 * j);
    r->multiBody()->setBaseVel(btVector3(0.3, 0.05, -0.1));
    r->multiBody()->setBaseOmega(btVector3(0.2, -0.3, 0.1));
    w.world.addMultiBody(r->multiBody());
  }
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < sc.robot.links.size(); ++i)
    index[sc.robot.links[i].name] = reference::BulletRobot::bulletIndex(static_cast<int>(i));
  {
    Water hydro(w.world, own, loads, gait, Vec3::Zero());
    auto water = addWater(w.world, *users.multiBody(), waterSpecsFromScene(sc, *users.multiBody(), index));
    EXPECT_EQ(users.multiBody()->getBaseMass(), own.multiBody()->getBaseMass());
    const double t = 0.3;
    hydro.compute(t, 0.001);
    water->apply(t);
    ASSERT_EQ(water->specs().links.size(), sc.robot.links.size());
    std::size_t segments = 0;
    for (const LinkWater& l : water->specs().links) segments += l.limbs.size();
    EXPECT_EQ(segments, sc.limb_drag_segments.size());
    EXPECT_GT(segments, 0u);
    for (std::size_t k = 0; k < water->specs().links.size(); ++k) {
      const auto model_link = static_cast<std::size_t>(water->specs().links[k].link + 1);
      const Wrench& expected = hydro.wrenches_W()[model_link];
      const Wrench& got = water->wrenches_W()[k];
      const double scale = std::max(1e-3, expected.force_N.norm());
      EXPECT_LT((got.force_N - expected.force_N).norm(), 1e-10 * scale) << water->specs().links[k].name;
      EXPECT_LT((got.moment_Nm - expected.moment_Nm).norm(), 1e-10 * std::max(1e-4, expected.moment_Nm.norm()))
          << water->specs().links[k].name;
    }
  }
  EXPECT_EQ(users.multiBody()->getBaseMass(), sc.robot.links[0].inertial.mass_kg);  // unfolded when the water went
  w.world.removeMultiBody(own.multiBody());
  w.world.removeMultiBody(users.multiBody());
}

INSTANTIATE_TEST_SUITE_P(AddedMass, SceneSpecsByLinkName, testing::Bool(),
                         [](const testing::TestParamInfo<bool>& i) { return std::string(i.param ? "On" : "Off"); });

TEST(Water, SceneWithWebAddedMassOrUnknownLinkIsAnError) {
  auto mb = boxWithFin();
  try {
    waterSpecsFromScene(test::sceneWith({}), *mb);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "hydro.foot_added_mass");
  }
  try {
    waterSpecsFromScene(test::sceneWith({"hydro.foot_added_mass=false"}), *mb, {{"body", -1}});
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "feet.left_foot");
    EXPECT_NE(std::string(e.what()).find("link 'left_foot' is not a link of the multibody (by the names in bullet_index)"),
              std::string::npos)
        << e.what();
  }
}

// The hull's added mass on a box of your own: the isotropic part folded into the box (and taken
// out again), the remainder lagged. Towed from rest along sway, with added masses 0.5, 1.2 and
// 0.8 kg, the 2 kg box accelerates at F / (m + M_y) once the lag's transient has died: the first
// step takes F / (m + 0.5), each next one's excess is -0.7 / (m + 0.5) times the last's, which
// leaves v ahead by dt F (1 / (m + 0.5) - 1 / (m + 1.2)) / (1 + 0.7 / (m + 0.5)) = 4.1e-5 m/s.
// Neutrally buoyant, the folded mass's weight cancelled, it does not sink.
TEST(Water, HullAddedMassIsFoldedAndLagged) {
  UserWorld w;
  w.world.setGravity(btVector3(0, 0, -9.81));
  auto mb = bareBox();
  w.world.addMultiBody(mb.get());
  const double m = kBoxMass, F = 0.6;
  {
    WaterSpecs specs;
    LinkWater base;
    base.link = -1;
    base.volume_m3 = m / 1000.0;
    base.hull = HullWater{};
    base.hull->added_mass << 0.5, 1.2, 0.8, 0.003, 0.002, 0.004;
    base.hull->tow_force_N = Vec3(0, F, 0);
    specs.links.push_back(base);
    auto water = addWater(w.world, *mb, specs);
    EXPECT_EQ(mb->getBaseMass(), kBoxMass + 0.5);
    for (int i = 0; i < 120; ++i) w.world.stepSimulation(1.0 / 60, 20, 1e-3);
    const double t = water->time();
    const double ahead = 1e-3 * F * (1.0 / (m + 0.5) - 1.0 / (m + 1.2)) / (1.0 + 0.7 / (m + 0.5));
    EXPECT_NEAR(mb->getBaseVel().y(), F * t / (m + 1.2) + ahead, 1e-12);
    EXPECT_NEAR(mb->getBaseVel().x(), 0.0, 1e-12);
    EXPECT_NEAR(mb->getBasePos().z(), 0.0, 1e-9);
  }
  EXPECT_EQ(mb->getBaseMass(), kBoxMass);
  EXPECT_EQ(mb->getBaseInertia(), bareBox()->getBaseInertia());
  w.world.removeMultiBody(mb.get());
}

// A remainder at least the link's mass cannot be made stable at any step: refused, naming it.
TEST(Water, HullAddedMassThatCannotBeStableIsRefused) {
  UserWorld w;
  auto mb = boxWithFin();
  w.world.addMultiBody(mb.get());
  WaterSpecs specs;
  LinkWater base;
  base.link = -1;
  base.name = "box";
  base.hull = HullWater{};
  base.hull->added_mass << 0.5, 3.0, 0.8, 0.0, 0.0, 0.0;
  specs.links.push_back(base);
  try {
    addWater(w.world, *mb, specs);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "castor::addWater: specs.links[0] ('box').hull.added_mass: sway: the part above the folded isotropic added "
              "mass, 2.5 kg, is applied from the last step's acceleration and is not below the link's 2.5 kg with the "
              "folded part: each step would amplify the last, at any step; fold it into the multibody (build the link with "
              "it) and give the rest here");
  }
  EXPECT_EQ(mb->getBaseMass(), kBoxMass);  // untouched
  w.world.removeMultiBody(mb.get());
}

}  // namespace castor
