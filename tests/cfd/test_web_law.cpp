// Tests plugin/src/cfd/web_law.cpp and history_comparison.cpp: castor's foot law on the gait's web
// motion (the whole added-mass law has zero mean over a cycle, its acceleration part alone does
// not; lift and drag are the plate law at the web's velocity through the stream), and the
// comparison metrics against closed forms.
#include "castor/cfd/web_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "castor/cfd/history_comparison.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/scene/scene_loader.hpp"

using namespace castor;
using namespace castor::cfd;

namespace {

scene::Scene load(const std::vector<std::string>& overrides = {}) {
  std::vector<scene::Override> o;
  for (const auto& s : overrides) o.push_back(scene::parseOverride(s));
  return scene::loadScene(CASTOR_SOURCE_DIR "/scenes/alternate.toml", o);
}

// The mean and the peak of the added-mass force over one cycle after the ramp (midpoint rule).
std::pair<Vec3, double> cycleMean(const scene::Scene& sc, double inflow) {
  const double T = 1.0 / sc.gait.frequency_hz;
  const int n = 4000;
  Vec3 mean = Vec3::Zero();
  double peak = 0.0;
  for (int k = 0; k < n; ++k) {
    const WebPose w = webPoseAt(sc, 1, 3.0 * T + (k + 0.5) * T / n);
    const WebLawLoad l = castorWebLoad(sc, 1, w, inflow);
    mean += l.added_mass_B_N / n;
    peak = std::max(peak, l.added_mass_B_N.norm());
  }
  return {mean, peak};
}

}  // namespace

// F = -dP/dt of a periodic P: zero mean over a cycle, in still water and in a stream alike. The
// acceleration part alone leaves a mean as large as a tenth of its peak (docs/physics.md §4.6).
TEST(WebLaw, TheWholeAddedMassLawHasZeroMeanOverACycleAndItsAccelerationPartDoesNot) {
  const scene::Scene whole = load();
  for (double u : {0.0, 0.11}) {
    const auto [mean, peak] = cycleMean(whole, u);
    EXPECT_GT(peak, 0.5);
    EXPECT_LT(mean.norm(), 1e-5 * peak) << u;
  }
  const scene::Scene half = load({"hydro.foot_added_mass_law=\"acceleration_only\""});
  const auto [mean, peak] = cycleMean(half, 0.11);
  EXPECT_GT(mean.norm(), 0.02 * peak);
}

// With one blade element the lift and drag are the plate law at the web centre's velocity through
// the stream, v - (-U x); its moment about the hip is that force's at the web centre.
TEST(WebLaw, LiftAndDragAreThePlateLawAtTheWebsVelocityThroughTheStream) {
  const scene::Scene sc = load({"hydro.foot_added_mass=false"});
  ASSERT_EQ(sc.feet[0].geometry.blade_elements, 1);
  for (double t : {2.1, 2.45, 2.8}) {
    const WebPose w = webPoseAt(sc, 0, t);
    const WebLawLoad l = castorWebLoad(sc, 0, w, 0.11);
    const hydro::PlateForce p =
        hydro::plateForce(w.v_BFo_mps + Vec3(0.11, 0, 0), w.R_BF.col(0), w.area_m2, sc.density_kgm3, sc.feet[0].coefficients);
    const Vec3 F = p.drag_N + p.lift_N;
    EXPECT_LT((l.force_B_N - F).norm(), 1e-12 * (1.0 + F.norm())) << t;
    EXPECT_LT((l.moment_hip_B_Nm - (w.p_BFo_m - w.p_BHo_m).cross(F)).norm(), 1e-12) << t;
    EXPECT_EQ(l.added_mass_B_N, Vec3::Zero());
  }
}

// cfd = c + a sin(wt), law = c' + b sin(wt + phi) over whole cycles: RMS of the difference
// sqrt((c' - c)^2 + (a^2 + b^2 - 2ab cos phi) / 2), the CFD's range 2a.
TEST(HistoryComparison, MetricsMatchTheirClosedFormsForShiftedSines) {
  const double c = 0.3, a = 1.7, c2 = 0.36, b = 1.5, phi = 0.4;
  std::vector<double> cfd, law;
  const int n = 3000;  // three cycles of 1000
  for (int k = 0; k < n; ++k) {
    const double wt = 2.0 * M_PI * k / 1000.0;
    cfd.push_back(c + a * std::sin(wt));
    law.push_back(c2 + b * std::sin(wt + phi));
  }
  const ComponentComparison m = compareComponent(cfd, law);
  EXPECT_NEAR(m.mean_cfd, c, 1e-12);
  EXPECT_NEAR(m.mean_error, (c2 - c) / c, 1e-10);
  EXPECT_NEAR(m.nrmse, std::sqrt((c2 - c) * (c2 - c) + (a * a + b * b - 2 * a * b * std::cos(phi)) / 2.0) / (2 * a), 1e-6);
  EXPECT_NEAR(m.peak_cfd, c + a, 1e-5);
  EXPECT_NEAR(m.peak_error, (c2 + b) / (c + a) - 1.0, 1e-5);
  EXPECT_THROW(compareComponent(cfd, {1.0}), std::invalid_argument);
  EXPECT_THROW(compareComponent(std::vector<double>(5, 1.0), std::vector<double>(5, 2.0)), std::invalid_argument);
}
