// libFuzzer target for the URDF loader: castor::robot::parseUrdf on arbitrary text. Mesh paths
// resolve against tests/corpus/urdf, where the seed (meshes/beaver.urdf with its mesh paths made
// relative to that folder, written by tools/run_fuzz.sh) and the kept crashers live.
// Any InputError is a correct answer; a crash, leak, sanitizer report or hang is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "castor/core/errors.hpp"
#include "castor/robot/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  const std::string dir = CASTOR_SOURCE_DIR "/tests/corpus/urdf";
  try {
    castor::robot::parseUrdf(xml, dir + "/fuzz_input.urdf", dir);
  } catch (const castor::InputError&) {
    // Rejected with a message: the expected outcome for most inputs.
  }
  return 0;
}
