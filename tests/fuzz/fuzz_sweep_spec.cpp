// libFuzzer target for the sweep-file parser: castor::app::parseSweepSpec on arbitrary text, then
// the plan of what it accepts (SweepPlan: the run count and the first and last runs made from
// it) and the first two runs through the scene loader (validateRuns), as castor sweep --plan does.
// The text's paths resolve against tests/corpus/sweeps, where the seeds name the shipped scenes.
// Any InputError is a correct answer; a crash, leak, sanitizer report or hang is a bug.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "castor/app/sweep_spec.hpp"
#include "castor/core/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const castor::app::SweepSpec spec =
        castor::app::parseSweepSpec(text, CASTOR_SOURCE_DIR "/tests/corpus/sweeps/fuzz_input.toml");
    const castor::app::SweepPlan plan(spec);
    if (plan.size() == 0) return 0;
    (void)plan.run(0);
    (void)plan.run(plan.size() - 1);
    castor::app::ValidateOptions o;
    std::vector<std::size_t> first{0};
    if (plan.size() > 1) first.push_back(plan.size() - 1);
    castor::app::validateRuns(plan, first, o, [](const castor::app::SweepRun&, const castor::app::RunIdentity&) {});
  } catch (const castor::InputError&) {
    // Rejected with a message: the expected outcome for most inputs.
  }
  return 0;
}
