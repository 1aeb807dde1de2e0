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

// The row is found by a guess from even spacing and a walk to the neighbours: on an evenly spaced
// table and on a very uneven one, every angle (the rows themselves, either side of them, between
// them) gets the interpolation between the two rows a binary search finds, bit for bit.
TEST(Table, FindsTheRowsABinarySearchFindsWhateverTheSpacing) {
  const auto byBinarySearch = [](const CoefficientTable& t, double alpha) {
    const auto hi =
        static_cast<std::size_t>(std::upper_bound(t.alpha_rad.begin(), t.alpha_rad.end(), alpha) - t.alpha_rad.begin());
    const std::size_t lo = hi - 1;
    const double w = (alpha - t.alpha_rad[lo]) / (t.alpha_rad[hi] - t.alpha_rad[lo]);
    return FootCoefficients{t.drag[lo] + w * (t.drag[hi] - t.drag[lo]), t.lift[lo] + w * (t.lift[hi] - t.lift[lo])};
  };
  CoefficientTable even, uneven;
  for (int i = 0; i <= 18; ++i) {
    even.alpha_rad.push_back(i * (M_PI / 2) / 18);
    // Crowded near 0 and near pi/2, sparse in the middle.
    const double x = static_cast<double>(i) / 18;
    uneven.alpha_rad.push_back((M_PI / 2) * (x < 0.5 ? 0.5 * std::pow(2 * x, 3) : 1 - 0.5 * std::pow(2 - 2 * x, 3)));
    for (CoefficientTable* t : {&even, &uneven}) {
      t->drag.push_back(0.1 + 1.9 * std::sin(0.37 * i) * std::sin(0.37 * i));
      t->lift.push_back(std::cos(0.91 * i));
    }
  }
  int checked = 0;
  for (const CoefficientTable* t : {&even, &uneven}) {
    const std::vector<double>& a = t->alpha_rad;
    for (std::size_t r = 0; r + 1 < a.size(); ++r)
      for (double alpha : {a[r], std::nextafter(a[r], 10.0), 0.5 * (a[r] + a[r + 1]), 0.9 * a[r] + 0.1 * a[r + 1],
                           std::nextafter(a[r + 1], -10.0)}) {
        if (!(alpha > a.front() && alpha < a.back())) continue;  // the ends are clamped, not searched
        const FootCoefficients got = tableCoefficients(*t, alpha), want = byBinarySearch(*t, alpha);
        EXPECT_EQ(got.drag, want.drag) << alpha;
        EXPECT_EQ(got.lift, want.lift) << alpha;
        ++checked;
      }
  }
  EXPECT_GT(checked, 150);
}
