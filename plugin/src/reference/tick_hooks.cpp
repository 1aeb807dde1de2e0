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
  static btInternalTickCallback preTick(const btDynamicsWorld& w) { return w.*(&CallbackAccess::m_internalPreTickCallback); }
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

TickHooks::TickHooks(btDynamicsWorld& world) : world_(world) {
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    older_ = newestOn(&world);
    // The oldest TickHooks keeps the world's own callback; the others reach it through older_.
    previous_cb_ = older_ ? nullptr : CallbackAccess::preTick(world);
    registry.emplace_back(&world, this);
  }
  world.setInternalTickCallback(&TickHooks::callback, world.getWorldUserInfo(), /*isPreTick=*/true);
}

TickHooks::~TickHooks() {
  std::lock_guard<std::mutex> lock(registry_mutex);
  registry.erase(std::remove_if(registry.begin(), registry.end(), [this](const auto& e) { return e.second == this; }),
                 registry.end());
  // The one installed after this (if any) now follows this one's predecessor, or inherits the
  // world's own callback; with none left on the world, the world gets that callback back.
  TickHooks* newer = nullptr;
  for (const auto& [w, h] : registry)
    if (w == &world_ && h->older_ == this) newer = h;
  if (newer) {
    newer->older_ = older_;
    newer->previous_cb_ = previous_cb_;
  } else if (!newestOn(&world_)) {
    world_.setInternalTickCallback(previous_cb_, world_.getWorldUserInfo(), /*isPreTick=*/true);
  }
}

void TickHooks::callback(btDynamicsWorld* world, double dt) {
  TickHooks* newest = nullptr;
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    newest = newestOn(world);
  }
  if (newest) newest->run(dt);
}

void TickHooks::run(double dt_s) {
  for (const Hook& h : hooks_) h(time_s_, dt_s);
  if (older_)
    older_->run(dt_s);
  else if (previous_cb_)
    previous_cb_(&world_, dt_s);
  time_s_ += dt_s;
}

}  // namespace castor::reference
