// Tests plugin/src/cfd/force_history.cpp: reading what OpenFOAM's function objects recorded (a real
// force history of simpleFoam v1912 on a sphere, tests/cfd/data), and refusing what is not one.
#include "castor/cfd/force_history.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "castor/core/errors.hpp"

using namespace castor;
using namespace castor::cfd;

namespace {
const std::string kData = CASTOR_SOURCE_DIR "/tests/cfd/data/";

std::string scratch(const std::string& name, const std::string& text) {
  const std::string p = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(ForceHistory, ReadsARecordedHistory) {
  const auto h = readForceHistory(kData + "force.dat", kData + "moment.dat");
  ASSERT_EQ(h.size(), 40u);  // 44 lines, 4 of them comments
  EXPECT_EQ(h.front().time, 1.0);
  EXPECT_EQ(h.back().time, 40.0);
  // Row 40 of force.dat, as printed: (1.98955198e-02 5.86884274e-03 3.05668182e-03) ...
  EXPECT_DOUBLE_EQ(h.back().force_N.x(), 1.98955198e-02);
  EXPECT_DOUBLE_EQ(h.back().force_N.z(), 3.05668182e-03);
  EXPECT_DOUBLE_EQ(h.back().pressure_force_N.y(), 5.87385559e-03);
  EXPECT_DOUBLE_EQ(h.back().viscous_force_N.x(), 1.84365031e-03);
  // The total is the pressure's part plus the viscous part, to the rounding of OpenFOAM's 9 digits.
  for (const ForceSample& s : h) {
    const double fr = 1e-8 * (s.pressure_force_N.norm() + s.viscous_force_N.norm() + s.force_N.norm());
    const double mr = 1e-8 * (s.pressure_moment_Nm.norm() + s.viscous_moment_Nm.norm() + s.moment_Nm.norm());
    EXPECT_LE((s.pressure_force_N + s.viscous_force_N - s.force_N).norm(), fr) << s.time;
    EXPECT_LE((s.pressure_moment_Nm + s.viscous_moment_Nm - s.moment_Nm).norm(), mr) << s.time;
  }
}

TEST(ForceHistory, ReadsTheResiduals) {
  const Residuals r = readResiduals(kData + "solverInfo.dat");
  ASSERT_EQ(r.times.size(), 40u);
  for (const char* f : {"Ux", "Uy", "Uz", "p", "k", "omega"}) {
    ASSERT_TRUE(r.initial.count(f)) << f;
    EXPECT_EQ(r.initial.at(f).size(), 40u) << f;
  }
  EXPECT_DOUBLE_EQ(r.initial.at("p").front(), 1.0);  // the first iteration's residual is normalised to 1
  EXPECT_LT(r.initial.at("p").back(), 0.1);
}

TEST(ForceHistory, ReadsYPlusRows) {
  const std::string p = scratch("yPlus.dat",
                                "# y+ ()\n# Time          \tpatch           \tmin             \tmax             \taverage\n"
                                "500\tbody\t0.12\t41.5\t9.25\n1000\tbody\t0.10\t40.0\t9.00\n1000\tfarfield\t0\t0\t0\n");
  const YPlus last = readYPlus(p, "body");
  ASSERT_TRUE(last.found);
  EXPECT_EQ(last.time, 1000.0);
  EXPECT_EQ(last.max, 40.0);
  const YPlus all = yPlusRange(p, "body");
  EXPECT_EQ(all.min, 0.10);
  EXPECT_EQ(all.max, 41.5);
  EXPECT_DOUBLE_EQ(all.average, 9.125);
  EXPECT_FALSE(readYPlus(p, "wall").found);
}

TEST(ForceHistory, RefusesWhatIsNotOne) {
  const std::string m = kData + "moment.dat";
  try {
    readForceHistory(scratch("bad.dat", "# Force\n1\t(1 2 3)\t(1 2 3)\n"), m);
    FAIL() << "a row with two vectors was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("three (x y z) vectors"), std::string::npos) << e.what();
  }
  // A force file that stops earlier than the moment file (a run killed while writing).
  std::ifstream in(kData + "force.dat");
  std::string text, line;
  for (int i = 0; i < 30 && std::getline(in, line); ++i) text += line + "\n";
  EXPECT_THROW(readForceHistory(scratch("short.dat", text), m), InputError);
  EXPECT_THROW(readForceHistory("/nonexistent/force.dat", m), InputError);
}
