// Tests plugin/include/castor/hydro/limb_drag.hpp and cross_flow_integral.hpp: the limbs'
// cross-flow (Morison) drag integrated exactly along each segment, against closed forms worked by
// hand, an adaptive quadrature of the law, and the strip sum it replaced (limb_drag_strips.hpp).
#include "castor/hydro/limb_drag.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "limb_drag_strips.hpp"

using namespace castor;
using namespace castor::hydro;

namespace {

constexpr double kRho = 998.2;
LimbSegment segment() {
  LimbSegment s;
  s.start_L = Vec3(0.01, -0.02, 0.005);
  s.axis_L = Vec3(0.2, -0.3, -0.9).normalized();
  s.length_m = 0.137;
  s.diameter_m = 0.023;
  s.drag_coefficient = 1.13;
  return s;
}

RigidState towed(const Vec3& v_W) {
  RigidState st;
  st.p_WLo = Vec3(0.4, -1.2, 0.3);
  st.R_WL = Eigen::AngleAxisd(0.7, Vec3(0.3, 0.5, -0.2).normalized()).toRotationMatrix();
  st.v_W = v_W;
  return st;
}

double kFactor(const LimbSegment& s) { return 0.5 * kRho * s.drag_coefficient * s.diameter_m; }

// Adaptive Simpson of a vector function on [lo, hi] to an absolute tolerance.
using VecFn = std::function<Vec3(double)>;
Vec3 simpson(const VecFn& f, double lo, double hi, const Vec3& flo, const Vec3& fmid, const Vec3& fhi, const Vec3& whole,
             double tol, int depth) {
  const double mid = 0.5 * (lo + hi);
  const Vec3 fl = f(0.5 * (lo + mid)), fr = f(0.5 * (mid + hi));
  const Vec3 left = (mid - lo) / 6.0 * (flo + 4.0 * fl + fmid), right = (hi - mid) / 6.0 * (fmid + 4.0 * fr + fhi);
  const Vec3 both = left + right;
  if (depth <= 0 || (both - whole).norm() <= 15.0 * tol) return both + (both - whole) / 15.0;
  return simpson(f, lo, mid, flo, fl, fmid, left, 0.5 * tol, depth - 1) +
         simpson(f, mid, hi, fmid, fr, fhi, right, 0.5 * tol, depth - 1);
}
Vec3 quadrature(const VecFn& f, double lo, double hi, double tol) {
  const Vec3 a = f(lo), m = f(0.5 * (lo + hi)), b = f(hi);
  return simpson(f, lo, hi, a, m, b, (hi - lo) / 6.0 * (a + 4.0 * m + b), tol, 60);
}

// I0 and I1 of cross_flow_integral.hpp by quadrature, 1e-12 of scale |v_n|max^2 L^(k+1).
CrossFlowIntegrals integralsByQuadrature(const Vec3& a, const Vec3& b, double L) {
  const double v_max = std::max(a.norm(), (a + L * b).norm());
  const double scale = v_max * v_max * L;
  CrossFlowIntegrals q;
  q.i0 = quadrature(
      [&](double s) {
        const Vec3 v = a + s * b;
        return Vec3(v.norm() * v);
      },
      0.0, L, 1e-12 * scale);
  q.i1 = quadrature(
      [&](double s) {
        const Vec3 v = a + s * b;
        return Vec3(s * v.norm() * v);
      },
      0.0, L, 1e-12 * scale * L);
  return q;
}

void expectNear(const Vec3& got, const Vec3& want, double tol, const char* what) {
  EXPECT_LT((got - want).norm(), tol) << what << ": got " << got.transpose() << ", expected " << want.transpose();
}

// Unit vectors normal to e.
struct Normals {
  Vec3 e, n1, n2;
};
Normals normalsTo(const Vec3& e) {
  const Vec3 n1 = e.cross(Vec3(0.3, 0.8, -0.1)).normalized();
  return {e, n1, e.cross(n1)};
}

}  // namespace

TEST(LimbDrag, BroadsideTranslationIsTheUniformLoadAtTheMiddle) {
  const LimbSegment s = segment();
  RigidState st = towed(Vec3::Zero());
  const Vec3 e_W = st.R_WL * s.axis_L;
  const Vec3 across = e_W.cross(Vec3(0.1, 0.7, 0.2)).normalized();
  const double u = 0.43;
  st.v_W = u * across;
  const Wrench w = limbDrag(s, st, Vec3::Zero(), kRho);
  const Vec3 expected = -kFactor(s) * s.length_m * u * u * across;  // -1/2 rho C_D d L |v| v
  expectNear(w.force_N, expected, 1e-14 * expected.norm(), "force");
  const Vec3 mid = st.R_WL * (s.start_L + 0.5 * s.length_m * s.axis_L);
  expectNear(w.moment_Nm, mid.cross(expected), 1e-14 * expected.norm(), "moment");
}

TEST(LimbDrag, ObliqueTowOnlyTheNormalComponentCountsAndAlongTheAxisNothing) {
  const LimbSegment s = segment();
  RigidState st = towed(Vec3::Zero());
  const Vec3 e_W = st.R_WL * s.axis_L;
  const Vec3 n = e_W.cross(Vec3(0.4, -0.1, 0.6)).normalized();
  const double u = 0.61, theta = 0.52;  // angle between the tow and the axis
  st.v_W = u * (std::cos(theta) * e_W + std::sin(theta) * n);
  const Wrench w = limbDrag(s, st, Vec3::Zero(), kRho);
  const double expected = kFactor(s) * s.length_m * std::pow(u * std::sin(theta), 2);
  expectNear(w.force_N, -expected * n, 1e-14 * expected, "oblique");
  st.v_W = u * e_W;
  const Wrench along = limbDrag(s, st, Vec3::Zero(), kRho);
  EXPECT_LT(along.force_N.norm(), 1e-15 * expected);
  EXPECT_LT(along.moment_Nm.norm(), 1e-15 * expected);
  // Spinning about its own axis as well: still nothing across it.
  st.omega_W = 3.1 * e_W;
  st.v_W = u * e_W - st.omega_W.cross(st.R_WL * s.start_L);  // the axis itself moves along e only
  EXPECT_LT(limbDrag(s, st, Vec3::Zero(), kRho).force_N.norm(), 1e-14 * expected);
}

TEST(LimbDrag, TheCurrentEntersTheRelativeVelocity) {
  const LimbSegment s = segment();
  const Vec3 v(0.2, -0.1, 0.3), c(0.05, 0.12, -0.04);
  RigidState moving = towed(v), still = towed(v - c);
  moving.omega_W = still.omega_W = Vec3(0.7, -1.9, 2.4);
  const Wrench a = limbDrag(s, moving, c, kRho), b = limbDrag(s, still, Vec3::Zero(), kRho);
  const double scale = a.force_N.norm();
  ASSERT_GT(scale, 0.0);
  expectNear(a.force_N, b.force_N, 1e-14 * scale, "force");
  expectNear(a.moment_Nm, b.moment_Nm, 1e-14 * scale, "moment");
}

// Turning at W about its start, perpendicular to it: v_n(s) = s W (w x e), so
// F = -k W^2 L^3 / 3 along w x e and the moment about the start e x (-k W^2 L^4 / 4 (w x e)).
TEST(LimbDrag, SegmentSpinningAboutItsStartHasTheCubicAndQuarticClosedForms) {
  const LimbSegment s = segment();
  RigidState st = towed(Vec3::Zero());
  const Normals nr = normalsTo(st.R_WL * s.axis_L);
  const double W = 2.3;
  st.omega_W = W * nr.n1;
  st.v_W = -st.omega_W.cross(st.R_WL * s.start_L);  // the start at rest
  const Vec3 dir = nr.n1.cross(nr.e);
  const double k = kFactor(s), L = s.length_m;
  const Vec3 F = -k * W * W * std::pow(L, 3) / 3.0 * dir;
  const Vec3 M_start = nr.e.cross(-k * W * W * std::pow(L, 4) / 4.0 * dir);
  const Wrench w = limbDrag(s, st, Vec3::Zero(), kRho);
  expectNear(w.force_N, F, 1e-14 * F.norm(), "force");
  const Vec3 start_W = st.R_WL * s.start_L;
  expectNear(w.moment_Nm - start_W.cross(w.force_N), M_start, 1e-14 * M_start.norm(), "moment about the start");
}

// v_n = u (1 - s / s0) n changes sign at s0 inside the segment. With x = 1 - s/s0,
// int_0^L |v_n| v_n ds = u^2 s0 [x^2 |x| / 3]_{x_L}^{1} n and int s |v_n| v_n ds =
// u^2 s0^2 ([x^2 |x| / 3] - [x^3 |x| / 4])_{x_L}^{1} n, x_L = 1 - L / s0.
TEST(LimbDrag, NormalVelocityChangingSignInsideTheSegment) {
  const double L = 0.137;
  const Normals nr = normalsTo(Vec3(0.2, -0.3, -0.9).normalized());
  for (const double s0 : {0.3 * L, 0.5 * L, 1.0 / std::sqrt(2.0) * L, 0.93 * L}) {
    const double u = 0.37;
    const Vec3 a = u * nr.n2, b = -(u / s0) * nr.n2;
    const auto F3 = [](double x) { return x * x * std::abs(x) / 3.0; };
    const auto G4 = [](double x) { return x * x * x * std::abs(x) / 4.0; };
    const double xL = 1.0 - L / s0;
    const Vec3 i0 = u * u * s0 * (F3(1.0) - F3(xL)) * nr.n2;
    const Vec3 i1 = u * u * s0 * s0 * ((F3(1.0) - F3(xL)) - (G4(1.0) - G4(xL))) * nr.n2;
    const CrossFlowIntegrals got = crossFlowIntegrals(a, b, L);
    const double scale = u * u * std::max(1.0, (L / s0 - 1.0) * (L / s0 - 1.0)) * L;
    expectNear(got.i0, i0, 1e-15 * scale, "I0");
    expectNear(got.i1, i1, 1e-15 * scale * L, "I1");
    // Nearly parallel (a x b, the quadratic's discriminant, nearly zero: |v_n| has a sharp but
    // smooth minimum): against the adaptive quadrature of the law.
    for (const double skew : {1e-12, 1e-9, 1e-6}) {
      const Vec3 b_skew = b + skew * (u / L) * nr.n1;
      const CrossFlowIntegrals near = crossFlowIntegrals(a, b_skew, L), q = integralsByQuadrature(a, b_skew, L);
      expectNear(near.i0, q.i0, 1e-11 * scale, "I0, nearly parallel");
      expectNear(near.i1, q.i1, 1e-11 * scale * L, "I1, nearly parallel");
    }
  }
  // With s0 = L / 2 (x_L = -1) the two halves' forces cancel exactly.
  const Vec3 a = 0.37 * nr.n2, b = -(0.37 / (0.5 * L)) * nr.n2;
  EXPECT_LT(crossFlowIntegrals(a, b, L).i0.norm(), 1e-15 * 0.37 * 0.37 * L);
}

// General skew flows against the adaptive quadrature: both forms, their switch, and the extremes
// (|b| L tiny and huge against |a|, b = 0).
TEST(LimbDrag, GeneralSkewFlowMatchesAdaptiveQuadrature) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Normals nr = normalsTo(Vec3(0.6, 0.3, -0.7).normalized());
  const auto normal = [&](double scale) { return Vec3(scale * (U(rng) * nr.n1 + U(rng) * nr.n2)); };
  int checked = 0;
  for (const double ratio : {0.0, 1e-9, 1e-4, 0.05, 0.2, 0.24, 0.26, 0.3, 1.0, 3.0, 30.0, 1e4}) {
    for (int trial = 0; trial < 6; ++trial) {
      const double L = 0.05 + 0.1 * (U(rng) + 1.0);
      const Vec3 a = normal(0.4);
      const Vec3 b = ratio == 0.0 ? Vec3::Zero() : Vec3(normal(1.0).normalized() * (ratio * a.norm() / L));
      const CrossFlowIntegrals got = crossFlowIntegrals(a, b, L);
      const CrossFlowIntegrals q = integralsByQuadrature(a, b, L);
      const double v_max = std::max(a.norm(), (a + L * b).norm());
      const double scale = v_max * v_max * L;
      EXPECT_LT((got.i0 - q.i0).norm(), 1e-11 * scale) << "|b|L/|a| = " << ratio << ", trial " << trial;
      EXPECT_LT((got.i1 - q.i1).norm(), 1e-11 * scale * L) << "|b|L/|a| = " << ratio << ", trial " << trial;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 72);
}

// The series and the closed form agree where the integral switches between them (|b| L / |c| =
// 1/4, c the middle's velocity) and on either side of it.
TEST(LimbDrag, SeriesAndClosedFormAgreeAroundTheirSwitch) {
  const double L = 0.11;
  const Normals nr = normalsTo(Vec3(0.1, 0.9, 0.2).normalized());
  for (const double eps : {0.15, 0.2, 0.25, 0.3, 0.45}) {
    for (const double angle : {0.0, 0.7, 1.5708, 2.4, 3.14159}) {
      const Vec3 c = 0.3 * nr.n1;
      const Vec3 b = (eps * 0.3 / L) * (std::cos(angle) * nr.n1 + std::sin(angle) * nr.n2);
      const Vec3 a = c - 0.5 * L * b;
      const CrossFlowIntegrals s = detail::crossFlowSeries(a, b, L), f = detail::crossFlowClosedForm(a, b, L);
      const double scale = 0.09 * (1.0 + eps) * (1.0 + eps) * L;
      EXPECT_LT((s.i0 - f.i0).norm(), 1e-14 * scale) << eps << " " << angle;
      EXPECT_LT((s.i1 - f.i1).norm(), 1e-14 * scale * L) << eps << " " << angle;
    }
  }
}

// The strips it replaced converge to it: the midpoint rule's error falls as 1/n^2 (the order
// measured from n and 2n), on a link translating and turning in a current.
TEST(LimbDrag, StripSumConvergesToTheIntegralAsOneOverNSquared) {
  const LimbSegment s = segment();
  RigidState st = towed(Vec3(0.21, -0.13, 0.08));
  st.omega_W = Vec3(1.3, -2.1, 0.7);
  const Vec3 v_c_W(0.05, 0.02, -0.01);
  const Wrench exact = limbDrag(s, st, v_c_W, kRho);
  const double scale = exact.force_N.norm();
  ASSERT_GT(scale, 0.0);
  double previous_f = 0.0, previous_m = 0.0;
  for (int n = 4; n <= 256; n *= 2) {
    const Wrench strips = oracle::limbDragStripSum(s, st, v_c_W, kRho, n);
    const double err_f = (strips.force_N - exact.force_N).norm(), err_m = (strips.moment_Nm - exact.moment_Nm).norm();
    if (n > 4) {
      EXPECT_NEAR(std::log2(previous_f / err_f), 2.0, 0.05) << "force, n = " << n;
      EXPECT_NEAR(std::log2(previous_m / err_m), 2.0, 0.05) << "moment, n = " << n;
    }
    previous_f = err_f;
    previous_m = err_m;
  }
  EXPECT_LT(previous_f, 1e-5 * scale);  // n = 256
}

// With v_n vanishing inside the segment the strips still converge to it, if not as regularly.
TEST(LimbDrag, StripSumConvergesWhereTheNormalVelocityVanishes) {
  const LimbSegment s = segment();
  RigidState st = towed(Vec3::Zero());
  const Normals nr = normalsTo(st.R_WL * s.axis_L);
  st.omega_W = 2.0 * nr.n1;
  const Vec3 start_W = st.R_WL * s.start_L;
  // The point at 0.4 L along the segment at rest: v_n changes sign there.
  st.v_W = -st.omega_W.cross(start_W + 0.4 * s.length_m * nr.e);
  const Wrench exact = limbDrag(s, st, Vec3::Zero(), kRho);
  const double scale = kFactor(s) * 4.0 * std::pow(s.length_m, 3);
  const Wrench fine = oracle::limbDragStripSum(s, st, Vec3::Zero(), kRho, 4096);
  expectNear(fine.force_N, exact.force_N, 1e-6 * scale, "force");
  expectNear(fine.moment_Nm, exact.moment_Nm, 1e-6 * scale, "moment");
}

// Several segments at once (the theory's way) is the one-by-one arithmetic, bit for bit, whichever
// form each segment takes: the series, the closed form with v_n's least value before, inside or
// after the segment, v_n changing sign (a parallel to b), no turning, no flow.
TEST(LimbDrag, SegmentsAtOnceAreEachSegmentAloneBitForBit) {
  const Normals nr = normalsTo(Vec3(0.3, -0.5, 0.8).normalized());
  const double L = 0.12;
  const Vec3 u = 0.31 * nr.n1 - 0.07 * nr.n2;
  std::vector<Vec3> as, bs;
  std::vector<double> Ls;
  const auto add = [&](const Vec3& a, const Vec3& b, double length) {
    as.push_back(a);
    bs.push_back(b);
    Ls.push_back(length);
  };
  add(u, 0.1 * nr.n2, L);                                    // series: |b| L small against |c|
  add(u, (3.0 / L) * nr.n2 + (1.0 / L) * nr.n1, L);          // least |v_n| before the start (t1 >= 0)
  add(u, -(3.0 / L) * u.normalized(), L);                    // parallel, sign change inside the segment
  add(u, -(0.3 / L) * nr.n1, L);                             // least |v_n| after the end (t2 <= 0)
  add(u, -(12.0 / L) * nr.n1 + (2.0 / L) * nr.n2, 0.7 * L);  // least |v_n| inside
  add(u, Vec3::Zero(), L);                                   // no turning: the series' first term
  add(Vec3::Zero(), Vec3::Zero(), L);                        // no flow across
  add(0.02 * nr.n2, (2.0 / L) * nr.n1, 1.3 * L);
  ASSERT_EQ(as.size(), static_cast<std::size_t>(kCrossFlowSegmentsAtOnce));
  // Each form above is taken at least once.
  int series = 0;
  for (std::size_t i = 0; i < as.size(); ++i) series += detail::crossFlowTakesSeries(as[i], bs[i], Ls[i]) ? 1 : 0;
  EXPECT_EQ(series, 3);
  EXPECT_GE(detail::closedFormStart(as[1], bs[1], Ls[1]).t1, 0.0);
  EXPECT_LE(detail::closedFormStart(as[3], bs[3], Ls[3]).t2, 0.0);
  const detail::ClosedFormStart inside = detail::closedFormStart(as[4], bs[4], Ls[4]);
  EXPECT_LT(inside.t1, 0.0);
  EXPECT_GT(inside.t2, 0.0);
  for (int n = 1; n <= kCrossFlowSegmentsAtOnce; ++n) {
    std::vector<CrossFlowIntegrals> got(static_cast<std::size_t>(n));
    crossFlowIntegralsOfSegments(n, as.data(), bs.data(), Ls.data(), got.data());
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const CrossFlowIntegrals alone = crossFlowIntegrals(as[k], bs[k], Ls[k]);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(got[k].i0[c], alone.i0[c]) << "n = " << n << ", segment " << i;
        EXPECT_EQ(got[k].i1[c], alone.i1[c]) << "n = " << n << ", segment " << i;
      }
    }
  }
}
