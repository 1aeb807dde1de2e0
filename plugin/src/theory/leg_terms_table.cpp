#include "castor/theory/leg_terms_table.hpp"

#include <cmath>

#include "castor/core/prefault.hpp"

namespace castor::theory {

namespace {

template <class T>
T* block(std::vector<T>& v, std::size_t k, std::size_t per) {
  return per > 0 ? v.data() + k * per : nullptr;
}

}  // namespace

LegTermsTable::LegTermsTable(LegMotion& motion, const gait::GaitParams& gait, double dt_s, bool tabulate)
    : motion_(motion),
      elements_per_instant_(motion.numElements()),
      limbs_per_instant_(motion.numLimbSegments()),
      masses_per_instant_(motion.numFootMasses()) {
  slot_half_step_.fill(-1);
  slot_elements_.resize(kSlots * elements_per_instant_);
  slot_limbs_.resize(kSlots * limbs_per_instant_);
  slot_masses_.resize(kSlots * masses_per_instant_);
  if (!tabulate || !(gait.frequency_hz > 0.0) || !(dt_s > 0.0)) return;
  const double per_period = 2.0 / (gait.frequency_hz * dt_s);
  const double n = std::round(per_period);
  if (n < 1.0 || n > static_cast<double>(kMaxPeriodHalfSteps) || std::abs(per_period - n) > 1e-9 * n) return;
  period_ = static_cast<std::int64_t>(n);
  // The ramp ends at ramp_cycles / f; one half step more keeps the accumulated time's round-off
  // from putting a stored instant inside it.
  const double ramp_half_steps = gait.ramp_cycles > 0.0 ? 2.0 * gait.ramp_cycles / (gait.frequency_hz * dt_s) : 0.0;
  first_ = gait.ramp_cycles > 0.0 ? static_cast<std::int64_t>(std::ceil(ramp_half_steps)) + 1 : 0;
  const auto p = static_cast<std::size_t>(period_);
  // Written over the first period, an instant at a time (at()); a sweep's run is a fresh process,
  // where each new page would otherwise be a page fault (core/prefault.hpp). The capacity is
  // reserved, so the views into it stay valid as the tables grow.
  reservePrefaulted(table_, p);
  reservePrefaulted(table_elements_, p * elements_per_instant_);
  reservePrefaulted(table_limbs_, p * limbs_per_instant_);
  reservePrefaulted(table_masses_, p * masses_per_instant_);
}

LegTermsTable::View LegTermsTable::at(std::int64_t j, double t_s) {
  if (period_ > 0 && j >= first_) {
    const std::int64_t since = j - first_;
    const auto k = static_cast<std::size_t>(since % period_);
    if (since < period_ && static_cast<std::int64_t>(k) == filled_) {  // the next instant to store
      table_.emplace_back();
      table_elements_.resize(table_elements_.size() + elements_per_instant_);
      table_limbs_.resize(table_limbs_.size() + limbs_per_instant_);
      table_masses_.resize(table_masses_.size() + masses_per_instant_);
      motion_.compute(t_s, table_[k], block(table_elements_, k, elements_per_instant_),
                      block(table_limbs_, k, limbs_per_instant_), block(table_masses_, k, masses_per_instant_));
      ++filled_;
    }
    if (static_cast<std::int64_t>(k) < filled_ && (since < period_ || complete()))
      return {&table_[k], block(table_elements_, k, elements_per_instant_), block(table_limbs_, k, limbs_per_instant_),
              block(table_masses_, k, masses_per_instant_)};
  }
  const auto s = static_cast<std::size_t>(((j % kSlots) + kSlots) % kSlots);
  FootElementTerms* el = block(slot_elements_, s, elements_per_instant_);
  LimbSegmentTerms* st = block(slot_limbs_, s, limbs_per_instant_);
  FootMassTerms* ma = block(slot_masses_, s, masses_per_instant_);
  if (slot_half_step_[s] != j) {
    motion_.compute(t_s, slot_[s], el, st, ma);
    slot_half_step_[s] = j;
  }
  return {&slot_[s], el, st, ma};
}

LegTermsTable::View LegTermsTable::fresh(double t_s) {
  FootElementTerms* el = block(slot_elements_, 0, elements_per_instant_);
  LimbSegmentTerms* st = block(slot_limbs_, 0, limbs_per_instant_);
  FootMassTerms* ma = block(slot_masses_, 0, masses_per_instant_);
  motion_.compute(t_s, slot_[0], el, st, ma);
  slot_half_step_[0] = -1;  // slot 0 no longer holds a half step's terms
  return {&slot_[0], el, st, ma};
}

}  // namespace castor::theory
