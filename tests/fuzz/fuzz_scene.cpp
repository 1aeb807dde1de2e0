// libFuzzer target for the scene parser: castor::scene::parseScene on arbitrary text, then the
// reference's step-stability check on what it accepts (as castor run does).
// Leading comment lines "#set KEY=VALUE" are also fed through parseOverride as --set overrides
// (they are TOML comments, so the rest of the input is parsed unchanged). Paths in the text resolve
// against tests/corpus/scenes, where the seed scenes and the kept crashers live (tools/run_fuzz.sh).
// Any InputError is a correct answer; a crash, leak, sanitizer report or hang is a bug.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "castor/core/errors.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string dir = CASTOR_SOURCE_DIR "/tests/corpus/scenes";
  try {
    std::vector<castor::scene::Override> overrides;
    std::size_t pos = 0;
    while (text.compare(pos, 5, "#set ") == 0) {
      const std::size_t end = text.find('\n', pos);
      const std::string line = text.substr(pos + 5, end == std::string::npos ? std::string::npos : end - pos - 5);
      overrides.push_back(castor::scene::parseOverride(line));
      if (end == std::string::npos) break;
      pos = end + 1;
    }
    castor::reference::checkStepStability(castor::scene::parseScene(text, dir + "/fuzz_input.toml", dir, overrides));
  } catch (const castor::InputError&) {
    // Rejected with a message: the expected outcome for most inputs.
  }
  return 0;
}
