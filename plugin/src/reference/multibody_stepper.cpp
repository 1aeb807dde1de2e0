#include "castor/reference/multibody_stepper.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include "castor/reference/tick_hooks.hpp"

namespace castor::reference {

namespace {

// Actions are a protected member with no getter; a pointer to the member formed inside a derived
// class reads it.
struct WorldAccess : btMultiBodyDynamicsWorld {
  static int numActions(const btDiscreteDynamicsWorld& w) { return (w.*(&WorldAccess::m_actions)).size(); }
};

}  // namespace

MultiBodyStepper::MultiBodyStepper(btMultiBodyDynamicsWorld& world, TickHooks& hooks) : world_(world), hooks_(hooks) {}

bool MultiBodyStepper::lean() const {
  if (world_.getNumCollisionObjects() != 0 || world_.getNumConstraints() != 0 || world_.getNumMultiBodyConstraints() != 0 ||
      WorldAccess::numActions(world_) != 0 || !TickHooks::postTickIsOnlyOurs(world_))
    return false;
  for (int i = 0; i < world_.getNumMultibodies(); ++i) {
    const btMultiBody* mb = world_.getMultiBody(i);
    if (mb->getCanSleep() || !mb->isAwake() || mb->isUsingRK4Integration() || mb->internalNeedsJointFeedback() ||
        mb->isPosUpdated() || mb->getBaseCollider() != nullptr)
      return false;
  }
  return true;
}

void MultiBodyStepper::step(double dt_s) {
  if (!lean()) {
    world_.stepSimulation(dt_s, 0, dt_s);
    return;
  }
  // TickHooks' post-tick puts back the forces its hooks found; here every applied force is cleared
  // after the step, as stepSimulation's clearForces does, which leaves the same.
  TickHooks::checkStepLength(world_, dt_s);
  hooks_.run(dt_s);
  const btVector3 g = world_.getGravity();
  const btContactSolverInfo& info = world_.getSolverInfo();
  const int n = world_.getNumMultibodies();
  // btMultiBodyDynamicsWorld::solveExternalForces
  for (int i = 0; i < n; ++i) {
    btMultiBody* mb = world_.getMultiBody(i);
    mb->clearConstraintForces();
    mb->addBaseForce(g * mb->getBaseMass());
    for (int j = 0; j < mb->getNumLinks(); ++j) mb->addLinkForce(j, g * mb->getLinkMass(j));
    scratch_r_.resize(mb->getNumLinks() + 1);
    scratch_v_.resize(mb->getNumLinks() + 1);
    scratch_m_.resize(mb->getNumLinks() + 1);
    mb->computeAccelerationsArticulatedBodyAlgorithmMultiDof(dt_s, scratch_r_, scratch_v_, scratch_m_, /*isConstraintPass=*/false,
                                                             info.m_jointFeedbackInWorldSpace, info.m_jointFeedbackInJointFrame);
    mb->clearForcesAndTorques();
  }
  // btMultiBodyDynamicsWorld::solveInternalConstraints, then integrateMultiBodyTransforms
  for (int i = 0; i < n; ++i) world_.getMultiBody(i)->processDeltaVeeMultiDof2();
  for (int i = 0; i < n; ++i) world_.getMultiBody(i)->stepPositionsMultiDof(dt_s);
}

}  // namespace castor::reference
