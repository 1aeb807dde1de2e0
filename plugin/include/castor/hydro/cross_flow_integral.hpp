#pragma once
// The exact integrals of the cross-flow (Morison) law along a rigid straight segment
// (docs/physics.md §4.6). On such a segment the velocity relative to the water normal to the axis
// is linear in the distance s from the start, v_n(s) = a + s b, and the law
// dF = -1/2 rho C_D d |v_n| v_n ds needs
//   I0 = int_0^L |a + s b| (a + s b) ds,   I1 = int_0^L s |a + s b| (a + s b) ds.
// With t = s + t0, t0 = a.b / b.b, the velocity is p + t b with p = a - t0 b normal to b, and
// |v_n| = |b| R(t), R = sqrt(t^2 + h^2), h = |a x b| / |b|^2 (the distance, in s, from the
// segment's line to where v_n would vanish). Then, K_n = int t^n R dt over [t0, t0 + L],
//   K0 = [t R / 2] + h^2 D / 2,   K1 = [R^3 / 3],   K2 = [t (2 t^2 + h^2) R / 8] - h^4 D / 8,
//   D = asinh(t2 / h) - asinh(t1 / h),
//   I0 = |b| (p K0 + b K1),   I1 = |b| (p K1 + b K2) - t0 I0.
// With h = 0 (a parallel to b) R = |t| and the same forms are the piecewise polynomials of a v_n
// that changes sign at t = 0. Where |b| L is small against the velocity c at the segment's middle
// the forms above cancel (t0 and h are then large against L); there the square root is expanded
// about the middle instead, u = s - L/2, z = u |b| / |c|, mu = c.b / (|c| |b|):
//   |c + u b| = |c| sqrt(1 + 2 mu z + z^2) = |c| sum_n g_n z^n,
//   g_n = P_n(-mu) + 2 mu P_{n-1}(-mu) + P_{n-2}(-mu)   (P_n Legendre's, |g_n| <= 4),
// from Legendre's generating function (1 - 2 x z + z^2)^(-1/2) = sum P_n(x) z^n times
// (1 - 2 x z + z^2), x = -mu. The series converges for |z| < 1; it is used for |z| <= 1/8.

#include <array>
#include <cmath>

#include "castor/core/types.hpp"

namespace castor::hydro {

/// int_0^L |v_n| v_n ds and int_0^L s |v_n| v_n ds, m^3/s^2 and m^4/s^2.
struct CrossFlowIntegrals {
  Vec3 i0 = Vec3::Zero();
  Vec3 i1 = Vec3::Zero();
};

namespace detail {

/// asinh(t2 / h) - asinh(t1 / h) for t1 < t2, h > 0, R_i = sqrt(t_i^2 + h^2): one logarithm, of a
/// ratio of sums that do not cancel (t + R for t >= 0, R - t for t <= 0).
inline double asinhDifference(double t1, double t2, double R1, double R2, double h2) {
  if (t1 >= 0.0) return std::log((t2 + R2) / (t1 + R1));
  if (t2 <= 0.0) return std::log((R1 - t1) / (R2 - t2));
  return std::log((t2 + R2) * (R1 - t1) / h2);
}

/// The closed form above; needs b != 0.
[[gnu::always_inline]] inline CrossFlowIntegrals crossFlowClosedForm(const Vec3& a, const Vec3& b, double L) {
  const double bb = b.squaredNorm();
  const double inv_bb = 1.0 / bb;
  const double nb = std::sqrt(bb);
  const double t0 = a.dot(b) * inv_bb;
  const Vec3 p = a - t0 * b;
  const double h2 = p.squaredNorm() * inv_bb;  // |a x b|^2 / |b|^4, as p is normal to b
  const double t1 = t0, t2 = t0 + L;
  const double R1sq = t1 * t1 + h2, R2sq = t2 * t2 + h2;
  const double R1 = std::sqrt(R1sq), R2 = std::sqrt(R2sq);
  const double h2D = h2 > 0.0 ? h2 * asinhDifference(t1, t2, R1, R2, h2) : 0.0;  // h^2 D -> 0 as h -> 0
  const double K0 = 0.5 * (t2 * R2 - t1 * R1 + h2D);
  const double K1 = (R2 * R2sq - R1 * R1sq) * (1.0 / 3.0);
  const double K2 = 0.125 * (t2 * (2.0 * t2 * t2 + h2) * R2 - t1 * (2.0 * t1 * t1 + h2) * R1 - h2 * h2D);
  CrossFlowIntegrals out;
  out.i0 = nb * (K0 * p + K1 * b);
  out.i1 = nb * (K1 * p + K2 * b) - t0 * out.i0;
  return out;
}

/// The series about the middle above; needs |b| L / 2 <= |c| / 8, c = a + b L / 2.
inline CrossFlowIntegrals crossFlowSeries(const Vec3& a, const Vec3& b, double L) {
  const double l = 0.5 * L;
  const Vec3 c = a + l * b;
  const double nc = c.norm();
  CrossFlowIntegrals out;
  if (nc == 0.0) return out;  // then b = 0 too: no flow across
  const double nb = b.norm();
  const double z = nb * l / nc;  // <= 1/8
  const double mu = nb > 0.0 ? c.dot(b) / (nc * nb) : 0.0;
  const double x = -mu;
  // S_k = int_{-l}^{l} u^k sqrt(1 + 2 mu z(u) + z(u)^2) du / (2 l^(k+1)) = sum_n g_n z^n / (n + k + 1),
  // over n + k even.
  double S0 = 0.0, S1 = 0.0, S2 = 0.0;
  double p_nm2 = 0.0, p_nm1 = 0.0, p_n = 1.0;  // P_{n-2}, P_{n-1}, P_n at x
  double zn = 1.0;
  // Up to 20 terms, stopped once z^n < 1e-18: at most 4 z^n / (1 - z) < 5e-18 of the leading
  // term is left out ((1/8)^20 = 1.1e-18).
  constexpr int kTerms = 20;
  constexpr std::array<double, kTerms + 3> inv = [] {
    std::array<double, kTerms + 3> r{};
    for (int k = 1; k < kTerms + 3; ++k) r[k] = 1.0 / k;
    return r;
  }();
  for (int n = 0; n < kTerms && zn >= 1e-18; ++n) {
    const double term = (p_n + 2.0 * mu * p_nm1 + p_nm2) * zn;  // g_n z^n
    if (n % 2 == 0) {
      S0 += term * inv[n + 1];
      S2 += term * inv[n + 3];
    } else {
      S1 += term * inv[n + 2];
    }
    const double p_np1 = ((2 * n + 1) * x * p_n - n * p_nm1) * inv[n + 1];
    p_nm2 = p_nm1;
    p_nm1 = p_n;
    p_n = p_np1;
    zn *= z;
  }
  // |v| = |c| sqrt(...), v = c + u b; the u-powers of z are folded into S_k's l^(k+1).
  const double w = 2.0 * l * nc;
  const Vec3 mid0 = w * (S0 * c + (l * S1) * b);        // int |v| v du
  const Vec3 mid1 = w * l * ((S1 * c) + (l * S2) * b);  // int u |v| v du
  out.i0 = mid0;
  out.i1 = mid1 + l * mid0;  // s = u + l
  return out;
}

}  // namespace detail

/// I0 and I1 above for v_n(s) = a + s b over [0, L]; a and b normal to the segment's axis. The
/// series where |b| L <= |c| / 4 (|z| <= 1/8), the closed form elsewhere.
[[gnu::always_inline]] inline CrossFlowIntegrals crossFlowIntegrals(const Vec3& a, const Vec3& b, double L) {
  const Vec3 c = a + (0.5 * L) * b;
  if (16.0 * L * L * b.squaredNorm() <= c.squaredNorm()) return detail::crossFlowSeries(a, b, L);
  return detail::crossFlowClosedForm(a, b, L);
}

}  // namespace castor::hydro
