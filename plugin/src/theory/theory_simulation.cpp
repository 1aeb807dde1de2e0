#include "castor/theory/theory_simulation.hpp"

#include <cmath>
#include <sstream>

#include "castor/core/euler.hpp"
#include "castor/theory/body_frame_dynamics.hpp"
#include "castor/theory/leg_motion.hpp"
#include "castor/theory/leg_terms_table.hpp"
#include "castor/theory/posture_dynamics.hpp"

namespace castor::theory {

std::string theoryUnsupported(const scene::Scene& sc) {
  if (!sc.drive.enabled)
    return "drive.enabled = false leaves the reference's joints passive, while the theory prescribes the gait's joint "
           "motion; no theory run";
  return "";
}

namespace {

std::vector<int> parentLinks(const robot::RobotModel& m) {
  std::vector<int> p;
  for (const auto& j : m.joints) p.push_back(j.parent_link);
  return p;
}

}  // namespace

// The simulation itself; TheorySimulation forwards to it.
class TheorySimulation::Impl {
 public:
  Impl(const scene::Scene& scene, const scene::TheorySpec& spec, Evaluation evaluation, double step_s);

  void step();
  double stepSize() const { return h_s_; }
  double time() const { return t_s_; }
  BodyState stateAt(double t_s);
  Rates evaluateLegs(double t_s, const BodyState& x, LegOutputs& legs);
  io::PostureSample posture(double t_s, const BodyState& x, const io::PostureSample* previous) const;
  const BodyState& state() const { return x_; }
  const scene::TheorySpec& spec() const { return dynamics_.spec(); }
  const robot::RobotModel& model() const { return dynamics_.model(); }

  io::PostureSample posture(const io::PostureSample* previous) const;

  const LegOutputs& legsNow();
  const Rates& ratesNow();
  const gait::Gait& gait() const { return gait_; }
  const LegOutputs& legsAtStepStart();
  Evaluation evaluation() const { return evaluation_; }
  const LegTermsTable& legTerms() const { return table_; }

  const std::shared_ptr<control::ModulationSource>& modulation() const { return modulation_; }

  bool cfdExtrapolated() const { return cfd_extrapolated_; }

  std::string divergence() const;

 private:
  Rates evaluateRates(std::int64_t half_step, double t_s, const StateVector& x);
  StateVector rates(std::int64_t half_step, double t_s, const StateVector& x);
  const Rates& ratesAtEnd();

  const scene::Scene& scene_;
  double h_s_;
  gait::Gait gait_;
  std::shared_ptr<control::ModulationSource> modulation_;
  PostureDynamics dynamics_;
  Evaluation evaluation_;
  LegMotion leg_motion_;
  LegTermsTable table_;
  BodyFrameDynamics body_frame_;
  BodyState x_;
  double t_s_ = 0.0;
  std::int64_t steps_ = 0;
  BodyState x_start_;  // state and time at the start of the last step
  double t_start_s_ = 0.0;
  StateVector rates_start_ = StateVector::Zero();  // k1 of the last step
  Rates rates_end_;                                // the rates at time(), once a sample needed them
  bool rates_end_valid_ = false;
  LegOutputs legs_now_, legs_start_;
  Rates rates_now_;
  bool legs_now_valid_ = false, legs_start_valid_ = false;
  bool cfd_extrapolated_ = false;
};

TheorySimulation::Impl::Impl(const scene::Scene& sc, const scene::TheorySpec& spec, Evaluation evaluation, double step_s)
    : scene_(sc),
      h_s_(step_s > 0.0 ? step_s : sc.dt_s),
      gait_(sc.makeGait()),
      modulation_(sc.control.enabled()
                      ? std::make_shared<control::ModulationSource>(control::hipJoints(gait_, parentLinks(sc.robot)),
                                                                    sc.gait.frequency_hz, gait_.numLegs())
                      : nullptr),
      dynamics_(sc, spec, gait_),
      evaluation_(evaluation),
      leg_motion_(dynamics_),
      table_(leg_motion_, sc.gait, h_s_, evaluation == Evaluation::tabulated),
      body_frame_(dynamics_) {
  if (modulation_) gait_.attach(modulation_);
  x_.p_WBo = sc.initial_position_W;
  x_.rpy_rad = Vec3(sc.initial_attitude.roll_rad, sc.initial_attitude.pitch_rad, sc.initial_attitude.yaw_rad);
  if (!sc.fixed_base) {
    x_.v_B = rotationFromEuler(sc.initial_attitude).transpose() * sc.initial_velocity_W;
    x_.omega_B = sc.initial_angular_velocity_B;
  }
  x_start_ = x_;
}

double TheorySimulation::aloneStep(const scene::Scene& sc) {
  const double max_dt = sc.theory.max_dt_s;
  if (!(max_dt > 0.0)) return sc.dt_s;
  const bool periodic = sc.gait.type != gait::GaitType::none && sc.gait.frequency_hz > 0.0;
  if (!periodic) return max_dt;
  const double period_s = 1.0 / sc.gait.frequency_hz;
  const double n = std::ceil(period_s / max_dt - 1e-9);
  return period_s / n;
}

Rates TheorySimulation::Impl::evaluateRates(std::int64_t half_step, double t_s, const StateVector& xv) {
  Rates r;
  if (evaluation_ == Evaluation::newton_euler) {
    r = dynamics_.evaluate(t_s, BodyState::unpack(xv), nullptr);
  } else {
    // A modulated gait is not periodic: its terms are computed afresh (LegTermsTable::fresh).
    const LegTermsTable::View v = gait_.modulated() ? table_.fresh(t_s) : table_.at(half_step, t_s);
    r = body_frame_.evaluate(v, t_s, BodyState::unpack(xv));
  }
  cfd_extrapolated_ = cfd_extrapolated_ || r.cfd_extrapolated;
  return r;
}

namespace {

StateVector packed(const Rates& r) {
  StateVector d;
  d << r.eta_dot, r.nu_dot_B;
  return d;
}

}  // namespace

StateVector TheorySimulation::Impl::rates(std::int64_t half_step, double t_s, const StateVector& xv) {
  return packed(evaluateRates(half_step, t_s, xv));
}

const Rates& TheorySimulation::Impl::ratesAtEnd() {
  if (!rates_end_valid_) {
    rates_end_ = evaluateRates(2 * steps_, t_s_, x_.pack());
    rates_end_valid_ = true;
  }
  return rates_end_;
}

void TheorySimulation::Impl::step() {
  const double h = h_s_, t = t_s_;
  const std::int64_t j = 2 * steps_;  // half-step index of t (leg_terms_table.hpp)
  const StateVector x0 = x_.pack();
  // The rates at the step's start, if a sample between the last two steps needed them (stateAt).
  const StateVector k1 = rates_end_valid_ && !gait_.modulated() ? packed(rates_end_) : rates(j, t, x0);
  const StateVector k2 = rates(j + 1, t + 0.5 * h, x0 + 0.5 * h * k1);
  const StateVector k3 = rates(j + 1, t + 0.5 * h, x0 + 0.5 * h * k2);
  const StateVector k4 = rates(j + 2, t + h, x0 + h * k3);
  x_start_ = x_;
  t_start_s_ = t;
  rates_start_ = k1;
  rates_end_valid_ = false;
  x_ = BodyState::unpack(x0 + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
  // Time accumulated step by step, as the reference's tick hooks count it, so that samples of
  // the two simulators carry bit-identical times.
  t_s_ += h;
  ++steps_;
  legs_now_valid_ = false;
  legs_start_valid_ = false;
}

BodyState TheorySimulation::Impl::stateAt(double t_s) {
  const double h = t_s_ - t_start_s_;
  if (steps_ == 0 || t_s >= t_s_) return x_;
  if (t_s <= t_start_s_) return x_start_;
  ratesAtEnd();
  // Cubic Hermite basis on s in [0, 1].
  const double s = (t_s - t_start_s_) / h, s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  return BodyState::unpack(h00 * x_start_.pack() + h10 * h * rates_start_ + h01 * x_.pack() + h11 * h * packed(rates_end_));
}

Rates TheorySimulation::Impl::evaluateLegs(double t_s, const BodyState& x, LegOutputs& legs) {
  // At the end of the last step the rates are the next step's first stage (step reuses them), so
  // the legs need only the recursion at that acceleration. The body-frame rates agree with the
  // recursion's to round-off; a modulated gait changes between steps, so it is evaluated afresh.
  const bool step_end = t_s == t_s_ && evaluation_ != Evaluation::newton_euler && !gait_.modulated() && x.pack() == x_.pack();
  if (!step_end) return dynamics_.evaluate(t_s, x, &legs);
  const Rates& r = ratesAtEnd();
  dynamics_.legOutputs(t_s, x, r.accel_W, legs);
  return r;
}

io::PostureSample TheorySimulation::Impl::posture(double t_s, const BodyState& x, const io::PostureSample* previous) const {
  const Mat3 R = rotationFromEuler({x.rpy_rad.x(), x.rpy_rad.y(), x.rpy_rad.z()});
  return io::makePostureSample(t_s, x.p_WBo, R, R * x.v_B, R * x.omega_B, previous);
}

io::PostureSample TheorySimulation::Impl::posture(const io::PostureSample* previous) const { return posture(t_s_, x_, previous); }

const LegOutputs& TheorySimulation::Impl::legsAtStepStart() {
  if (!legs_start_valid_) {
    dynamics_.evaluate(t_start_s_, x_start_, &legs_start_);
    legs_start_valid_ = true;
  }
  return legs_start_;
}

const LegOutputs& TheorySimulation::Impl::legsNow() {
  if (!legs_now_valid_) {
    rates_now_ = evaluateLegs(t_s_, x_, legs_now_);
    legs_now_valid_ = true;
  }
  return legs_now_;
}

const Rates& TheorySimulation::Impl::ratesNow() {
  legsNow();
  return rates_now_;
}

std::string TheorySimulation::Impl::divergence() const {
  if (!x_.pack().allFinite()) return "the theory's body state is not finite (NaN or infinity)";
  // Called every step: the message is formatted only when there is one.
  const double speed_mps = x_.v_B.norm();
  const double angular_speed_radps = x_.omega_B.norm();
  if (speed_mps <= scene_.limits.max_speed_mps && angular_speed_radps <= scene_.limits.max_angular_speed_radps) return {};
  std::ostringstream msg;
  if (speed_mps > scene_.limits.max_speed_mps) {
    msg << "the theory's body speed is " << speed_mps << " m/s, above limits.max_speed = " << scene_.limits.max_speed_mps
        << " m/s";
    return msg.str();
  }
  msg << "the theory's body angular speed is " << angular_speed_radps
      << " rad/s, above limits.max_angular_speed = " << scene_.limits.max_angular_speed_radps << " rad/s";
  return msg.str();
}

TheorySimulation::TheorySimulation(const scene::Scene& sc) : TheorySimulation(sc, sc.theory) {}

TheorySimulation::TheorySimulation(const scene::Scene& sc, const scene::TheorySpec& spec, Evaluation evaluation, double step_s)
    : impl_(std::make_unique<Impl>(sc, spec, evaluation, step_s)) {}

TheorySimulation::~TheorySimulation() = default;

void TheorySimulation::step() { impl_->step(); }
double TheorySimulation::stepSize() const { return impl_->stepSize(); }
double TheorySimulation::time() const { return impl_->time(); }
BodyState TheorySimulation::stateAt(double t_s) { return impl_->stateAt(t_s); }
io::PostureSample TheorySimulation::posture(double t_s, const BodyState& x, const io::PostureSample* previous) const {
  return impl_->posture(t_s, x, previous);
}
io::PostureSample TheorySimulation::posture(const io::PostureSample* previous) const { return impl_->posture(previous); }
const BodyState& TheorySimulation::state() const { return impl_->state(); }
const scene::TheorySpec& TheorySimulation::spec() const { return impl_->spec(); }
const robot::RobotModel& TheorySimulation::model() const { return impl_->model(); }
const gait::Gait& TheorySimulation::gait() const { return impl_->gait(); }
TheorySimulation::Evaluation TheorySimulation::evaluation() const { return impl_->evaluation(); }
const std::shared_ptr<control::ModulationSource>& TheorySimulation::modulation() const { return impl_->modulation(); }
bool TheorySimulation::cfdExtrapolated() const { return impl_->cfdExtrapolated(); }
std::string TheorySimulation::divergence() const { return impl_->divergence(); }
Rates TheorySimulation::evaluateLegs(double t_s, const BodyState& x, LegOutputs& legs) {
  return impl_->evaluateLegs(t_s, x, legs);
}
const LegOutputs& TheorySimulation::legsNow() { return impl_->legsNow(); }
const Rates& TheorySimulation::ratesNow() { return impl_->ratesNow(); }
const LegOutputs& TheorySimulation::legsAtStepStart() { return impl_->legsAtStepStart(); }
const LegTermsTable& TheorySimulation::legTerms() const { return impl_->legTerms(); }

}  // namespace castor::theory
