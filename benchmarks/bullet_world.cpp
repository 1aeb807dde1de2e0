#include "bullet_world.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>
#include <cmath>

#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/water_loads.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::bench {

scene::Scene paperScene(const std::vector<std::string>& overrides) {
  std::vector<scene::Override> ov;
  for (const std::string& o : overrides) ov.push_back(scene::parseOverride(o));
  return scene::loadScene(std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml", ov);
}

namespace {

// Without the fluid nothing carries the robot's weight, so the bare world has no gravity: the
// robot paddles in place instead of falling (the cost of a step is the same either way).
Vec3 worldGravity(const scene::Scene& sc, bool fluid) { return fluid ? sc.gravity_W : Vec3::Zero(); }

}  // namespace

Swimmer::Swimmer(const scene::Scene& sc, btMultiBodyDynamicsWorld& world, reference::TickHooks& hooks, bool fluid,
                 const Vec3& offset_W)
    : world_(world), gait_(sc.makeGait()) {
  robot::Pose T_W_root = robot::Pose::Identity();
  T_W_root.linear() = rotationFromEuler(sc.initial_attitude);
  T_W_root.translation() = sc.initial_position_W + offset_W;
  const hydro::WaterLoads loads = scene::waterLoads(sc);
  const hydro::AddedMassSplit split = hydro::splitAddedMass(loads.hull.added_mass);
  const Vec3 counter_inertia = reference::webCounterInertia_L(sc);
  if (fluid) {
    robot_ = std::make_unique<reference::BulletRobot>(
        sc.robot, sc.fixed_base, T_W_root, split.folded_mass_kg,
        Mat3(split.folded_inertia_kgm2.asDiagonal()) + Mat3(counter_inertia.asDiagonal()));
  } else {
    robot_ = std::make_unique<reference::BulletRobot>(sc.robot, sc.fixed_base, T_W_root);
  }
  for (std::size_t j = 0; j < sc.robot.numJoints(); ++j) {
    const gait::JointTarget d = gait_.joint(j, 0.0);
    robot_->setJointState(static_cast<int>(j), d.q_rad, d.qd_radps);
  }
  robot_->multiBody()->setBaseVel(btVector3(sc.initial_velocity_W.x(), sc.initial_velocity_W.y(), sc.initial_velocity_W.z()));
  world.addMultiBody(robot_->multiBody());
  if (fluid) water_ = std::make_unique<Water>(world, *robot_, loads, gait_, counter_inertia);
  reference::DriveConfig dc;
  dc.omega_radps = 2.0 * M_PI * sc.drive.bandwidth_hz;
  dc.damping_ratio = sc.drive.damping_ratio;
  dc.feedforward = sc.drive.feedforward;
  dc.gravity_W = worldGravity(sc, fluid);
  drive_ = std::make_unique<reference::JointDrive>(*robot_, gait_, dc, water_.get());
  // The water first: the drive's feed-forward uses the wrenches it has just computed.
  if (water_) hooks.add([h = water_.get()](double t, double dt) { h->apply(t, dt); });
  if (sc.drive.enabled) hooks.add([d = drive_.get()](double t, double dt) { d->apply(t, dt); });
}

Swimmer::~Swimmer() { world_.removeMultiBody(robot_->multiBody()); }

SwimmerWorld::SwimmerWorld(const scene::Scene& sc, int robots, bool fluid) : scene_(sc) {
  world_.setGravity(btVector3(worldGravity(sc, fluid).x(), worldGravity(sc, fluid).y(), worldGravity(sc, fluid).z()));
  hooks_ = std::make_unique<reference::TickHooks>(world_);
  for (int i = 0; i < robots; ++i)
    swimmers_.push_back(std::make_unique<Swimmer>(sc, world_, *hooks_, fluid, Vec3(0.0, 1.0 * i, 0.0)));
  stepper_ = std::make_unique<reference::MultiBodyStepper>(world_, *hooks_);
}

SwimmerWorld::~SwimmerWorld() {
  stepper_.reset();
  swimmers_.clear();
  hooks_.reset();
}

void SwimmerWorld::step() { stepper_->step(scene_.dt_s); }
void SwimmerWorld::stepSimulation() { world_.stepSimulation(scene_.dt_s, 0, scene_.dt_s); }

double SwimmerWorld::maxTrackingError() const {
  double e = 0.0;
  for (const auto& s : swimmers_) e = std::max(e, s->drive().maxTrackingError());
  return e;
}

}  // namespace castor::bench
