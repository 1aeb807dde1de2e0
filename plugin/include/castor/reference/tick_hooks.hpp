#pragma once
// Bullet has one internal pre-tick callback per world. TickHooks owns it and calls, before every
// internal step (substeps included), each registered hook in order with the step's start time
// and length. A pre-tick callback the world already had is kept and called after ours; the
// world's user-info pointer is left alone. Several TickHooks may serve one world, in any order of
// destruction: the newest runs first, then each older one, then the world's own callback.

#include <functional>
#include <vector>

class btDynamicsWorld;

namespace castor::reference {

class TickHooks {
 public:
  using Hook = std::function<void(double t_s, double dt_s)>;

  /// Installs itself as `world`'s internal pre-tick callback.
  explicit TickHooks(btDynamicsWorld& world);
  ~TickHooks();  // takes its hooks out; the last one on a world restores the world's callback
  TickHooks(const TickHooks&) = delete;
  TickHooks& operator=(const TickHooks&) = delete;

  void add(Hook hook) { hooks_.push_back(std::move(hook)); }
  /// Runs every hook in order, then the older TickHooks on the world (or the world's previous
  /// pre-tick callback), for one internal step of dt_s and advances the time: what the world's callback does (MultiBodyStepper
  /// calls it directly).
  void run(double dt_s);
  /// Simulated time at the start of the next internal step, s.
  double time() const { return time_s_; }

 private:
  static void callback(btDynamicsWorld* world, double dt);
  btDynamicsWorld& world_;
  std::vector<Hook> hooks_;
  double time_s_ = 0.0;
  void (*previous_cb_)(btDynamicsWorld*, double) = nullptr;  // the world's own; only the oldest has it
  TickHooks* older_ = nullptr;                               // installed on the same world before this one
};

}  // namespace castor::reference
