// Tests for plugin/src/app/run.cpp's records (RowSink): a value that is not finite is never
// written to reference.csv or theory.csv; the run stops there as diverged, naming the column and
// the time, and keeps the rows before it. A scene changed in code after loading is not held to
// the loader's bounds: an IMU whose noise density is 1e308 reads +-inf (the loader refuses it).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "castor/app/run.hpp"
#include "castor/io/csv_reader.hpp"
#include "castor/scene/scene_loader.hpp"
#include "child_process.hpp"

namespace castor::app {
namespace {

namespace fs = std::filesystem;

void expectAllFinite(const std::string& path) {
  const io::CsvTable t = io::readCsv(path);  // (the IMU's first reading, at t = 0, is already inf)
  for (std::size_t i = 0; i < t.values.size(); ++i)
    ASSERT_TRUE(std::isfinite(t.values[i])) << path << ": row " << i / t.columns.size() << ", column "
                                            << t.columns[i % t.columns.size()];
}

class FiniteRecords : public testing::TestWithParam<bool> {};

TEST_P(FiniteRecords, ANonFiniteValueIsADivergenceNamingItsColumnAndTime) {
  const bool with_reference = GetParam();
  scene::Scene sc =
      scene::loadScene(CASTOR_SOURCE_DIR "/scenes/alternate.toml",
                       {scene::parseOverride("simulation.duration=2"), scene::parseOverride("analysis.settle_time=1")});
  ASSERT_TRUE(sc.sensors.imu);
  sc.sensors.imu->gyro.density = 1e308;
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / (with_reference ? "inf_both" : "inf_theory")).string();
  o.progress = false;
  o.reference = with_reference;
  const RunResult r = runScene(sc, o);
  EXPECT_EQ(r.status, RunStatus::diverged) << r.message;
  const std::string& m = r.message;
  EXPECT_NE(m.find("imu_gyro_"), std::string::npos) << m;
  EXPECT_NE(m.find("inf at t = "), std::string::npos) << m;
  EXPECT_NE(m.find("which no record may hold"), std::string::npos) << m;
  EXPECT_LT(r.simulated_s, 0.2) << m;  // it stopped there, not at the end
  const nlohmann::json s = nlohmann::json::parse(test::readFile(o.out_dir + "/summary.json"));
  EXPECT_EQ(s["status"], "diverged");
  if (with_reference) expectAllFinite(o.out_dir + "/reference.csv");
  expectAllFinite(o.out_dir + "/theory.csv");
  fs::remove_all(o.out_dir);
}

INSTANTIATE_TEST_SUITE_P(Runs, FiniteRecords, testing::Values(true, false),
                         [](const auto& info) { return std::string(info.param ? "ReferenceAndTheory" : "TheoryAlone"); });

}  // namespace
}  // namespace castor::app
