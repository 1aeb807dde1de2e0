// Tests plugin/src/hydro/foot_coefficients.cpp: the coefficient models and the table's interpolation.
#include "castor/hydro/foot_coefficients.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace castor::hydro;

TEST(FlatPlate, KnownValues) {
  EXPECT_NEAR(flatPlateCoefficients(M_PI / 2).drag, 2.0, 1e-15);
  EXPECT_NEAR(flatPlateCoefficients(M_PI / 2).lift, 0.0, 1e-15);
  EXPECT_NEAR(flatPlateCoefficients(0.0).drag, 0.0, 1e-15);
  EXPECT_NEAR(flatPlateCoefficients(M_PI / 4).lift, 1.0, 1e-15);
  const double a = 0.37;
  EXPECT_NEAR(flatPlateCoefficients(a).drag, 2 * std::sin(a) * std::sin(a), 1e-15);
}

TEST(FlatPlate, FromTheSineIsTheSameLawAsFromTheAngle) {
  for (double a : {0.0, 1e-6, 0.21, 0.37, M_PI / 4, 1.2, 1.5, M_PI / 2 - 1e-6, M_PI / 2}) {
    const FootCoefficients by_angle = flatPlateCoefficients(a);
    const FootCoefficients by_sine = flatPlateCoefficientsFromSine(std::sin(a));
    EXPECT_NEAR(by_sine.drag, by_angle.drag, 4e-16 * 2.0) << a;
    // cos from sqrt(1 - s^2) carries the rounding of s, relative 1e-16 / cos^2: ~1e-10 at 1e-6 rad from 90 deg.
    EXPECT_NEAR(by_sine.lift, by_angle.lift, 2e-16 * 2.0 / std::max(1e-12, std::cos(a))) << a;
  }
  EXPECT_EQ(flatPlateCoefficientsFromSine(1.0).lift, 0.0);
  EXPECT_EQ(flatPlateCoefficientsFromSine(0.0).drag, 0.0);
}

namespace {
// One law of each model: a table, a constant and the flat plate (in that order).
struct EveryLaw {
  CoefficientLaw table, constant, flat;
  EveryLaw() {
    table.model = CoefficientModel::table;
    table.table = CoefficientTable{{0.0, 0.5, M_PI / 2}, {0.1, 0.9, 1.7}, {0.0, 0.6, 0.2}};
    constant.model = CoefficientModel::constant;
    constant.constant = {1.3, 0.4};
  }
};
}  // namespace

TEST(Evaluate, AtTheSineAgreesWithAtTheAngleForEveryLaw) {
  const EveryLaw laws;
  const CoefficientLaw &table = laws.table, &constant = laws.constant, &flat = laws.flat;
  for (const CoefficientLaw* law : {&table, &constant, &flat})
    for (double a : {0.0, 0.25, 0.8, 1.4, M_PI / 2}) {
      EXPECT_NEAR(evaluateAtSine(*law, std::sin(a)).drag, evaluate(*law, a).drag, 1e-12) << a;
      EXPECT_NEAR(evaluateAtSine(*law, std::sin(a)).lift, evaluate(*law, a).lift, 1e-12) << a;
    }
}

// plateForce's coefficients: C_D and C_L / cos(alpha), against evaluate() at the angle.
TEST(Evaluate, PlateCoefficientsAreDragAndLiftOverCosineForEveryLaw) {
  const EveryLaw laws;
  const CoefficientLaw &table = laws.table, &constant = laws.constant, &flat = laws.flat;
  for (const CoefficientLaw* law : {&table, &constant, &flat})
    for (double a : {0.0, 0.25, 0.8, 1.4}) {
      const PlateCoefficients c = plateCoefficientsAtSine(*law, std::sin(a));
      EXPECT_NEAR(c.drag, evaluate(*law, a).drag, 1e-12) << a;
      EXPECT_NEAR(c.lift_per_cos, evaluate(*law, a).lift / std::cos(a), 1e-12) << a;
    }
  // At 90 degrees there is no lift direction: no lift for the laws that divide by the cosine.
  EXPECT_EQ(plateCoefficientsAtSine(constant, 1.0).lift_per_cos, 0.0);
  EXPECT_EQ(plateCoefficientsAtSine(flat, 1.0).lift_per_cos, 2.0);  // times a zero-length direction
}

TEST(Table, InterpolatesLinearlyAndClampsAtEnds) {
  CoefficientTable t{{0.0, 0.5, M_PI / 2}, {0.1, 0.9, 1.7}, {0.0, 0.6, 0.2}};
  EXPECT_NEAR(tableCoefficients(t, 0.25).drag, 0.5, 1e-12);
  EXPECT_NEAR(tableCoefficients(t, 0.25).lift, 0.3, 1e-12);
  EXPECT_NEAR(tableCoefficients(t, 2.0).drag, 1.7, 1e-12);
}
