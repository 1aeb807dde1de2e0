// Tests plugin/src/cfd/study_report.cpp's reference lookups: a rectangular plate's added mass from a
// b_over_a,ca table, m_a = ca rho (pi/4) a^2 b with a the shorter side, ca linear in b/a.
#include "castor/cfd/study_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "castor/core/errors.hpp"

using namespace castor;
using namespace castor::cfd;

namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string p = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(PlateAddedMassReference, IsTheTablesCoefficientTimesRhoPiOver4ASquaredBInterpolatedInBOverA) {
  const std::string path = write("plate_am.csv", "# a source\nb_over_a,ca\n2.0,0.70\n1.0,0.50\n4.0,0.90\n");
  const ReferenceTable t = readReferenceTable(path);
  const double rho = 998.2, a = 0.03;
  // b/a = 1.5, halfway between the first two rows (listed out of order): ca = 0.60.
  EXPECT_NEAR(rectangularPlateAddedMass_kg(t, path, a, 1.5 * a, rho), 0.60 * rho * M_PI / 4.0 * a * a * 1.5 * a, 1e-15);
  // The sides in either order: a is the shorter.
  EXPECT_DOUBLE_EQ(rectangularPlateAddedMass_kg(t, path, 1.5 * a, a, rho),
                   rectangularPlateAddedMass_kg(t, path, a, 1.5 * a, rho));
  // On a row, and at a quarter of the last interval (b/a = 2.5, ca = 0.75).
  EXPECT_NEAR(rectangularPlateAddedMass_kg(t, path, a, 2.0 * a, rho), 0.70 * rho * M_PI / 4.0 * a * a * 2.0 * a, 1e-15);
  EXPECT_NEAR(rectangularPlateAddedMass_kg(t, path, a, 2.5 * a, rho), 0.75 * rho * M_PI / 4.0 * a * a * 2.5 * a, 1e-15);
  // Outside the table: an error naming the file and the plate's b/a.
  try {
    rectangularPlateAddedMass_kg(t, path, a, 5.0 * a, rho);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("b/a = 5"), std::string::npos) << e.what();
  }
}

// The shipped table against what its own comment says of it: the square's 0.579 lies between the
// disk of the same width (1/3 rho a^3, less area) and the disk of the same area ((8/3) rho (A/pi)^1.5,
// castor's law), and ca rises toward the two-dimensional strip's 1 as b/a grows.
TEST(PlateAddedMassReference, TheShippedTableLiesBetweenItsClosedFormBounds) {
  const std::string path = CASTOR_SOURCE_DIR "/data/cfd/reference/plate_added_mass.csv";
  const ReferenceTable t = readReferenceTable(path);
  const double rho = 1000.0, a = 0.06;
  const double square = rectangularPlateAddedMass_kg(t, path, a, a, rho);
  EXPECT_GT(square, rho * a * a * a / 3.0);
  EXPECT_LT(square, 8.0 / 3.0 * rho * std::pow(a * a / M_PI, 1.5));
  double last = 0.0;
  for (double r : {1.0, 1.2, 1.6, 2.2, 3.5, 5.5, 9.0, 10.0}) {
    const double ca = rectangularPlateAddedMass_kg(t, path, a, r * a, rho) / (rho * M_PI / 4.0 * a * a * r * a);
    EXPECT_GT(ca, last) << r;
    EXPECT_LT(ca, 1.0) << r;
    last = ca;
  }
  EXPECT_GT(last, 0.94);
}
