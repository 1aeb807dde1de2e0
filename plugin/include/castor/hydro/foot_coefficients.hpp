#pragma once
// Drag and lift coefficients of the webbed foot as functions of the angle of attack alpha, the
// angle between the foot plane and the relative flow, alpha in [0, pi/2] (the plate is
// two-sided, so larger angles fold back into this range). Textbook convention: F = 1/2 rho C A v^2
// (physics.md 4.1; the paper's C* of (3-20) is half of this C).

#include <algorithm>
#include <cmath>
#include <vector>

namespace castor::hydro {

struct FootCoefficients {
  double drag = 0.0;  // C_D, dimensionless
  double lift = 0.0;  // C_L, dimensionless
};

/// Flat plate in the Newtonian (normal-force) approximation: C_D = 2 sin^2(alpha),
/// C_L = 2 sin(alpha) cos(alpha); the resultant is normal to the plate with C_N = 2 sin(alpha).
/// At alpha = 90 deg: C_D = 2, C_L = 0.
FootCoefficients flatPlateCoefficients(double alpha_rad);
/// The same law from s = sin(alpha) in [0, 1], with cos(alpha) = sqrt(1 - s^2) (alpha is in
/// [0, pi/2]): C_D = 2 s^2, C_L = 2 s sqrt(1 - s^2). plateForce has the sine at hand, so no
/// inverse sine and no sine and cosine are needed.
inline FootCoefficients flatPlateCoefficientsFromSine(double sin_alpha) {
  const double s = sin_alpha;
  // (1 - s)(1 + s) rather than 1 - s^2: no cancellation near alpha = 90 deg.
  const double c = std::sqrt(std::max(0.0, (1.0 - s) * (1.0 + s)));
  return {2.0 * s * s, 2.0 * s * c};
}

/// A table alpha -> (C_D, C_L), linearly interpolated; alpha strictly increasing, at least two
/// rows, covering [0, pi/2] (what the scene's reader, scene/coefficient_table_file.hpp, checks).
struct CoefficientTable {
  std::vector<double> alpha_rad;
  std::vector<double> drag;
  std::vector<double> lift;
};

FootCoefficients tableCoefficients(const CoefficientTable& table, double alpha_rad);

enum class CoefficientModel { flat_plate, constant, table };

/// One foot's choice of coefficient model (selectable per foot in the scene).
struct CoefficientLaw {
  CoefficientModel model = CoefficientModel::flat_plate;
  FootCoefficients constant;  // used when model == constant
  CoefficientTable table;     // used when model == table
};

FootCoefficients evaluate(const CoefficientLaw& law, double alpha_rad);
/// evaluate() given sin(alpha) in [0, 1]: the flat plate straight from the sine, the constant law
/// without the angle, the table at alpha = asin(sin_alpha).
inline FootCoefficients evaluateAtSine(const CoefficientLaw& law, double sin_alpha) {
  switch (law.model) {
    case CoefficientModel::flat_plate: return flatPlateCoefficientsFromSine(sin_alpha);
    case CoefficientModel::constant: return law.constant;
    case CoefficientModel::table: return tableCoefficients(law.table, std::asin(sin_alpha));
  }
  return {};
}

/// What plateForce needs from a law: C_D, and C_L / cos(alpha) (the lift acts along a vector of
/// length cos(alpha)), from s = sin(alpha) in [0, 1]. The flat plate's is 2 s exactly (no square
/// root, no division); the other laws divide evaluateAtSine's C_L by cos(alpha), with no lift
/// when cos(alpha) <= 1e-12.
struct PlateCoefficients {
  double drag = 0.0;          // C_D
  double lift_per_cos = 0.0;  // C_L / cos(alpha)
};
inline PlateCoefficients plateCoefficientsAtSine(const CoefficientLaw& law, double sin_alpha) {
  const double s = sin_alpha;
  if (law.model == CoefficientModel::flat_plate) return {2.0 * s * s, 2.0 * s};
  const FootCoefficients c = evaluateAtSine(law, s);
  const double cos_alpha = std::sqrt(std::max(0.0, (1.0 - s) * (1.0 + s)));
  return {c.drag, cos_alpha > 1e-12 ? c.lift / cos_alpha : 0.0};
}

}  // namespace castor::hydro
