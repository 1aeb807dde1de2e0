// Tests plugin/include/castor/hydro/link_loads.hpp: the feet's and limbs' loads assembled per link
// in the link's frame (one rotation in, the force laws on local velocities, one rotation out).
#include "castor/hydro/link_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace castor;
using namespace castor::hydro;

namespace {

constexpr double kRho = 998.2;

void expectNear(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << "got " << a.transpose() << ", expected " << b.transpose();
}

FootGeometry foot(int blade_elements) {
  FootGeometry g;
  g.centre_L = Vec3(0.012, -0.03, -0.07);
  g.axis_L = Vec3(0.1, 0.2, -1.0).normalized();
  g.normal_L = Vec3(1.0, -0.3, 0.1).normalized();
  g.length_m = 0.08;
  g.blade_elements = blade_elements;
  return g;
}

LimbSegment limb() {
  LimbSegment s;
  s.start_L = Vec3(0.01, -0.02, 0.005);
  s.axis_L = Vec3(0.2, -0.3, -0.9).normalized();
  s.length_m = 0.137;
  s.diameter_m = 0.023;
  s.drag_coefficient = 1.13;
  return s;
}

Mat3 rotation(double angle_rad, const Vec3& axis) { return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix(); }

RigidState state() {
  RigidState s;
  s.p_WLo = Vec3(0.4, -1.2, 0.3);
  s.R_WL = rotation(0.7, Vec3(0.3, 0.5, -0.2));
  s.v_W = Vec3(0.31, -0.12, 0.08);
  s.omega_W = Vec3(1.3, -2.1, 0.7);
  return s;
}

// Links 0..3; link 2 carries two feet and a limb segment, link 1 a limb, links 0 and 3 nothing.
LinkLoads robotLoads(int blade_elements) {
  CoefficientLaw law;  // flat plate
  std::vector<LinkLoads::Foot> feet{{2, foot(blade_elements), law}, {2, foot(1), law}};
  feet[1].geometry_L.centre_L = Vec3(-0.02, 0.01, -0.05);
  LimbSegment other = limb();
  other.start_L = Vec3(0.0, 0.0, -0.01);
  std::vector<LinkLoads::Limb> limbs{{1, limb()}, {2, other}};
  return LinkLoads(feet, limbs, kRho);
}

std::vector<RigidState> robotStates() {
  std::vector<RigidState> s(4, state());
  s[1].R_WL = rotation(-1.1, Vec3(0.9, 0.1, 0.4));
  s[1].p_WLo = Vec3(0.1, 0.2, -0.3);
  s[1].v_W = Vec3(-0.2, 0.05, 0.3);
  return s;
}

}  // namespace

// One element at the centre of a flat-plate foot, a link moving without turning: the closed
// form -rho A |v_rel| (n . v_rel) n (foot_force.hpp), at the foot centre.
TEST(LinkLoads, SingleElementHasTheFlatPlateClosedForm) {
  RigidState s = state();
  s.omega_W.setZero();
  const Vec3 v_c_W(0.05, 0.02, -0.01);
  const double area = 0.0041;
  const LinkLoads loads({{0, foot(1), CoefficientLaw{}}}, {}, kRho);
  std::vector<Wrench> w(1);
  std::vector<FootLoad> reports(1);
  loads.addWrenches_W([&](std::size_t) { return s; }, v_c_W, {area}, w, &reports);

  const Vec3 n_W = s.R_WL * foot(1).normal_L;
  const Vec3 v_rel = s.v_W - v_c_W;
  const Vec3 F = -kRho * area * v_rel.norm() * n_W.dot(v_rel) * n_W;
  const double scale = F.norm();
  expectNear(w[0].force_N, F, 1e-13 * scale);
  expectNear(w[0].moment_Nm, (s.R_WL * foot(1).centre_L).cross(F), 1e-13 * scale);
  expectNear(reports[0].drag_N + reports[0].lift_N, F, 1e-13 * scale);
  EXPECT_NEAR(reports[0].sin_alpha_centre, std::abs(n_W.dot(v_rel.normalized())), 1e-15);
}

// A limb segment's law in the link frame against the same law written in the world frame.
TEST(LinkLoads, LimbDragInTheLinkFrameMatchesTheWorldFrameLaw) {
  const RigidState s = state();
  const Vec3 v_c_W(0.05, 0.02, -0.01);
  const LimbSegment seg = limb();
  const Wrench got = limbDrag(seg, s, v_c_W, kRho);
  const Vec3 e_W = s.R_WL * seg.axis_L, start_W = s.R_WL * seg.start_L;
  const SegmentDrag d = segmentCrossFlowDrag(s.v_W - v_c_W + s.omega_W.cross(start_W), s.omega_W.cross(e_W), e_W, seg.length_m,
                                             0.5 * kRho * seg.drag_coefficient * seg.diameter_m);
  const double scale = d.force_N.norm();
  ASSERT_GT(scale, 0.0);
  expectNear(got.force_N, d.force_N, 1e-13 * scale);
  expectNear(got.moment_Nm, d.moment_start_Nm + start_W.cross(d.force_N), 1e-13 * scale);
}

// Turning the link and its velocities (and the current) together turns the wrench with them.
TEST(LinkLoads, RotatingTheLinkAndItsVelocityRotatesTheWrench) {
  for (int n : {1, 5}) {
    const LinkLoads loads = robotLoads(n);
    const std::vector<RigidState> states = robotStates();
    const Vec3 v_c_W(0.05, 0.02, -0.01);
    const Mat3 Q = rotation(2.3, Vec3(-0.4, 0.8, 0.3));
    std::vector<RigidState> turned = states;
    for (RigidState& s : turned) {
      s.p_WLo = Q * s.p_WLo;
      s.R_WL = Q * s.R_WL;
      s.v_W = Q * s.v_W;
      s.omega_W = Q * s.omega_W;
    }
    std::vector<Wrench> a(4), b(4);
    const std::vector<double> areas{0.0041, 0.003};
    loads.addWrenches_W([&](std::size_t i) { return states[i]; }, v_c_W, areas, a);
    loads.addWrenches_W([&](std::size_t i) { return turned[i]; }, Q * v_c_W, areas, b);
    for (std::size_t i : {1u, 2u}) {
      const double scale = a[i].force_N.norm();
      ASSERT_GT(scale, 0.0);
      expectNear(b[i].force_N, Q * a[i].force_N, 1e-13 * scale);
      expectNear(b[i].moment_Nm, Q * a[i].moment_Nm, 1e-13 * scale);
    }
  }
}

// The assembler's per-link sum is the sum of each foot's and limb's own load, and links without
// any are left as they were.
TEST(LinkLoads, AssemblesEveryFootAndLimbOntoItsLinkOnly) {
  const LinkLoads loads = robotLoads(3);
  const std::vector<RigidState> states = robotStates();
  const Vec3 v_c_W(0.05, 0.02, -0.01);
  const std::vector<double> areas{0.0041, 0.003};
  std::vector<Wrench> w(4);
  w[0].force_N = Vec3(1, 2, 3);   // must stay
  w[2].force_N = Vec3(-1, 0, 0);  // added to
  loads.addWrenches_W([&](std::size_t i) { return states[i]; }, v_c_W, areas, w);

  Wrench link2;
  link2.force_N = Vec3(-1, 0, 0);
  for (std::size_t k = 0; k < 2; ++k) {
    const LinkLoads::Foot& f = loads.feet()[k];
    link2 += footLoad(f.geometry_L, states[2], v_c_W, areas[k], kRho, f.law).wrench_W;
  }
  link2 += limbDrag(loads.limbs()[1].segment_L, states[2], v_c_W, kRho);
  const Wrench link1 = limbDrag(loads.limbs()[0].segment_L, states[1], v_c_W, kRho);
  expectNear(w[2].force_N, link2.force_N, 1e-14);
  expectNear(w[2].moment_Nm, link2.moment_Nm, 1e-14);
  expectNear(w[1].force_N, link1.force_N, 1e-14);
  expectNear(w[1].moment_Nm, link1.moment_Nm, 1e-14);
  EXPECT_EQ(w[0].force_N, Vec3(1, 2, 3));
  EXPECT_EQ(w[0].moment_Nm, Vec3::Zero());
  EXPECT_EQ(w[3].force_N, Vec3::Zero());
  EXPECT_EQ(loads.links(), (std::vector<int>{1, 2}));
}

// The plugin's path (geometry in the link's principal frame P, state of the centre of mass, moment
// about it) and the theory's (geometry in the URDF frame L, state of L's origin, moment moved to
// the centre of mass) give the same wrench for the same link motion.
TEST(LinkLoads, PrincipalFramePathAndLinkFramePathAgree) {
  // P in L: the centre of mass and the principal axes of some link.
  const Vec3 p_LoPo_L(0.004, -0.011, -0.052);
  const Mat3 R_LP = rotation(0.9, Vec3(0.2, -0.7, 0.4));
  const RigidState L = state();  // the link frame's origin
  RigidState P;                  // the same link's principal frame
  P.R_WL = L.R_WL * R_LP;
  P.p_WLo = L.p_WLo + L.R_WL * p_LoPo_L;
  P.omega_W = L.omega_W;
  P.v_W = L.v_W + L.omega_W.cross(L.R_WL * p_LoPo_L);

  const auto toP = [&](const Vec3& r_L) { return Vec3(R_LP.transpose() * (r_L - p_LoPo_L)); };
  FootGeometry foot_P = foot(4);
  foot_P.centre_L = toP(foot(4).centre_L);
  foot_P.axis_L = R_LP.transpose() * foot(4).axis_L;
  foot_P.normal_L = R_LP.transpose() * foot(4).normal_L;
  LimbSegment limb_P = limb();
  limb_P.start_L = toP(limb().start_L);
  limb_P.axis_L = R_LP.transpose() * limb().axis_L;

  const LinkLoads in_L({{0, foot(4), CoefficientLaw{}}}, {{0, limb()}}, kRho);
  const LinkLoads in_P({{0, foot_P, CoefficientLaw{}}}, {{0, limb_P}}, kRho);
  const Vec3 v_c_W(0.05, 0.02, -0.01);
  std::vector<Wrench> w_L(1), w_P(1);
  in_L.addWrenches_W([&](std::size_t) { return L; }, v_c_W, {0.0041}, w_L);
  in_P.addWrenches_W([&](std::size_t) { return P; }, v_c_W, {0.0041}, w_P);
  w_L[0].moment_Nm += (L.p_WLo - P.p_WLo).cross(w_L[0].force_N);  // as ExternalLoads moves it
  const double scale = w_P[0].force_N.norm();
  ASSERT_GT(scale, 0.0);
  expectNear(w_L[0].force_N, w_P[0].force_N, 1e-13 * scale);
  expectNear(w_L[0].moment_Nm, w_P[0].moment_Nm, 1e-13 * scale);
}

// The shared element layout: blade elements centred on the foot centre.
TEST(LinkLoads, ElementLayout) {
  const FootGeometry g = foot(4);
  Vec3 mean = Vec3::Zero();
  for (int i = 0; i < 4; ++i) mean += bladeElementCentre_L(g, i, 4) / 4.0;
  expectNear(mean, g.centre_L, 1e-16);
  EXPECT_EQ(bladeElementCentre_L(g, 0, 1), g.centre_L);  // exactly the centre
  expectNear(bladeElementCentre_L(g, 3, 4) - bladeElementCentre_L(g, 0, 4), 0.75 * g.length_m * g.axis_L, 1e-16);
  EXPECT_DOUBLE_EQ(crossFlowDragFactor(limb(), kRho), 0.5 * kRho * 1.13 * 0.023);
}
