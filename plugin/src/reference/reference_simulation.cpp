#include "castor/reference/reference_simulation.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <cmath>
#include <sstream>

#include "bullet_convert.hpp"
#include "castor/reference/joint_drive.hpp"
#include "castor/reference/multibody_stepper.hpp"
#include "castor/reference/swimmer.hpp"
#include "castor/reference/tick_hooks.hpp"
#include "castor/reference/step_stability.hpp"

namespace castor::reference {

struct ReferenceSimulation::BulletParts {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

ReferenceSimulation::ReferenceSimulation(const scene::Scene& sc) : scene_(sc), parts_(std::make_unique<BulletParts>()) {
  world_ = &parts_->world;
  world_->setGravity(bt::toBt(sc.gravity_W));
  // Not addToWorld: whoever loaded the scene has run its step check, and a scene changed in code
  // (trim's ballast, the stability tests' steps past the limits) is simulated as it is.
  swimmer_ = std::make_unique<Swimmer>(*world_, sc, /*check_steps=*/false);
  stepper_ = std::make_unique<MultiBodyStepper>(*world_, swimmer_->hooks());
}

ReferenceSimulation::~ReferenceSimulation() {
  stepper_.reset();
  swimmer_.reset();  // takes its hooks and the multibody out of the world before the world goes
}

void ReferenceSimulation::step() {
  stepper_->step(scene_.dt_s);
  t_s_ = swimmer_->time();
}

io::PostureSample ReferenceSimulation::posture(const io::PostureSample* previous) const { return swimmer_->posture(previous); }

ReferenceSimulation::BodyFrameState ReferenceSimulation::bodyFrameState() const {
  const BulletRobot& r = swimmer_->robot();
  const robot::Pose T = r.rootPose_W();
  return {T.linear(), T.translation(), r.rootOriginVelocity_W(), r.rootOmega_W()};
}

Eigen::VectorXd ReferenceSimulation::jointPositions() const {
  Eigen::VectorXd q(static_cast<Eigen::Index>(scene_.robot.numJoints()));
  for (Eigen::Index j = 0; j < q.size(); ++j) q[j] = swimmer_->robot().jointPosition(static_cast<int>(j));
  return q;
}

const std::vector<FootReport>& ReferenceSimulation::feet() const { return swimmer_->water().feet(); }
const Water& ReferenceSimulation::water() const { return swimmer_->water(); }
const gait::Gait& ReferenceSimulation::gait() const { return swimmer_->gait(); }
const std::shared_ptr<control::ModulationSource>& ReferenceSimulation::modulation() const { return swimmer_->modulation(); }
BulletRobot& ReferenceSimulation::robot() { return swimmer_->robot(); }

const Eigen::VectorXd& ReferenceSimulation::jointTorques() const { return swimmer_->drive().torques(); }
double ReferenceSimulation::maxTrackingError() const { return swimmer_->drive().maxTrackingError(); }

Eigen::VectorXd ReferenceSimulation::jointVelocities() const {
  Eigen::VectorXd qd(static_cast<Eigen::Index>(scene_.robot.numJoints()));
  for (Eigen::Index j = 0; j < qd.size(); ++j) qd[j] = swimmer_->robot().jointVelocity(static_cast<int>(j));
  return qd;
}

void ReferenceSimulation::setJointTargetOffsets(const Eigen::VectorXd& command_rad, double filter_hz) {
  swimmer_->drive().setTargetOffsets(command_rad, filter_hz);
}
const Eigen::VectorXd& ReferenceSimulation::jointTargetOffsets() const { return swimmer_->drive().targetOffsets(); }

std::string ReferenceSimulation::divergence() const {
  // Called after every step of a run: the message stream is only built once a limit is exceeded
  // (constructing an ostringstream costs about as much as the plugin's whole step).
  const btMultiBody* mb = swimmer_->multiBody();
  const Vec3 p = bt::toEigen(mb->getBasePos()), v = bt::toEigen(mb->getBaseVel()), w = bt::toEigen(mb->getBaseOmega());
  if (!p.allFinite() || !v.allFinite() || !w.allFinite())
    return "the body's position or velocity is not finite (NaN or infinity)";
  // The speed of the body frame origin, which the records' u, v, w give (Bullet's base is the
  // centre of mass).
  const double speed = swimmer_->robot().rootOriginVelocity_W().norm();
  if (speed > scene_.limits.max_speed_mps) {
    std::ostringstream msg;
    msg << "the body's speed is " << speed << " m/s, above limits.max_speed = " << scene_.limits.max_speed_mps << " m/s";
    return msg.str();
  }
  if (w.norm() > scene_.limits.max_angular_speed_radps) {
    std::ostringstream msg;
    msg << "the body's angular speed is " << w.norm()
        << " rad/s, above limits.max_angular_speed = " << scene_.limits.max_angular_speed_radps << " rad/s";
    return msg.str();
  }
  for (int j = 0; j < mb->getNumLinks(); ++j) {
    const double q = mb->getJointPos(j), qd = mb->getJointVel(j);
    if (!std::isfinite(q) || !std::isfinite(qd))
      return "joint '" + scene_.robot.joints[static_cast<std::size_t>(j)].name + "' position or velocity is not finite";
  }
  const Eigen::VectorXd& e = swimmer_->drive().trackingError();
  for (Eigen::Index j = 0; j < e.size(); ++j)
    if (e[j] > scene_.limits.max_tracking_error_rad) {
      std::ostringstream msg;
      msg << "joint '" << scene_.robot.joints[static_cast<std::size_t>(j)].name << "' tracking error is " << e[j]
          << " rad, above limits.max_tracking_error = " << scene_.limits.max_tracking_error_rad << " rad";
      return msg.str();
    }
  return "";
}

}  // namespace castor::reference
