// Tests plugin/src/io/paper_results.cpp: castor's copy of the paper's published figures holds
// the conclusions' numbers (Chen et al., sec. 6, conclusion 1), and a broken file is refused
// naming the file and the key.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "castor/core/errors.hpp"
#include "castor/io/paper_results.hpp"

namespace castor {
namespace {

namespace fs = std::filesystem;

const std::string kShipped = std::string(CASTOR_SOURCE_DIR) + "/data/paper/published_results.json";

std::string writeFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string messageOf(const std::string& path) {
  try {
    io::readPaperMaxErrors(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PaperResults, TheShippedFileHoldsTheConclusionsFigures) {
  const std::vector<io::PaperMaxError> all = io::readPaperMaxErrors(kShipped);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].gait, "alternate");
  EXPECT_EQ(all[0].roll_pitch_yaw_deg, (std::array<double, 3>{1.59, 1.50, 4.46}));
  EXPECT_EQ(all[1].gait, "synchronous");
  EXPECT_EQ(all[1].roll_pitch_yaw_deg, (std::array<double, 3>{0.54, 3.15, 0.54}));
}

TEST(PaperResults, CastorsOwnCopyIsTheShippedOneAndOtherGaitsHaveNone) {
  // A build tree finds the source tree's data (core/data_paths.hpp).
  EXPECT_EQ(fs::weakly_canonical(io::paperResultsPath()), fs::weakly_canonical(kShipped));
  const std::optional<io::PaperMaxError> sync = io::paperMaxError("synchronous");
  ASSERT_TRUE(sync.has_value());
  EXPECT_EQ(sync->roll_pitch_yaw_deg[1], 3.15);
  EXPECT_FALSE(io::paperMaxError("phase_offset").has_value());
}

TEST(PaperResults, ABrokenFileIsRefusedNamingFileAndKey) {
  const std::string missing = (fs::temp_directory_path() / "no_such_results.json").string();
  EXPECT_NE(messageOf(missing).find(missing), std::string::npos) << messageOf(missing);

  const std::string not_json = writeFile("not_json.json", "{ \"max_posture_error_after_transient_deg\": ");
  EXPECT_NE(messageOf(not_json).find("not_json.json: is not a JSON object"), std::string::npos) << messageOf(not_json);

  const std::string no_table = writeFile("no_table.json", "{\"source\": \"x\"}");
  EXPECT_NE(messageOf(no_table).find("no_table.json: max_posture_error_after_transient_deg: missing"), std::string::npos)
      << messageOf(no_table);

  const std::string no_yaw =
      writeFile("no_yaw.json", "{\"max_posture_error_after_transient_deg\": {\"alternate\": {\"roll\": 1.59, \"pitch\": 1.5}}}");
  EXPECT_NE(messageOf(no_yaw).find("no_yaw.json: max_posture_error_after_transient_deg.alternate.yaw: missing or not a number"),
            std::string::npos)
      << messageOf(no_yaw);

  const std::string text =
      writeFile("text.json",
                "{\"max_posture_error_after_transient_deg\": {\"synchronous\": {\"roll\": 0.5, \"pitch\": \"3\", \"yaw\": 1}}}");
  EXPECT_NE(messageOf(text).find("max_posture_error_after_transient_deg.synchronous.pitch: missing or not a number"),
            std::string::npos)
      << messageOf(text);

  const std::string negative = writeFile(
      "negative.json", "{\"max_posture_error_after_transient_deg\": {\"alternate\": {\"roll\": -1, \"pitch\": 1, \"yaw\": 1}}}");
  EXPECT_NE(messageOf(negative).find("alternate.roll: expected a finite maximum error >= 0"), std::string::npos)
      << messageOf(negative);
}

}  // namespace
}  // namespace castor
