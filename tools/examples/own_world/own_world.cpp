// Adding castor's hydrodynamics plugin to your own Bullet program.
//
// You build the btMultiBodyDynamicsWorld; castor gives you the robot as a btMultiBody, the water
// (configured from a scene file, or field by field in a HydroConfig) and a joint drive, each a
// hook that runs before every internal step. Here the paper's robot, legs held at their offsets,
// is towed through still water at 0.5 N until it reaches the speed the paper's CFD fit predicts.
// Build: CMakeLists.txt next to this file (find_package(castor)).
// Run:   own_world path/to/scenes/alternate.toml
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <cmath>
#include <cstdio>

#include "castor/core/errors.hpp"
#include "castor/reference/hydro_plugin.hpp"
#include "castor/reference/joint_drive.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/tick_hooks.hpp"
#include "castor/scene/scene_loader.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENE.toml\n", argv[0]);
    return 2;
  }
  // Your world, as you would build it anyway.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81));

  try {
    // The robot, the water and the gait from a scene, with a tow force and the legs held still.
    using castor::scene::parseOverride;
    const castor::scene::Scene scene = castor::scene::loadScene(
        argv[1], {parseOverride("gait.type=none"), parseOverride("hydro.feet=false"), parseOverride("body.tow_force=[0.5, 0, 0]")});
    const castor::gait::Gait gait = scene.makeGait();
    castor::reference::HydroConfig water = castor::reference::hydroConfigFromScene(scene, gait);

    // 1. The robot as a btMultiBody (the body's added mass folded into its inertia).
    castor::reference::BulletRobot robot(scene.robot, /*fixed_base=*/false, castor::robot::Pose::Identity(),
                                         water.added_mass.folded_mass_kg,
                                         castor::Mat3(water.added_mass.folded_inertia_kgm2.asDiagonal()));
    for (int j = 0; j < robot.multiBody()->getNumLinks(); ++j) robot.setJointState(j, gait.joint(j, 0.0).q_rad, 0.0);
    world.addMultiBody(robot.multiBody());

    // 2. Hook the plugin and the drive in: they run before every internal step, substeps included.
    castor::reference::TickHooks hooks(world);
    castor::reference::HydroPlugin hydro(robot, water);
    castor::reference::JointDrive drive(robot, gait, castor::reference::DriveConfig{}, &hydro);
    hooks.add([&](double t, double dt) { hydro.apply(t, dt); });
    hooks.add([&](double t, double dt) { drive.apply(t, dt); });

    for (int i = 0; i < 20000; ++i) world.stepSimulation(0.001, 4, 0.001);

    // Forward speed in the body frame (the CFD fit's u) against the fit: 11.2 u^2 + 0.2 u = 0.5 N.
    const double u = (robot.rootPose_W().linear().transpose() * robot.rootOriginVelocity_W()).x();
    const double u_fit = (-0.2 + std::sqrt(0.04 + 4 * 11.2 * 0.5)) / (2 * 11.2);
    std::printf("towed at 0.5 N for 20 s: %.4f m/s (the CFD fit predicts %.4f m/s)\n", u, u_fit);
    world.removeMultiBody(robot.multiBody());
    return std::abs(u - u_fit) < 0.01 * u_fit ? 0 : 1;
  } catch (const castor::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
