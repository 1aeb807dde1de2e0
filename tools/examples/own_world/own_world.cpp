// castor's robot, water and joint drive in a Bullet program of your own.
//
// You build the btMultiBodyDynamicsWorld; castor::addToWorld adds a scene's robot to it with its
// water and drive, each a hook that runs before every internal step (its loads act for that step
// alone, however many substeps a stepSimulation call takes), and takes them out again when the
// returned object goes. This program checks two things a user would: the paper's robot,
// legs held and without the scene's trim ballast, stays at rest in still water (it is neutrally
// buoyant), and towed at 0.5 N with only the hull's forces it reaches the speed the scene's drag
// fit predicts (the scene's [body] cfd_fit_x, c0 + c1 u + c2 u^2 = 0.5 N). Exit status 0 if both
// hold, 1 if not, 2 for bad input.
// Build: CMakeLists.txt next to this file (find_package(castor)).
// Run:   own_world path/to/scenes/alternate.toml
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "castor/core/errors.hpp"
#include "castor/reference/swimmer.hpp"
#include "castor/scene/scene_loader.hpp"

namespace {

// The robot's body-frame velocity after `seconds` in a fresh world of your own.
castor::Vec3 swim(const std::string& scene_file, const std::vector<std::string>& sets, double seconds) {
  // Your world, as you would build it anyway.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81));  // the scene's gravity: addToWorld checks they agree

  std::vector<castor::scene::Override> overrides;
  for (const std::string& s : sets) overrides.push_back(castor::scene::parseOverride(s));
  auto swimmer = castor::addToWorld(world, castor::scene::loadScene(scene_file, overrides));
  // Bullet's usual pattern: one call per 60 Hz frame, run as 1 ms internal steps (the scene's
  // simulation.dt); each gets the water's and the drive's loads once. A step past the scene's
  // stability limit (stepSimulation(1.0 / 60, 0), one step of 16.7 ms) would throw InputError.
  for (long frame = 0; frame < std::lround(seconds * 60); ++frame) world.stepSimulation(1.0 / 60, 20, 0.001);
  return swimmer->posture().v_B;
}  // the swimmer leaves the world here, before the world goes

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENE.toml\n", argv[0]);
    return 2;
  }
  try {
    const castor::Vec3 still = swim(argv[1], {"gait.type=none", "ballast.mass=0"}, 5.0);
    std::printf("still water, legs held, 5 s: |v| = %.2e m/s (at rest within 1 mm/s)\n", still.norm());

    const std::vector<std::string> tow = {"gait.type=none",        "ballast.mass=0",          "hydro.feet=false",
                                          "hydro.limb_drag=false", "hydro.munk_moment=false", "body.tow_force=[0.5, 0, 0]"};
    const castor::Vec3 towed = swim(argv[1], tow, 20.0);
    // The drag fit's terminal speed at 0.5 N, the positive root of c2 u^2 + c1 u + c0 - 0.5 = 0.
    std::vector<castor::scene::Override> overrides;
    for (const std::string& s : tow) overrides.push_back(castor::scene::parseOverride(s));
    const auto& c = castor::scene::loadScene(argv[1], overrides).body.cfd.x;
    const double u_fit = (-c[1] + std::sqrt(c[1] * c[1] - 4 * c[2] * (c[0] - 0.5))) / (2 * c[2]);
    std::printf("towed at 0.5 N for 20 s: u = %.4f m/s (the CFD fit predicts %.4f m/s)\n", towed.x(), u_fit);
    return still.norm() < 1e-3 && std::abs(towed.x() - u_fit) < 0.01 * u_fit ? 0 : 1;
  } catch (const castor::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
