// Tests plugin/src/reference/web_counter_inertia.cpp: the counter-inertia that keeps the webs' lagged
// added mass stable covers the webs' rotational added inertia over the whole steady cycle, is an
// inertia a rigid body can have, and is zero without webs.
#include "castor/reference/web_counter_inertia.hpp"

#include <gtest/gtest.h>

#include "castor/hydro/foot_added_mass.hpp"
#include "castor/robot/kinematics.hpp"
#include "castor/scene/scene_loader.hpp"

using namespace castor;

namespace {

const std::string kScenes = std::string(CASTOR_SOURCE_DIR) + "/scenes/";

std::vector<reference::WebSpec> websOf(const scene::Scene& sc) {
  std::vector<reference::WebSpec> w;
  for (const scene::FootSpec& f : sc.feet)
    w.push_back({f.link, f.geometry, f.coefficients, {f.leg, f.area_contracted_m2, f.area_extended_m2}});
  return w;
}

}  // namespace

TEST(WebCounterInertia, CoversTheWebsInertiaAtEveryInstantOfTheCycleAndIsARigidBodysInertia) {
  for (const char* name : {"alternate.toml", "synchronous.toml"}) {
    const scene::Scene sc = scene::loadScene(kScenes + name);
    const gait::Gait gait = sc.makeGait();
    const Vec3 C = reference::webCounterInertia_L(sc.robot, gait, websOf(sc), sc.density_kgm3);
    // At instants the sampling did not see (an irrational fraction of the period apart), the
    // webs' inertia about the body's centre of mass, summed by this test from the poses, stays
    // within C on the diagonal (to the sampling's resolution: 200 samples a cycle).
    const double T = 1.0 / sc.gait.frequency_hz, t0 = (sc.gait.ramp_cycles + 3.0) * T;
    double largest = 0.0;
    for (int k = 0; k < 97; ++k) {
      const double t = t0 + T * std::fmod(k * 0.6180339887, 1.0);
      Eigen::VectorXd q(static_cast<Eigen::Index>(sc.robot.numJoints()));
      for (Eigen::Index j = 0; j < q.size(); ++j) q[j] = gait.joint(static_cast<std::size_t>(j), t).q_rad;
      const std::vector<robot::Pose> T_root = robot::linkPoses(sc.robot, robot::Pose::Identity(), q);
      Mat3 I = Mat3::Zero();
      for (const scene::FootSpec& f : sc.feet) {
        const robot::Pose& P = T_root[static_cast<std::size_t>(f.link)];
        const double area = gait::webArea(f.area_contracted_m2, f.area_extended_m2, gait.webExtension(f.leg, t));
        I += hydro::plateAddedInertiaAbout(hydro::plateAddedMass_kg(sc.density_kgm3, area),
                                           P * f.geometry.centre_L - sc.robot.links[0].inertial.com_L,
                                           P.linear() * f.geometry.normal_L);
      }
      for (int i = 0; i < 3; ++i) EXPECT_LE(I(i, i), C[i] * 1.01) << name << " axis " << i << " t " << t;
      largest = std::max(largest, I.diagonal().maxCoeff());
    }
    // Large enough to matter: the webs' inertia is more than the realizable hull's I_xx (0.0049).
    EXPECT_GT(largest, 0.0049) << name;
    // A rigid body's principal inertias: each at most the sum of the other two.
    for (int i = 0; i < 3; ++i) EXPECT_LE(C[i], C[(i + 1) % 3] + C[(i + 2) % 3] + 1e-15) << name;
  }
}

TEST(WebCounterInertia, ZeroWithoutWebsOrWithTheirAddedMassOff) {
  const scene::Scene sc = scene::loadScene(kScenes + "alternate.toml", {{"hydro.foot_added_mass", "false"}});
  EXPECT_TRUE(reference::webCounterInertia_L(sc.robot, sc.makeGait(), {}, sc.density_kgm3).isZero(0.0));
}
