// Tests plugin/src/cfd/web_fit.cpp: the basis of castor's foot law sums back to the law the scene
// applies; a law made through the scene's own table and added-mass paths is recovered from its
// histories exactly, and the recovered law reproduces a motion it was not fitted to; bad input is
// refused.
#include "castor/cfd/web_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "castor/cfd/web_law.hpp"
#include "castor/scene/scene_loader.hpp"

using namespace castor;
using namespace castor::cfd;

namespace {

// The web study's alternate gait: the shipped scene with the steady plate's foot law, a smooth table
// (the shipped feet's fitted one has a kink every 15 deg, which a 1-degree hat basis meets only to 1e-3).
scene::Scene alternate() { return scene::loadScene(CASTOR_SOURCE_DIR "/data/cfd/studies/web_motions/alternate.toml"); }

const std::vector<double> kNodes = {15.0, 30.0, 45.0, 60.0, 75.0, 90.0};

// A "CFD" history made by the scene's own paths: the foot's table law (feet forces only) plus
// c_a times the whole added-mass law (added mass only), over one cycle of the left web.
WebHistory synthetic(const scene::Scene& sc, const WebFit& truth, double inflow, double t0, int n) {
  scene::Scene lift = sc, added = sc;
  lift.feet[0].coefficients.model = hydro::CoefficientModel::table;
  lift.feet[0].coefficients.table = fittedTable(truth, 0.25);
  lift.foot_added_mass = false;
  added.feet_forces = false;
  added.foot_added_mass = true;
  added.foot_added_mass_whole_law = true;
  WebHistory h;
  h.id = "synthetic-u" + std::to_string(inflow);
  h.scene = &sc;
  h.foot = 0;
  h.inflow_mps = inflow;
  const double T = 1.0 / sc.gait.frequency_hz;
  for (int i = 0; i < n; ++i) {
    const WebPose p = webPoseAt(sc, 0, t0 + (i + 0.5) * T / n);
    const WebLawLoad a = castorWebLoad(lift, 0, p, inflow, WebArea::extended);
    const WebLawLoad b = castorWebLoad(added, 0, p, inflow, WebArea::extended);
    const Vec3 f = a.force_B_N + truth.added_mass_factor * b.force_B_N;
    const double my = a.moment_hip_B_Nm.y() + truth.added_mass_factor * b.moment_hip_B_Nm.y();
    h.poses.push_back(p);
    h.cfd.push_back({f.x(), f.y(), f.z(), my});
  }
  return h;
}

WebFit truthLaw() {
  WebFit t;
  t.node_alpha_deg = kNodes;
  t.cn = {0.42, 0.81, 1.12, 1.31, 1.44, 1.52};
  t.tangential = 0.23;
  t.added_mass_factor = 1.37;
  return t;
}

}  // namespace

// With a node every degree, C_N at the nodes the shipped table's and c_a = 1, the basis sums to
// castorWebLoad on the extended web (the table's rows are 1 deg apart, the hats' 0.25 deg).
TEST(WebFit, TheBasisSumsToTheLawTheSceneApplies) {
  const scene::Scene sc = alternate();
  std::vector<double> nodes;
  for (int k = 1; k <= 90; ++k) nodes.push_back(k);
  WebFit shipped;
  shipped.node_alpha_deg = nodes;
  for (double a : nodes) {
    const hydro::FootCoefficients c = hydro::evaluate(sc.feet[0].coefficients, a * M_PI / 180.0);
    shipped.cn.push_back(std::hypot(c.drag, c.lift));
  }
  shipped.added_mass_factor = 1.0;
  WebHistory h;
  h.scene = &sc;
  h.inflow_mps = 0.11;
  double peak = 0.0;
  std::vector<WebLawLoad> law;
  for (int i = 0; i < 40; ++i) {
    h.poses.push_back(webPoseAt(sc, 0, 3.0 + 0.025 * i + 0.0113));
    law.push_back(castorWebLoad(sc, 0, h.poses.back(), 0.11, WebArea::extended));
    peak = std::max(peak, law.back().force_B_N.norm());
  }
  ASSERT_GT(peak, 0.1);
  const auto fitted = fittedLoads(shipped, h);
  for (std::size_t i = 0; i < law.size(); ++i) {
    EXPECT_NEAR(fitted[i][0], law[i].force_B_N.x(), 1e-4 * peak);
    EXPECT_NEAR(fitted[i][1], law[i].force_B_N.y(), 1e-4 * peak);
    EXPECT_NEAR(fitted[i][2], law[i].force_B_N.z(), 1e-4 * peak);
    EXPECT_NEAR(fitted[i][3], law[i].moment_hip_B_Nm.y(), 1e-4 * peak * 0.1);
  }
}

// A law built through the scene's table and added-mass paths comes back from its histories to
// rounding (the system is linear in C_N at the nodes and c_a), and it reproduces another stream
// speed it never saw.
TEST(WebFit, RecoversALawFromItsHistoriesAndPredictsAnotherSpeed) {
  const scene::Scene sc = alternate();
  const WebFit truth = truthLaw();
  const std::vector<WebHistory> fit_on = {synthetic(sc, truth, 0.11, 3.0, 200)};
  const WebFit fit = fitWebLaw(fit_on, kNodes);
  ASSERT_EQ(fit.cn.size(), kNodes.size());
  for (std::size_t k = 0; k < kNodes.size(); ++k) EXPECT_NEAR(fit.cn[k], truth.cn[k], 1e-8) << kNodes[k];
  EXPECT_NEAR(fit.tangential, truth.tangential, 1e-8);
  EXPECT_NEAR(fit.added_mass_factor, truth.added_mass_factor, 1e-8);
  EXPECT_LT(fit.rms_residual, 1e-9);
  EXPECT_EQ(fit.equations, 601u);  // three components of 200 samples and the cycle-mean thrust
  double weight = 0.0;
  for (double w : fit.node_weight) weight += w;
  EXPECT_NEAR(weight, 1.0, 1e-12);
  const WebHistory held = synthetic(sc, truth, 0.04, 5.0, 50);
  const auto predicted = fittedLoads(fit, held);
  for (std::size_t i = 0; i < held.cfd.size(); ++i)
    for (int q = 0; q < 4; ++q) EXPECT_NEAR(predicted[i][q], held.cfd[i][q], 1e-8);
}

// Without the tangential term the fit is the scene's form: C_T stays 0 and a law of that form comes
// back exactly.
TEST(WebFit, TheNormalForceLawAloneHoldsTheTangentialTermAtZero) {
  const scene::Scene sc = alternate();
  WebFit truth = truthLaw();
  truth.tangential = 0.0;
  const WebFit fit = fitWebLaw({synthetic(sc, truth, 0.11, 3.0, 200)}, kNodes, nullptr, false);
  EXPECT_EQ(fit.tangential, 0.0);
  EXPECT_EQ(fit.tangential_stderr, 0.0);
  for (std::size_t k = 0; k < kNodes.size(); ++k) EXPECT_NEAR(fit.cn[k], truth.cn[k], 1e-8) << kNodes[k];
  EXPECT_NEAR(fit.added_mass_factor, truth.added_mass_factor, 1e-8);
  // On a law that has one, leaving it out leaves a residual.
  const WebFit without = fitWebLaw({synthetic(sc, truthLaw(), 0.11, 3.0, 200)}, kNodes, nullptr, false);
  EXPECT_GT(without.rms_residual, 1e-4);
}

// Noise on the histories: the estimates stay within a few standard errors of the truth, and the
// standard errors grow with the noise.
TEST(WebFit, StandardErrorsMeasureTheScatter) {
  const scene::Scene sc = alternate();
  const WebFit truth = truthLaw();
  WebHistory h = synthetic(sc, truth, 0.11, 3.0, 200);
  double range = 0.0;
  for (const auto& c : h.cfd) range = std::max(range, std::abs(c[0]));
  unsigned state = 12345u;
  auto noise = [&state] {  // uniform in [-1, 1], a fixed sequence
    state = state * 1664525u + 1013904223u;
    return (state >> 8) * (2.0 / 16777216.0) - 1.0;
  };
  for (auto& c : h.cfd)
    for (double& x : c) x += 0.02 * range * noise();
  const WebFit fit = fitWebLaw({h}, kNodes);
  for (std::size_t k = 0; k < kNodes.size(); ++k) {
    EXPECT_GT(fit.cn_stderr[k], 0.0);
    EXPECT_LT(std::abs(fit.cn[k] - truth.cn[k]), 5.0 * fit.cn_stderr[k] + 1e-9) << kNodes[k];
  }
  EXPECT_LT(std::abs(fit.added_mass_factor - truth.added_mass_factor), 5.0 * fit.added_mass_factor_stderr);
  EXPECT_GT(fit.tangential_stderr, 0.0);
  EXPECT_LT(std::abs(fit.tangential - truth.tangential), 5.0 * fit.tangential_stderr);
  EXPECT_GT(fit.rms_residual, 1e-4);
}

// The prior holds the nodes the motion barely reaches (below 45 deg the left web's stroke carries
// well under 1 % of the fit's weight) near the prior's values, and moves the determined ones little.
TEST(WebFit, APriorHoldsTheUndeterminedNodes) {
  const scene::Scene sc = alternate();
  const WebFit truth = truthLaw();
  const WebFit bare = fitWebLaw({synthetic(sc, truth, 0.11, 3.0, 200)}, kNodes);
  WebFitPrior prior;
  prior.cn = {2.0, 2.0, 2.0, 2.0, 2.0, 2.0};
  prior.tangential = 0.0;
  prior.added_mass_factor = 1.0;
  const WebFit held = fitWebLaw({synthetic(sc, truth, 0.11, 3.0, 200)}, kNodes, &prior);
  for (std::size_t k = 0; k < kNodes.size(); ++k) {
    const double share = bare.node_weight[k];
    if (share < 1e-4) EXPECT_NEAR(held.cn[k], prior.cn[k], 0.05 * prior.cn[k]) << kNodes[k];
    if (share > 0.1) EXPECT_NEAR(held.cn[k], truth.cn[k], 0.05 * truth.cn[k]) << kNodes[k];
  }
  EXPECT_NEAR(held.added_mass_factor, truth.added_mass_factor, 0.05 * truth.added_mass_factor);
  EXPECT_NEAR(held.tangential, truth.tangential, 0.1 * truth.tangential);
  // The prior's pull is seen in the residual, which the bare fit has none of.
  EXPECT_GT(held.rms_residual, bare.rms_residual);
  prior.cn.pop_back();
  EXPECT_THROW(fitWebLaw({synthetic(sc, truth, 0.11, 3.0, 20)}, kNodes, &prior), std::invalid_argument);
}

// With the web's schedule, the fitted law's thrust is the scene's law's when the fit is the scene's
// own law (the table at its nodes every degree, c_a = 1): the same schedule, area rate and all.
TEST(WebFit, TheThrustWithTheScheduleIsTheScenesWhenTheFitIsTheScenesLaw) {
  const scene::Scene sc = alternate();
  WebFit own;
  for (int k = 1; k <= 90; ++k) {
    own.node_alpha_deg.push_back(k);
    const hydro::FootCoefficients c = hydro::evaluate(sc.feet[0].coefficients, k * M_PI / 180.0);
    own.cn.push_back(std::hypot(c.drag, c.lift));
  }
  own.added_mass_factor = 1.0;
  WebHistory h;
  h.id = "own";
  h.scene = &sc;
  h.inflow_mps = 0.11;
  double scene_thrust = 0.0, extended_thrust = 0.0;
  for (int i = 0; i < 200; ++i) {
    h.poses.push_back(webPoseAt(sc, 0, 3.0 + (i + 0.5) / 200.0));
    scene_thrust += castorWebLoad(sc, 0, h.poses.back(), 0.11).force_B_N.x() / 200.0;
    extended_thrust += castorWebLoad(sc, 0, h.poses.back(), 0.11, WebArea::extended).force_B_N.x() / 200.0;
  }
  // The schedule matters (so the test can tell them apart), and the two agree.
  ASSERT_GT(std::abs(scene_thrust - extended_thrust), 0.1);
  EXPECT_NEAR(fittedThrustWithSchedule(own, h), scene_thrust, 1e-4 * std::abs(scene_thrust - extended_thrust));
}

// The table: C_N sin + C_T cos^3 and C_N cos - C_T cos^2 sin; with C_T = 0 the resultant is C_N,
// normal to the plate; C_T alone is a force along the plate (edgewise at 0 deg: pure drag C_T).
TEST(WebFit, TheTableIsTheNormalAndTangentialForcesShape) {
  WebFit t = truthLaw();
  t.tangential = 0.0;
  const hydro::CoefficientTable table = fittedTable(t, 1.0);
  ASSERT_EQ(table.alpha_rad.size(), 91u);
  EXPECT_EQ(table.drag[0], 0.0);
  EXPECT_EQ(table.lift[0], 0.0);
  for (std::size_t k = 0; k < kNodes.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(kNodes[k]);
    EXPECT_NEAR(std::hypot(table.drag[i], table.lift[i]), t.cn[k], 1e-12);
    EXPECT_NEAR(table.drag[i] / table.lift[i], std::tan(kNodes[k] * M_PI / 180.0),
                1e-9 * (1.0 + std::tan(kNodes[k] * M_PI / 180.0)));
  }
  EXPECT_NEAR(fittedNormalCoefficient(t, 7.5), 0.21, 1e-12);
  EXPECT_NEAR(fittedNormalCoefficient(t, 37.5), 0.965, 1e-12);
  WebFit along;
  along.node_alpha_deg = {90.0};
  along.cn = {0.0};
  along.tangential = 0.31;
  const hydro::CoefficientTable a = fittedTable(along, 1.0);
  EXPECT_NEAR(a.drag[0], 0.31, 1e-12);
  EXPECT_NEAR(a.lift[0], 0.0, 1e-12);
  for (std::size_t i = 10; i < 90; i += 20) {
    // The force (drag along -e_v, lift along l = -n + sin e_v scaled to 1 by cos) in the plate's
    // axes: along the normal, -C_D sin + C_L cos ... is zero; along the plate, C_T cos^2.
    const double al = a.alpha_rad[i], sa = std::sin(al), ca = std::cos(al);
    EXPECT_NEAR(a.drag[i] * sa + a.lift[i] * ca, 0.0, 1e-12);
    EXPECT_NEAR(a.drag[i] * ca - a.lift[i] * sa, 0.31 * ca * ca, 1e-12);
  }
}

TEST(WebFit, RefusesBadInput) {
  const scene::Scene sc = alternate();
  WebHistory h = synthetic(sc, truthLaw(), 0.11, 3.0, 20);
  EXPECT_THROW(fitWebLaw({h}, {}), std::invalid_argument);
  EXPECT_THROW(fitWebLaw({h}, {30.0, 15.0}), std::invalid_argument);
  EXPECT_THROW(fitWebLaw({h}, {45.0, 95.0}), std::invalid_argument);
  EXPECT_THROW(fitWebLaw({}, kNodes), std::invalid_argument);
  WebHistory short_h = h;
  short_h.cfd.pop_back();
  EXPECT_THROW(fitWebLaw({short_h}, kNodes), std::invalid_argument);
}

// The shipped table (data/foot_coefficients/web_cfd.csv, written by castor cfd
// data/cfd/studies/web.toml) is the law its report fitted: a scene takes it, and its C_N at every
// node is the report's (cfd.json, the law it says it wrote).
TEST(WebFit, TheShippedTableIsTheReportsLawAndAScenesTable) {
  std::ifstream in(CASTOR_SOURCE_DIR "/data/cfd/results/web/cfd.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json report = nlohmann::json::parse(in);
  const nlohmann::json& fit = report["web_fit"];
  const std::string written = fit["table_law"].get<std::string>();
  const nlohmann::json* law = nullptr;
  for (const auto& l : fit["laws"])
    if (l["law"] == written) law = &l;
  ASSERT_NE(law, nullptr);
  const scene::Scene sc = scene::loadScene(
      CASTOR_SOURCE_DIR "/scenes/alternate.toml",
      {scene::parseOverride("feet.left_foot.coefficients={model=\"table\",file=\"../data/foot_coefficients/web_cfd.csv\"}")});
  const double ct = (*law)["tangential"].get<double>();
  for (const auto& node : (*law)["nodes"]) {
    const double a = node["alpha_deg"].get<double>() * M_PI / 180.0;
    const hydro::FootCoefficients c = hydro::evaluate(sc.feet[0].coefficients, a);
    const double cn = node["cn"].get<double>();
    EXPECT_NEAR(c.drag, cn * std::sin(a) + ct * std::pow(std::cos(a), 3), 1e-7) << node["alpha_deg"];
    EXPECT_NEAR(c.lift, cn * std::cos(a) - ct * std::pow(std::cos(a), 2) * std::sin(a), 1e-7) << node["alpha_deg"];
  }
}
