// Tests plugin/include/castor/hydro/web_added_mass.hpp: the webs' whole added-mass law, against
// the time derivative of the fluid momentum it comes from, the energy it exchanges, its zero mean
// over a cycle and the sense of its moment.
#include "castor/hydro/web_added_mass.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "castor/hydro/foot_added_mass.hpp"

using namespace castor;
using namespace castor::hydro;

namespace {

// A web in general motion, periodic with period 1 / f: its normal turns about a fixed tilted axis
// and nods, its added mass breathes, its centre moves on a Lissajous curve; all smooth in t.
struct Motion {
  double f = 1.3;  // Hz
  double w() const { return 2.0 * M_PI * f; }
  double mass(double t) const { return 0.12 + 0.05 * std::sin(w() * t + 0.4); }
  double massRate(double t) const { return 0.05 * w() * std::cos(w() * t + 0.4); }
  // n(t) = R(t) n0, R a rotation by angle theta(t) about a fixed axis e.
  Vec3 e() const { return Vec3(0.2, 0.9, -0.3).normalized(); }
  double theta(double t) const { return 0.7 * std::sin(w() * t) + 0.2; }
  double thetaRate(double t) const { return 0.7 * w() * std::cos(w() * t); }
  Vec3 n(double t) const { return Eigen::AngleAxisd(theta(t), e()) * Vec3(0.6, 0.0, 0.8); }
  Vec3 omega(double t) const { return thetaRate(t) * e(); }
  Vec3 v(double t) const {
    return Vec3(0.3 + 0.4 * std::cos(w() * t), 0.2 * std::sin(2.0 * w() * t), -0.35 * std::sin(w() * t + 1.0));
  }
  Vec3 a(double t) const {
    return Vec3(-0.4 * w() * std::sin(w() * t), 0.4 * w() * std::cos(2.0 * w() * t), -0.35 * w() * std::cos(w() * t + 1.0));
  }
  WebMotion at(double t) const {
    WebMotion m;
    m.added_mass_kg = mass(t);
    m.added_mass_rate_kgps = massRate(t);
    m.n = n(t);
    m.omega_radps = omega(t);
    m.v_rel_mps = v(t);
    m.a_rel_mps2 = a(t);
    return m;
  }
  Vec3 momentum(double t) const { return mass(t) * n(t) * n(t).dot(v(t)); }
};

}  // namespace

TEST(WebAddedMass, ForceIsMinusTheRateOfTheFluidMomentum) {
  const Motion mo;
  const double h = 1e-5;
  for (double t : {0.0, 0.137, 0.41, 0.66, 0.93}) {
    const Vec3 dP = (mo.momentum(t + h) - mo.momentum(t - h)) / (2.0 * h);
    const WebAddedMassLoad load = webAddedMassLoad(mo.at(t));
    EXPECT_LT((load.force_N() + dP).norm(), 1e-8 * std::max(1.0, dP.norm())) << "t = " << t;
    // The parts are what their names say.
    EXPECT_LT((load.inertial_N + mo.mass(t) * mo.n(t) * mo.n(t).dot(mo.a(t))).norm(), 1e-15);
    EXPECT_LT((load.rate_N + mo.massRate(t) * mo.n(t).dot(mo.v(t)) * mo.n(t)).norm(), 1e-15);
    EXPECT_EQ(load.velocityForce_N(), webAddedMassVelocityLoad(mo.at(t)).velocityForce_N());
    EXPECT_EQ(webAddedMassVelocityLoad(mo.at(t)).inertial_N, Vec3::Zero());
  }
}

TEST(WebAddedMass, ExchangesTheFluidsKineticEnergyAndLosesWhatAnOpeningWebEntrains) {
  // F . v_r + M . omega = -dT/dt - m_a' (n . v_r)^2 / 2, T = m_a (n . v_r)^2 / 2.
  const Motion mo;
  const auto T = [&mo](double t) { return 0.5 * mo.mass(t) * std::pow(mo.n(t).dot(mo.v(t)), 2); };
  const double h = 1e-5;
  for (double t : {0.05, 0.3, 0.52, 0.71}) {
    const WebAddedMassLoad load = webAddedMassLoad(mo.at(t));
    const double power = load.force_N().dot(mo.v(t)) + load.moment_Nm.dot(mo.omega(t));
    const double dT = (T(t + h) - T(t - h)) / (2.0 * h);
    const double loss = 0.5 * mo.massRate(t) * std::pow(mo.n(t).dot(mo.v(t)), 2);
    EXPECT_NEAR(power, -dT - loss, 1e-8 * std::max(1.0, std::abs(dT))) << "t = " << t;
  }
}

TEST(WebAddedMass, HasZeroMeanOverACycleWhileItsAccelerationPartAloneDoesNot) {
  const Motion mo;
  const int n = 4000;
  Vec3 whole = Vec3::Zero(), inertial = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) / (n * mo.f);  // midpoint rule: exact for a trigonometric polynomial
    const WebAddedMassLoad load = webAddedMassLoad(mo.at(t));
    whole += load.force_N() / n;
    inertial += load.inertial_N / n;
  }
  EXPECT_LT(whole.norm(), 1e-12);
  EXPECT_GT(inertial.norm(), 1e-3);  // the half law pushes on average
}

TEST(WebAddedMass, MomentTurnsThePlateBroadsideToTheFlow) {
  // Constant added mass, steady relative flow at incidence: the moment -m (n.v)(v x n) turns n
  // towards v (Munk's moment on a plate), and vanishes broadside and edgewise.
  const Vec3 v(0.8, 0.0, 0.0);
  for (double theta : {0.2, 0.7, 1.2, -0.5}) {
    WebMotion m;
    m.added_mass_kg = 0.16;
    m.n = Vec3(std::cos(theta), 0.0, std::sin(theta));
    m.v_rel_mps = v;
    const Vec3 M = webAddedMassVelocityLoad(m).moment_Nm;
    EXPECT_NEAR(M.y(), 0.16 * 0.64 * std::sin(theta) * std::cos(theta), 1e-15);
    // A small turn about M's direction reduces the angle between n and v.
    const Vec3 n_turned = Eigen::AngleAxisd(1e-3, M.normalized()) * m.n;
    EXPECT_GT(std::abs(n_turned.dot(v.normalized())), std::abs(m.n.dot(v.normalized())));
  }
  WebMotion broadside;
  broadside.added_mass_kg = 0.16;
  broadside.n = Vec3::UnitX();
  broadside.v_rel_mps = v;
  EXPECT_LT(webAddedMassVelocityLoad(broadside).moment_Nm.norm(), 1e-15);
}

TEST(WebAddedMass, OpeningWebAtConstantNormalSpeedIsBrakedByTheEntrainedMass) {
  // Area growing at a constant rate, centre moving along the normal at constant speed, no turning:
  // F = -m_a' v (the entrained water is brought up to the web's speed), m_a' = (3/2) m_a A'/A.
  const double rho = 1000.0, A = 0.0031, A_dot = 0.021, V = 0.43;
  WebMotion m;
  m.added_mass_kg = plateAddedMass_kg(rho, A);
  m.added_mass_rate_kgps = plateAddedMassRate_kgps(rho, A, A_dot);
  m.n = Vec3(0.0, 0.6, -0.8);
  m.v_rel_mps = V * m.n;
  EXPECT_NEAR(m.added_mass_rate_kgps, 1.5 * m.added_mass_kg * A_dot / A, 1e-15);
  const Vec3 F = webAddedMassLoad(m).force_N();
  EXPECT_LT((F + m.added_mass_rate_kgps * V * m.n).norm(), 1e-15);
}

TEST(FootAddedMass, RateIsTheDerivativeOfTheMass) {
  const double rho = 998.2, h = 1e-7;
  for (double A : {0.0016, 0.0031, 0.0048}) {
    const double A_dot = -0.037;  // m^2/s, closing
    const double fd = (plateAddedMass_kg(rho, A + A_dot * h) - plateAddedMass_kg(rho, A - A_dot * h)) / (2.0 * h);
    EXPECT_NEAR(plateAddedMassRate_kgps(rho, A, A_dot), fd, 1e-7 * std::abs(fd));
  }
  EXPECT_EQ(plateAddedMassRate_kgps(rho, 0.0, 0.01), 0.0);
}
