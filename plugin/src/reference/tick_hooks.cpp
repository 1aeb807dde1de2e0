#include "castor/reference/tick_hooks.hpp"

#include <BulletDynamics/Dynamics/btDynamicsWorld.h>

#include <algorithm>
#include <mutex>
#include <utility>

namespace castor::reference {

namespace {

// Bullet keeps the pre-tick callback in a protected member with no getter; a pointer to that
// member, formed inside a derived class, reads it without touching the world's user-info
// pointer (which belongs to the user's program).
struct CallbackAccess : btDynamicsWorld {
  static btInternalTickCallback preTick(const btDynamicsWorld& w) {
    return w.*(&CallbackAccess::m_internalPreTickCallback);
  }
};

// Which TickHooks serves which world. Usually one entry; guarded for programs that build worlds
// on several threads.
std::mutex registry_mutex;
std::vector<std::pair<const btDynamicsWorld*, TickHooks*>> registry;

TickHooks* lookup(const btDynamicsWorld* world) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  for (const auto& [w, h] : registry)
    if (w == world) return h;
  return nullptr;
}

}  // namespace

TickHooks::TickHooks(btDynamicsWorld& world) : world_(world) {
  previous_cb_ = CallbackAccess::preTick(world);
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    registry.emplace_back(&world, this);
  }
  world.setInternalTickCallback(&TickHooks::callback, world.getWorldUserInfo(), /*isPreTick=*/true);
}

TickHooks::~TickHooks() {
  world_.setInternalTickCallback(previous_cb_, world_.getWorldUserInfo(), /*isPreTick=*/true);
  std::lock_guard<std::mutex> lock(registry_mutex);
  registry.erase(std::remove_if(registry.begin(), registry.end(), [this](const auto& e) { return e.second == this; }),
                 registry.end());
}

void TickHooks::callback(btDynamicsWorld* world, double dt) {
  TickHooks* self = lookup(world);
  if (self) self->run(dt);
}

void TickHooks::run(double dt_s) {
  for (const Hook& h : hooks_) h(time_s_, dt_s);
  if (previous_cb_) previous_cb_(&world_, dt_s);
  time_s_ += dt_s;
}

}  // namespace castor::reference
