#pragma once
// The legs' time-only terms (leg_motion.hpp) at the instants a run evaluates them: each instant
// computed once, and once the gait has settled into its cycle, each phase of the cycle once.
//   RK4 evaluates at t, t + h/2 (stages 2 and 3) and t + h, and the next step starts at t + h, so
//   a run's instants are the half steps j = 0, 1, 2, ... (t_j = j h/2 in exact arithmetic). The
//   latest few are kept.
//   After the gait's start-up ramp the joint motion and the web schedule repeat with the gait's
//   period 1/f. When that is a whole number N of half steps, the terms of the first period after
//   the ramp are stored as they are computed, and half step j reads those of j - kN.
// A run's time is accumulated step by step (t += h, as the reference counts it), which strays from
// j h/2 by round-off: about 1e-11 s after 40 s at 1 kHz. A stored term is the one at its stored
// instant, so it differs from the term at the strayed time by that much (the joint angles by
// qd x 1e-11 s, some 1e-10 of their amplitude).

#include <array>
#include <cstdint>
#include <vector>

#include "castor/gait/gait.hpp"
#include "castor/theory/leg_motion.hpp"

namespace castor::theory {

class LegTermsTable {
 public:
  /// Longest period stored, in half steps (tens of MB of terms for this robot; the shipped 1 Hz
  /// gait at 1 kHz stores 2,000).
  static constexpr std::int64_t kMaxPeriodHalfSteps = 20000;

  /// `tabulate` false: every instant is computed (once). `motion` must outlive this.
  LegTermsTable(LegMotion& motion, const gait::GaitParams& gait, double dt_s, bool tabulate);

  using View = LegInstant;
  /// The terms at half step j, whose time is t_s. A view stays valid for the next three calls.
  View at(std::int64_t half_step, double t_s);
  /// The terms at t_s computed now, neither stored nor read back (a modulated gait's, whose
  /// motion is not a function of the half-step). Valid until the next call of at or fresh.
  View fresh(double t_s);

  /// Half steps per stored period (0: nothing is stored) and the first half step stored.
  std::int64_t periodHalfSteps() const { return period_; }
  std::int64_t firstStoredHalfStep() const { return first_; }
  /// True once a whole period is stored.
  bool complete() const { return period_ > 0 && filled_ == period_; }

 private:
  static constexpr int kSlots = 4;
  LegMotion& motion_;
  std::size_t elements_per_instant_, limbs_per_instant_, masses_per_instant_;
  std::int64_t period_ = 0, first_ = 0, filled_ = 0;
  std::vector<LegTerms> table_;
  std::vector<FootElementTerms> table_elements_;
  std::vector<LimbSegmentTerms> table_limbs_;
  std::vector<FootMassTerms> table_masses_;
  std::array<std::int64_t, kSlots> slot_half_step_;
  std::array<LegTerms, kSlots> slot_;
  std::vector<FootElementTerms> slot_elements_;
  std::vector<LimbSegmentTerms> slot_limbs_;
  std::vector<FootMassTerms> slot_masses_;
};

}  // namespace castor::theory
