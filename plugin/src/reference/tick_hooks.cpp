#include "castor/reference/tick_hooks.hpp"

#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>
#include <mutex>
#include <utility>

#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"

namespace castor::reference {

namespace {

// Bullet keeps the tick callbacks in protected members with no getter; pointers to those members,
// formed inside a derived class, read them without touching the world's user-info pointer (which
// belongs to the user's program).
struct CallbackAccess : btDynamicsWorld {
  static btInternalTickCallback preTick(const btDynamicsWorld& w) { return w.*(&CallbackAccess::m_internalPreTickCallback); }
  static btInternalTickCallback postTick(const btDynamicsWorld& w) { return w.*(&CallbackAccess::m_internalTickCallback); }
};
struct DiscreteAccess : btDiscreteDynamicsWorld {
  static btScalar fixedStep(const btDiscreteDynamicsWorld& w) { return w.*(&DiscreteAccess::m_fixedTimeStep); }
};

// Which TickHooks serve which world, in the order they were installed. Several may share a
// world (two swimmers, or a program's own hooks beside castor's): the world's callback runs the
// newest, each runs its hooks and then the one installed before it (older_), and the oldest runs
// the callback the world had before any. Guarded for programs that build worlds on several
// threads.
std::mutex registry_mutex;
std::vector<std::pair<const btDynamicsWorld*, TickHooks*>> registry;

TickHooks* newestOn(const btDynamicsWorld* world) {  // registry_mutex held
  for (auto it = registry.rbegin(); it != registry.rend(); ++it)
    if (it->first == world) return it->second;
  return nullptr;
}

}  // namespace

// A multibody's applied forces and torques: what it holds when the hooks are about to run.
struct TickHooks::KeptForces {
  btMultiBody* mb = nullptr;
  btVector3 base_force{0, 0, 0}, base_torque{0, 0, 0};
  std::vector<btVector3> link_force, link_torque;
  std::vector<btScalar> joint_torque;  // 6 per link, Bullet's layout

  void note() {
    const int n = mb->getNumLinks();
    base_force = mb->getBaseForce();
    base_torque = mb->getBaseTorque();
    link_force.resize(static_cast<std::size_t>(n));
    link_torque.resize(static_cast<std::size_t>(n));
    joint_torque.resize(6 * static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const btMultibodyLink& l = mb->getLink(i);
      link_force[static_cast<std::size_t>(i)] = l.m_appliedForce;
      link_torque[static_cast<std::size_t>(i)] = l.m_appliedTorque;
      std::copy(l.m_jointTorque, l.m_jointTorque + 6, joint_torque.begin() + 6 * i);
    }
  }
  // Exactly what note() saw: the base's accumulators are private, so they are cleared and the
  // noted values added to zero.
  void restore() const {
    const int n = std::min(mb->getNumLinks(), static_cast<int>(link_force.size()));
    mb->clearForcesAndTorques();
    mb->addBaseForce(base_force);
    mb->addBaseTorque(base_torque);
    for (int i = 0; i < n; ++i) {
      btMultibodyLink& l = mb->getLink(i);
      l.m_appliedForce = link_force[static_cast<std::size_t>(i)];
      l.m_appliedTorque = link_torque[static_cast<std::size_t>(i)];
      std::copy(joint_torque.begin() + 6 * i, joint_torque.begin() + 6 * (i + 1), l.m_jointTorque);
    }
  }
};

TickHooks::TickHooks(btDynamicsWorld& world) : world_(world) {
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    older_ = newestOn(&world);
    // The oldest TickHooks keeps the world's own callbacks; the others reach them through older_.
    previous_cb_ = older_ ? nullptr : CallbackAccess::preTick(world);
    previous_post_cb_ = older_ ? nullptr : CallbackAccess::postTick(world);
    registry.emplace_back(&world, this);
  }
  world.setInternalTickCallback(&TickHooks::preCallback, world.getWorldUserInfo(), /*isPreTick=*/true);
  world.setInternalTickCallback(&TickHooks::postCallback, world.getWorldUserInfo(), /*isPreTick=*/false);
}

TickHooks::~TickHooks() {
  std::lock_guard<std::mutex> lock(registry_mutex);
  registry.erase(std::remove_if(registry.begin(), registry.end(), [this](const auto& e) { return e.second == this; }),
                 registry.end());
  // The one installed after this (if any) now follows this one's predecessor, or inherits the
  // world's own callbacks; with none left on the world, the world gets those callbacks back
  // (unless the program has set others since).
  TickHooks* newer = nullptr;
  for (const auto& [w, h] : registry)
    if (w == &world_ && h->older_ == this) newer = h;
  if (newer) {
    newer->older_ = older_;
    newer->previous_cb_ = previous_cb_;
    newer->previous_post_cb_ = previous_post_cb_;
  } else if (!newestOn(&world_)) {
    if (CallbackAccess::preTick(world_) == &TickHooks::preCallback)
      world_.setInternalTickCallback(previous_cb_, world_.getWorldUserInfo(), /*isPreTick=*/true);
    if (CallbackAccess::postTick(world_) == &TickHooks::postCallback)
      world_.setInternalTickCallback(previous_post_cb_, world_.getWorldUserInfo(), /*isPreTick=*/false);
  }
}

void TickHooks::keepForcesPerStep(btMultiBody& mb) {
  for (const auto& k : kept_)
    if (k->mb == &mb) return;
  auto k = std::make_unique<KeptForces>();
  k->mb = &mb;
  kept_.push_back(std::move(k));
}

void TickHooks::limitStep(double max_step_s, std::string who, std::string binding, std::string advice) {
  max_step_s_ = max_step_s;
  limit_who_ = std::move(who);
  limit_binding_ = std::move(binding);
  limit_advice_ = std::move(advice);
}

bool TickHooks::postTickIsOnlyOurs(const btDynamicsWorld& world) {
  const btInternalTickCallback post = CallbackAccess::postTick(world);
  if (post == nullptr) return true;
  if (post != &TickHooks::postCallback) return false;
  std::lock_guard<std::mutex> lock(registry_mutex);
  TickHooks* h = newestOn(&world);
  while (h && h->older_) h = h->older_;
  return !h || h->previous_post_cb_ == nullptr;
}

double TickHooks::lastFixedStep_s(const btDiscreteDynamicsWorld& world) { return DiscreteAccess::fixedStep(world); }

void TickHooks::checkStepLength(btDynamicsWorld& world, double dt_s) {
  const TickHooks* refusing = nullptr;
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    // Every limit on the world is checked before any hook runs. The tolerance lets a step equal
    // to a limit through whatever its last bit.
    for (const TickHooks* h = newestOn(&world); h && !refusing; h = h->older_)
      if (dt_s > h->max_step_s_ * (1.0 + 1e-9)) refusing = h;
  }
  if (!refusing) return;
  // Nothing has moved in this call; its forces (gravity, the program's) go as the call's end
  // would have taken them.
  world.clearForces();
  throw InputError("", refusing->limit_who_ + ": stepSimulation",
                   "the world's internal step is " + numberText(dt_s, 10) + " s, longer than the " +
                       numberText(refusing->max_step_s_, 3) + " s that " + refusing->limit_binding_ +
                       " is stable for; refused before anything moved. " + refusing->limit_advice_);
}

void TickHooks::preCallback(btDynamicsWorld* world, double dt) {
  checkStepLength(*world, dt);
  TickHooks* newest = nullptr;
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    newest = newestOn(world);
    // A program that set its own post-tick callback after castor's keeps it, behind ours.
    if (newest && CallbackAccess::postTick(*world) != &TickHooks::postCallback) {
      TickHooks* oldest = newest;
      while (oldest->older_) oldest = oldest->older_;
      oldest->previous_post_cb_ = CallbackAccess::postTick(*world);
      world->setInternalTickCallback(&TickHooks::postCallback, world->getWorldUserInfo(), /*isPreTick=*/false);
    }
  }
  if (newest) newest->run(dt);
}

void TickHooks::postCallback(btDynamicsWorld* world, double dt) {
  TickHooks* newest = nullptr;
  void (*previous)(btDynamicsWorld*, double) = nullptr;
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    newest = newestOn(world);
    for (const TickHooks* h = newest; h; h = h->older_) previous = h->previous_post_cb_;
  }
  if (newest) newest->restoreChain();
  if (previous) previous(world, dt);
}

void TickHooks::run(double dt_s) {
  for (const auto& k : kept_) k->note();
  for (const Hook& h : hooks_) h(time_s_, dt_s);
  if (older_)
    older_->run(dt_s);
  else if (previous_cb_)
    previous_cb_(&world_, dt_s);
  time_s_ += dt_s;
}

void TickHooks::endStep() {
  TickHooks* newest = nullptr;
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    newest = newestOn(&world_);
  }
  if (newest) newest->restoreChain();
}

void TickHooks::restoreChain() {
  // The newest noted its forces first, before the older ones added theirs: the oldest puts its
  // noted forces back first and the newest last, which leaves what was there before any hook.
  if (older_) older_->restoreChain();
  for (const auto& k : kept_) k->restore();
}

}  // namespace castor::reference
