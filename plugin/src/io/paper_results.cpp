#include "castor/io/paper_results.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "castor/core/data_paths.hpp"
#include "castor/core/errors.hpp"

namespace castor::io {

namespace {
constexpr const char* kMaxError = "max_posture_error_after_transient_deg";
}

std::string paperResultsPath() {
  return (std::filesystem::path(dataDir()) / "data" / "paper" / "published_results.json").string();
}

std::vector<PaperMaxError> readPaperMaxErrors(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read the paper's published figures (castor's data is incomplete)");
  const nlohmann::ordered_json doc = nlohmann::ordered_json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) throw InputError(path, "", "is not a JSON object");
  if (!doc.contains(kMaxError) || !doc[kMaxError].is_object())
    throw InputError(path, kMaxError, "missing: expected a table of gaits, each with roll, pitch and yaw in degrees");
  std::vector<PaperMaxError> out;
  for (const auto& [gait, angles] : doc[kMaxError].items()) {
    PaperMaxError e{gait, {}};
    const char* names[3] = {"roll", "pitch", "yaw"};
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string key = std::string(kMaxError) + "." + gait + "." + names[i];
      if (!angles.is_object() || !angles.contains(names[i]) || !angles[names[i]].is_number())
        throw InputError(path, key, "missing or not a number: expected the paper's maximum error in degrees");
      e.roll_pitch_yaw_deg[i] = angles[names[i]].get<double>();
      if (!std::isfinite(e.roll_pitch_yaw_deg[i]) || e.roll_pitch_yaw_deg[i] < 0.0)
        throw InputError(path, key, "expected a finite maximum error >= 0 in degrees");
    }
    out.push_back(e);
  }
  return out;
}

std::optional<PaperMaxError> paperMaxError(const std::string& gait) {
  for (const PaperMaxError& e : readPaperMaxErrors(paperResultsPath()))
    if (e.gait == gait) return e;
  return std::nullopt;
}

}  // namespace castor::io
