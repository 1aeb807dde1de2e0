#pragma once
// Bullet has one internal pre-tick callback per world. TickHooks owns it and calls, before every
// internal step (substeps included), each registered hook in order with the step's start time
// and length. A pre-tick callback the world already had is kept and called after ours; the
// world's user-info pointer is left alone. Several TickHooks may serve one world, in any order of
// destruction: the newest runs first, then each older one, then the world's own callback.
//
// Forces once per internal step. btDiscreteDynamicsWorld::stepSimulation(dt, n, h) adds gravity
// to every body once, before its substeps (applyGravity), calls the pre-tick callback before each
// substep and clears the applied forces only after the last (clearForces; Bullet 3.24 builds the
// multibody world so, BT_USE_VIRTUAL_CLEARFORCES_AND_GRAVITY). A hook that adds its loads before
// every substep would pile them up: the k-th substep would feel k times the buoyancy. For each
// multibody given to keepForcesPerStep, TickHooks therefore notes the multibody's applied forces
// and torques (base, links, joints) before the hooks run and puts them back, exactly, after the
// internal step (Bullet's post-tick callback, which it takes as it takes the pre-tick one). Each
// substep then feels what stepSimulation put there (gravity, the program's own forces) plus the
// hooks' loads of this substep alone, whatever the substep count.
//
// Step limits. limitStep refuses an internal step longer than a stability limit: the world's
// stepSimulation throws InputError before any body moves in that call (its forces are cleared,
// as the call would have), naming the step, the limit and what sets it.

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

class btDynamicsWorld;
class btDiscreteDynamicsWorld;
class btMultiBody;

namespace castor::reference {

class TickHooks {
 public:
  using Hook = std::function<void(double t_s, double dt_s)>;

  /// Installs itself as `world`'s internal pre-tick and post-tick callback.
  explicit TickHooks(btDynamicsWorld& world);
  ~TickHooks();  // takes its hooks out; the last one on a world restores the world's callbacks
  TickHooks(const TickHooks&) = delete;
  TickHooks& operator=(const TickHooks&) = delete;

  void add(Hook hook) { hooks_.push_back(std::move(hook)); }
  /// The forces the hooks add to `mb` act for one internal step only (see above). `mb` must
  /// outlive this object's hooks.
  void keepForcesPerStep(btMultiBody& mb);
  /// Refuses internal steps longer than max_step_s (InputError from the world's stepSimulation).
  /// `who` names the hooks' owner ("castor::addToWorld (scene alternate.toml)") and `binding` what
  /// sets the limit; `advice` ends the message (what to change).
  void limitStep(double max_step_s, std::string who, std::string binding, std::string advice);
  double maxStep_s() const { return max_step_s_; }

  /// Runs every hook in order, then the older TickHooks on the world (or the world's previous
  /// pre-tick callback), for one internal step of dt_s and advances the time: what the world's
  /// callback does (MultiBodyStepper calls it directly). Notes each kept multibody's forces first.
  void run(double dt_s);
  /// Puts back the forces run() noted, on every TickHooks of the world, oldest first (what the
  /// world's post-tick callback does before calling the world's own).
  void endStep();
  /// Simulated time at the start of the next internal step, s.
  double time() const { return time_s_; }

  /// True if `world`'s post-tick callback is TickHooks' and no callback of the program's is
  /// chained behind it (MultiBodyStepper's lean path has no post-tick).
  static bool postTickIsOnlyOurs(const btDynamicsWorld& world);
  /// The fixed step of `world`'s last stepSimulation call with substeps, s (0 before any, or after
  /// a variable-step call).
  static double lastFixedStep_s(const btDiscreteDynamicsWorld& world);
  /// Throws the InputError of limitStep if an internal step of dt_s is longer than the limit of
  /// any TickHooks on `world` (the world's forces cleared first). The pre-tick callback calls it
  /// before any hook; MultiBodyStepper before its lean step.
  static void checkStepLength(btDynamicsWorld& world, double dt_s);

 private:
  static void preCallback(btDynamicsWorld* world, double dt);
  static void postCallback(btDynamicsWorld* world, double dt);
  void restoreChain();  // older ones first, then this one
  btDynamicsWorld& world_;
  std::vector<Hook> hooks_;
  double time_s_ = 0.0;
  void (*previous_cb_)(btDynamicsWorld*, double) = nullptr;       // the world's own; only the oldest has it
  void (*previous_post_cb_)(btDynamicsWorld*, double) = nullptr;  // likewise for the post-tick
  TickHooks* older_ = nullptr;                                    // installed on the same world before this one
  struct KeptForces;                                              // one multibody's applied forces
  std::vector<std::unique_ptr<KeptForces>> kept_;
  double max_step_s_ = std::numeric_limits<double>::infinity();
  std::string limit_who_, limit_binding_, limit_advice_;
};

}  // namespace castor::reference
