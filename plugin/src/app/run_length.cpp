#include "castor/app/run_length.hpp"

#include <cmath>

#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/theory/theory_simulation.hpp"

namespace castor::app {

namespace {

constexpr double kMaxCountedSteps = 9007199254740992.0;  // 2^53

}  // namespace

double runSteps(const scene::Scene& sc, bool theory_alone) {
  if (!theory_alone || !(sc.theory.max_dt_s > 0.0)) return std::round(sc.duration_s / sc.dt_s);
  return std::ceil(sc.duration_s / theory::TheorySimulation::aloneStep(sc) - 1e-9);
}

void checkRunLength(const scene::Scene& sc, bool theory_alone, bool allow_long) {
  const bool theory_step = theory_alone && sc.theory.max_dt_s > 0.0;
  const double steps = runSteps(sc, theory_alone);
  const double limit = allow_long ? kMaxCountedSteps : kMaxRunSteps;
  if (steps <= limit) return;
  const scene::KeyOrigin o = sc.origin(theory_step ? "theory.max_dt" : "simulation.dt");
  const double step_s = theory_step ? theory::TheorySimulation::aloneStep(sc) : sc.dt_s;
  std::string what = "is " + numberText(theory_step ? sc.theory.max_dt_s : sc.dt_s) +
                     " s: " + (theory_step ? "the theory's step of " + numberText(step_s) + " s" : std::string("it")) +
                     " covers simulation.duration = " + numberText(sc.duration_s) + " s in " + numberText(steps) + " steps";
  if (allow_long)
    what += ", more than 2^53, past which time is no longer counted exactly; expected at least " +
            numberText(sc.duration_s / kMaxCountedSteps) + " s or a shorter duration";
  else
    what += ", more than the " + numberText(kMaxRunSteps) + " a run may take without --allow-long; expected at least " +
            numberText(sc.duration_s / kMaxRunSteps) + " s, a shorter duration, or --allow-long";
  throw InputError(o.file, o.where, what);
}

}  // namespace castor::app
