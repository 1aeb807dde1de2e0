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

/// The argument of the one logarithm that asinh(t2 / h) - asinh(t1 / h) is, for t1 < t2, h > 0,
/// R_i = sqrt(t_i^2 + h^2): a ratio of sums that do not cancel (t + R for t >= 0, R - t for t <= 0).
inline double asinhDifferenceArgument(double t1, double t2, double R1, double R2, double h2) {
  if (t1 >= 0.0) return (t2 + R2) / (t1 + R1);
  if (t2 <= 0.0) return (R1 - t1) / (R2 - t2);
  return (t2 + R2) * (R1 - t1) / h2;
}

/// The closed form above in two halves, with the logarithm between them, so that several
/// segments' logarithms can be taken one after another (crossFlowIntegralsOfSegments) while their
/// other work overlaps: the start, up to the square roots and the logarithm's argument ...
// Every member is set by closedFormStart (left uninitialised here: an array of them is filled for
// every evaluation).
struct ClosedFormStart {
  Vec3 p;
  double nb, t0, t1, t2, h2;
  double R1, R2, R1sq, R2sq;
  double log_argument;  // of D; 1 where h2 = 0 (h^2 D -> 0 as h -> 0)
};
[[gnu::always_inline]] inline ClosedFormStart closedFormStart(const Vec3& a, const Vec3& b, double L) {
  ClosedFormStart c;
  const double bb = b.squaredNorm();
  const double inv_bb = 1.0 / bb;
  c.nb = std::sqrt(bb);
  c.t0 = a.dot(b) * inv_bb;
  c.p = a - c.t0 * b;
  c.h2 = c.p.squaredNorm() * inv_bb;  // |a x b|^2 / |b|^4, as p is normal to b
  c.t1 = c.t0;
  c.t2 = c.t0 + L;
  c.R1sq = c.t1 * c.t1 + c.h2;
  c.R2sq = c.t2 * c.t2 + c.h2;
  c.R1 = std::sqrt(c.R1sq);
  c.R2 = std::sqrt(c.R2sq);
  c.log_argument = c.h2 > 0.0 ? asinhDifferenceArgument(c.t1, c.t2, c.R1, c.R2, c.h2) : 1.0;
  return c;
}

/// ... h^2 D from the start ...
inline double closedFormH2D(const ClosedFormStart& c) { return c.h2 > 0.0 ? c.h2 * std::log(c.log_argument) : 0.0; }

/// ... and the rest.
[[gnu::always_inline]] inline CrossFlowIntegrals closedFormFinish(const ClosedFormStart& c, const Vec3& b, double h2D) {
  const double t1 = c.t1, t2 = c.t2, h2 = c.h2, R1 = c.R1, R2 = c.R2;
  const double K0 = 0.5 * (t2 * R2 - t1 * R1 + h2D);
  const double K1 = (R2 * c.R2sq - R1 * c.R1sq) * (1.0 / 3.0);
  const double K2 = 0.125 * (t2 * (2.0 * t2 * t2 + h2) * R2 - t1 * (2.0 * t1 * t1 + h2) * R1 - h2 * h2D);
  CrossFlowIntegrals out;
  out.i0 = c.nb * (K0 * c.p + K1 * b);
  out.i1 = c.nb * (K1 * c.p + K2 * b) - c.t0 * out.i0;
  return out;
}

/// The closed form above; needs b != 0.
[[gnu::always_inline]] inline CrossFlowIntegrals crossFlowClosedForm(const Vec3& a, const Vec3& b, double L) {
  const ClosedFormStart c = closedFormStart(a, b, L);
  return closedFormFinish(c, b, closedFormH2D(c));
}

/// Where crossFlowIntegrals takes the series.
inline bool crossFlowTakesSeries(const Vec3& a, const Vec3& b, double L) {
  const Vec3 c = a + (0.5 * L) * b;
  return 16.0 * L * L * b.squaredNorm() <= c.squaredNorm();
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
  if (detail::crossFlowTakesSeries(a, b, L)) return detail::crossFlowSeries(a, b, L);
  return detail::crossFlowClosedForm(a, b, L);
}

/// Most segments crossFlowIntegralsOfSegments takes at once.
constexpr int kCrossFlowSegmentsAtOnce = 8;

/// Up to kCrossFlowSegmentsAtOnce segments' a, b (component c of segment i at [c][i]) and L ...
struct CrossFlowSegments {
  double a[3][kCrossFlowSegmentsAtOnce];
  double b[3][kCrossFlowSegmentsAtOnce];
  double L[kCrossFlowSegmentsAtOnce];
};
/// ... and their I0 and I1, laid out alike.
struct CrossFlowIntegralsSoA {
  double i0[3][kCrossFlowSegmentsAtOnce];
  double i1[3][kCrossFlowSegmentsAtOnce];
};

/// crossFlowIntegrals of the first n <= kCrossFlowSegmentsAtOnce segments: the same arithmetic,
/// bit for bit, component by component across the segments, so that the compiler takes two
/// segments in one vector instruction. Every segment's closed form is computed up to its
/// logarithm's argument (the argument chosen without a branch; the lanes that take the series
/// compute it unused), then the logarithms one after another, then the rest; the series, which
/// few segments take, is computed segment by segment over the closed form's result.
inline void crossFlowIntegralsOfSegments(int n, const CrossFlowSegments& in, CrossFlowIntegralsSoA& out) {
  constexpr int N = kCrossFlowSegmentsAtOnce;
  const double(&ax)[N] = in.a[0], (&ay)[N] = in.a[1], (&az)[N] = in.a[2];
  const double(&bx)[N] = in.b[0], (&by)[N] = in.b[1], (&bz)[N] = in.b[2];
  double nb[N], t0[N], px[N], py[N], pz[N], h2[N], t1[N], t2[N], R1[N], R2[N], R1sq[N], R2sq[N], arg[N], h2D[N];
  double series[N];  // 1 where the segment takes the series (a double, as a bool would keep the loop scalar)
  for (int i = 0; i < n; ++i) {
    // detail::crossFlowTakesSeries
    const double L = in.L[i], l = 0.5 * L;
    const double cx = ax[i] + l * bx[i], cy = ay[i] + l * by[i], cz = az[i] + l * bz[i];
    const double bb = (bx[i] * bx[i] + by[i] * by[i]) + bz[i] * bz[i];
    series[i] = 16.0 * L * L * bb <= (cx * cx + cy * cy) + cz * cz ? 1.0 : 0.0;
    // detail::closedFormStart
    const double inv_bb = 1.0 / bb;
    nb[i] = std::sqrt(bb);
    t0[i] = ((ax[i] * bx[i] + ay[i] * by[i]) + az[i] * bz[i]) * inv_bb;
    px[i] = ax[i] - t0[i] * bx[i];
    py[i] = ay[i] - t0[i] * by[i];
    pz[i] = az[i] - t0[i] * bz[i];
    h2[i] = ((px[i] * px[i] + py[i] * py[i]) + pz[i] * pz[i]) * inv_bb;
    t1[i] = t0[i];
    t2[i] = t0[i] + L;
    R1sq[i] = t1[i] * t1[i] + h2[i];
    R2sq[i] = t2[i] * t2[i] + h2[i];
    R1[i] = std::sqrt(R1sq[i]);
    R2[i] = std::sqrt(R2sq[i]);
    // detail::asinhDifferenceArgument's three cases as one quotient
    // (every candidate computed first: a selection of computed values needs no branch)
    const bool after = t1[i] >= 0.0, before = t2[i] <= 0.0;
    const double up = t2[i] + R2[i], down = R1[i] - t1[i], across = up * down;
    const double up1 = t1[i] + R1[i], down2 = R2[i] - t2[i];
    const double num = after ? up : (before ? down : across);
    const double den = after ? up1 : (before ? down2 : h2[i]);
    arg[i] = num / den;
  }
  for (int i = 0; i < n; ++i) h2D[i] = series[i] == 0.0 && h2[i] > 0.0 ? h2[i] * std::log(arg[i]) : 0.0;
  for (int i = 0; i < n; ++i) {
    // detail::closedFormFinish
    const double K0 = 0.5 * (t2[i] * R2[i] - t1[i] * R1[i] + h2D[i]);
    const double K1 = (R2[i] * R2sq[i] - R1[i] * R1sq[i]) * (1.0 / 3.0);
    const double K2 =
        0.125 * (t2[i] * (2.0 * t2[i] * t2[i] + h2[i]) * R2[i] - t1[i] * (2.0 * t1[i] * t1[i] + h2[i]) * R1[i] - h2[i] * h2D[i]);
    const double i0x = nb[i] * (K0 * px[i] + K1 * bx[i]);
    const double i0y = nb[i] * (K0 * py[i] + K1 * by[i]);
    const double i0z = nb[i] * (K0 * pz[i] + K1 * bz[i]);
    out.i0[0][i] = i0x;
    out.i0[1][i] = i0y;
    out.i0[2][i] = i0z;
    out.i1[0][i] = nb[i] * (K1 * px[i] + K2 * bx[i]) - t0[i] * i0x;
    out.i1[1][i] = nb[i] * (K1 * py[i] + K2 * by[i]) - t0[i] * i0y;
    out.i1[2][i] = nb[i] * (K1 * pz[i] + K2 * bz[i]) - t0[i] * i0z;
  }
  for (int i = 0; i < n; ++i) {
    if (series[i] == 0.0) continue;
    const CrossFlowIntegrals s = detail::crossFlowSeries(Vec3(ax[i], ay[i], az[i]), Vec3(bx[i], by[i], bz[i]), in.L[i]);
    for (int c = 0; c < 3; ++c) {
      out.i0[c][i] = s.i0[c];
      out.i1[c][i] = s.i1[c];
    }
  }
}

/// The same for segments given as vectors, out[i] for a[i], b[i], L[i].
inline void crossFlowIntegralsOfSegments(int n, const Vec3* a, const Vec3* b, const double* L, CrossFlowIntegrals* out) {
  CrossFlowSegments in;
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      in.a[c][i] = a[i][c];
      in.b[c][i] = b[i][c];
    }
    in.L[i] = L[i];
  }
  CrossFlowIntegralsSoA got;
  crossFlowIntegralsOfSegments(n, in, got);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      out[i].i0[c] = got.i0[c][i];
      out[i].i1[c] = got.i1[c][i];
    }
}

}  // namespace castor::hydro
