#pragma once
// Bullet has one internal pre-tick callback per world. TickHooks owns it and calls, before every
// internal step (substeps included), each registered hook in order with the step's start time
// and length. A pre-tick callback the world already had is kept and called after ours; the
// world's user-info pointer is left alone.

#include <functional>
#include <vector>

class btDynamicsWorld;

namespace castor::reference {

class TickHooks {
 public:
  using Hook = std::function<void(double t_s, double dt_s)>;

  /// Installs itself as `world`'s internal pre-tick callback.
  explicit TickHooks(btDynamicsWorld& world);
  ~TickHooks();  // restores the previous callback
  TickHooks(const TickHooks&) = delete;
  TickHooks& operator=(const TickHooks&) = delete;

  void add(Hook hook) { hooks_.push_back(std::move(hook)); }
  /// Runs every hook in order, then a previous pre-tick callback, for one internal step of dt_s
  /// and advances the time: what the world's callback does (MultiBodyStepper calls it directly).
  void run(double dt_s);
  /// Simulated time at the start of the next internal step, s.
  double time() const { return time_s_; }

 private:
  static void callback(btDynamicsWorld* world, double dt);
  btDynamicsWorld& world_;
  std::vector<Hook> hooks_;
  double time_s_ = 0.0;
  void (*previous_cb_)(btDynamicsWorld*, double) = nullptr;
};

}  // namespace castor::reference
