#include "castor/reference/swimmer.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <cmath>

#include "bullet_convert.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/euler.hpp"
#include "castor/core/number_text.hpp"
#include "castor/reference/bullet_robot.hpp"
#include "castor/reference/joint_drive.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/reference/tick_hooks.hpp"
#include "castor/reference/water.hpp"
#include "castor/scene/water_loads.hpp"

namespace castor {

namespace {

// Gravities that should agree are shown to ten digits, where a near miss still shows.
std::string vec(const Vec3& v) {
  return "[" + numberText(v.x(), 10) + ", " + numberText(v.y(), 10) + ", " + numberText(v.z(), 10) + "]";
}

// The world's gravity is what Bullet applies to every link; buoyancy and the drive's feed-forward
// must use the same vector, so a scene that says otherwise is an error rather than a silent copy.
void checkGravity(const btMultiBodyDynamicsWorld& world, const scene::Scene& sc) {
  const Vec3 g_world = reference::bt::toEigen(world.getGravity());
  const double tol = 1e-9 * std::max(1.0, sc.gravity_W.norm());
  if ((g_world - sc.gravity_W).norm() > tol)
    throw InputError(sc.path, "simulation.gravity",
                     "castor::addToWorld: the world's gravity is " + vec(g_world) + " m/s^2 but the scene's is " +
                         vec(sc.gravity_W) +
                         " m/s^2; set one to the other (world.setGravity, or --set simulation.gravity=[...])");
}

// What a refused step's message advises: a fixed step within the limit, the scene's own.
std::string stepAdvice(const scene::Scene& sc, const reference::StepLimit& limit) {
  return "Step the world with stepSimulation(dt, max_substeps, fixed_step) and fixed_step <= " + numberText(limit.max_step_s, 3) +
         " s, such as the scene's simulation.dt = " + numberText(sc.dt_s) + " s: stepSimulation(1.0 / 60, 20, " +
         numberText(sc.dt_s) + ")";
}

// The step limit addToWorld puts on the world's internal steps, checked against the world's last
// fixed step now (a world already stepped one way is likely to go on so).
reference::StepLimit attachStepLimit(const btMultiBodyDynamicsWorld& world, const scene::Scene& sc) {
  reference::checkStepStability(sc);
  const reference::StepLimit limit = reference::stepLimit(sc);
  const double h = reference::TickHooks::lastFixedStep_s(world);
  if (h > limit.max_step_s * (1.0 + 1e-9))
    throw InputError(sc.path, "castor::addToWorld",
                     "the world was last stepped with a fixed step of " + numberText(h, 10) + " s, longer than the " +
                         numberText(limit.max_step_s, 3) + " s that " + limit.binding + " is stable for. " +
                         stepAdvice(sc, limit));
  return limit;
}

}  // namespace

struct Swimmer::Impl {
  Impl(btMultiBodyDynamicsWorld& world, scene::Scene scene, bool check_steps);
  ~Impl();

  btMultiBodyDynamicsWorld& world_;
  scene::Scene scene_;
  gait::Gait gait_;
  std::shared_ptr<control::ModulationSource> modulation_;
  std::unique_ptr<reference::BulletRobot> robot_;
  std::unique_ptr<reference::TickHooks> hooks_;
  std::unique_ptr<Water> water_;
  std::unique_ptr<reference::JointDrive> drive_;
};

Swimmer::Impl::Impl(btMultiBodyDynamicsWorld& world, scene::Scene sc, bool check_steps)
    : world_(world), scene_(std::move(sc)), gait_(scene_.makeGait()) {
  checkGravity(world_, scene_);
  reference::StepLimit limit;
  if (check_steps) limit = attachStepLimit(world_, scene_);
  if (scene_.control.enabled()) {
    // Attached before the water's configuration copies the gait, so the copies share it.
    std::vector<int> parents;
    for (const auto& j : scene_.robot.joints) parents.push_back(j.parent_link);
    modulation_ = std::make_shared<control::ModulationSource>(control::hipJoints(gait_, parents), scene_.gait.frequency_hz,
                                                              gait_.numLegs());
    gait_.attach(modulation_);
  }
  robot::Pose T_W_root = robot::Pose::Identity();
  T_W_root.linear() = rotationFromEuler(scene_.initial_attitude);
  T_W_root.translation() = scene_.initial_position_W;
  // The robot carries the part of the hull's added mass the water folds into its inertia, and the
  // counter-inertia of the webs' lagged added mass (reference/lagged_web_added_mass.hpp).
  const hydro::WaterLoads loads = scene::waterLoads(scene_);
  const hydro::AddedMassSplit split = hydro::splitAddedMass(loads.hull.added_mass);
  const Vec3 counter_inertia = reference::webCounterInertia_L(scene_);
  robot_ =
      std::make_unique<reference::BulletRobot>(scene_.robot, scene_.fixed_base, T_W_root, split.folded_mass_kg,
                                               Mat3(split.folded_inertia_kgm2.asDiagonal()) + Mat3(counter_inertia.asDiagonal()));
  for (std::size_t j = 0; j < scene_.robot.numJoints(); ++j) {
    const gait::JointTarget d = gait_.joint(j, 0.0);
    robot_->setJointState(static_cast<int>(j), d.q_rad, d.qd_radps);
  }
  // The scene's initial velocity is the body frame origin's; Bullet's base velocity is its
  // centre of mass's: v_com = v_origin + omega x (R c).
  const Vec3 omega0_W = T_W_root.linear() * scene_.initial_angular_velocity_B;
  const Vec3 c0_W = T_W_root.linear() * scene_.robot.links[0].inertial.com_L;
  robot_->multiBody()->setBaseVel(reference::bt::toBt(Vec3(scene_.initial_velocity_W + omega0_W.cross(c0_W))));
  robot_->multiBody()->setBaseOmega(reference::bt::toBt(omega0_W));
  world_.addMultiBody(robot_->multiBody());

  hooks_ = std::make_unique<reference::TickHooks>(world_);
  // The water's and the drive's loads act for the internal step they were computed for.
  hooks_->keepForcesPerStep(*robot_->multiBody());
  if (check_steps && std::isfinite(limit.max_step_s))
    hooks_->limitStep(limit.max_step_s, "castor::addToWorld (" + scene_.path + ")", limit.binding, stepAdvice(scene_, limit));
  // The web schedule and the webs' added mass read gait_, which this object owns.
  water_ = std::make_unique<Water>(world_, *robot_, loads, gait_, counter_inertia);
  reference::DriveConfig dc;
  dc.omega_radps = 2.0 * M_PI * scene_.drive.bandwidth_hz;
  dc.damping_ratio = scene_.drive.damping_ratio;
  dc.feedforward = scene_.drive.feedforward;
  dc.gravity_W = scene_.gravity_W;
  drive_ = std::make_unique<reference::JointDrive>(*robot_, gait_, dc, water_.get());
  // Order matters: the drive's feed-forward uses the wrenches the water has just computed.
  hooks_->add([this](double t, double dt) { water_->apply(t, dt); });
  if (scene_.drive.enabled) hooks_->add([this](double t, double dt) { drive_->apply(t, dt); });
}

Swimmer::Impl::~Impl() {
  hooks_.reset();  // no hook may run on parts that are going away
  if (robot_) world_.removeMultiBody(robot_->multiBody());
}

Swimmer::Swimmer(btMultiBodyDynamicsWorld& world, scene::Scene sc, bool check_steps)
    : impl_(std::make_unique<Impl>(world, std::move(sc), check_steps)) {}

Swimmer::~Swimmer() = default;

const scene::Scene& Swimmer::scene() const { return impl_->scene_; }
const gait::Gait& Swimmer::gait() const { return impl_->gait_; }
const std::shared_ptr<control::ModulationSource>& Swimmer::modulation() const { return impl_->modulation_; }
btMultiBody* Swimmer::multiBody() const { return impl_->robot_->multiBody(); }
const Water& Swimmer::water() const { return *impl_->water_; }
double Swimmer::time() const { return impl_->hooks_->time(); }
reference::BulletRobot& Swimmer::robot() { return *impl_->robot_; }
const reference::BulletRobot& Swimmer::robot() const { return *impl_->robot_; }
const reference::JointDrive& Swimmer::drive() const { return *impl_->drive_; }
reference::JointDrive& Swimmer::drive() { return *impl_->drive_; }
reference::TickHooks& Swimmer::hooks() { return *impl_->hooks_; }

io::PostureSample Swimmer::posture(const io::PostureSample* previous) const {
  const reference::BulletRobot& robot = *impl_->robot_;
  const robot::Pose T = robot.rootPose_W();
  return io::makePostureSample(impl_->hooks_->time(), T.translation(), T.linear(), robot.rootOriginVelocity_W(),
                               robot.rootOmega_W(), previous);
}

std::unique_ptr<Swimmer> addToWorld(btMultiBodyDynamicsWorld& world, scene::Scene scene) {
  return std::make_unique<Swimmer>(world, std::move(scene), /*check_steps=*/true);
}

}  // namespace castor
