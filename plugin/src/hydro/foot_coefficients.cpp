#include "castor/hydro/foot_coefficients.hpp"

#include <algorithm>
#include <cmath>

namespace castor::hydro {

FootCoefficients flatPlateCoefficients(double alpha_rad) {
  const double s = std::sin(alpha_rad), c = std::cos(alpha_rad);
  return {2.0 * s * s, 2.0 * s * c};
}

FootCoefficients tableCoefficients(const CoefficientTable& table, double alpha_rad) {
  const auto& a = table.alpha_rad;
  if (alpha_rad <= a.front()) return {table.drag.front(), table.lift.front()};
  if (alpha_rad >= a.back()) return {table.drag.back(), table.lift.back()};
  // The row below alpha: guessed as if the rows were evenly spaced (the shipped tables are, so the
  // guess is that row or its neighbour), then stepped to the row with a[lo] <= alpha < a[lo + 1],
  // the one a binary search finds, whatever the spacing.
  const std::size_t last = a.size() - 1;
  const double guess = (alpha_rad - a.front()) / (a.back() - a.front()) * static_cast<double>(last);
  std::size_t lo = guess >= 0.0 ? std::min(static_cast<std::size_t>(guess), last - 1) : 0;
  while (lo > 0 && a[lo] > alpha_rad) --lo;
  while (lo + 1 < last && a[lo + 1] <= alpha_rad) ++lo;
  const std::size_t hi = lo + 1;
  const double w = (alpha_rad - a[lo]) / (a[hi] - a[lo]);
  return {table.drag[lo] + w * (table.drag[hi] - table.drag[lo]), table.lift[lo] + w * (table.lift[hi] - table.lift[lo])};
}

FootCoefficients evaluate(const CoefficientLaw& law, double alpha_rad) {
  switch (law.model) {
    case CoefficientModel::flat_plate: return flatPlateCoefficients(alpha_rad);
    case CoefficientModel::constant: return law.constant;
    case CoefficientModel::table: return tableCoefficients(law.table, alpha_rad);
  }
  return {};
}

}  // namespace castor::hydro
