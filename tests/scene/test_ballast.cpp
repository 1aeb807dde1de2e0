// Tests plugin/src/scene/ballast.cpp: a weight moves the body's mass, centre and inertia by the
// parallel-axis theorem, a float only its buoyancy, and [ballast] in a scene reaches both.
#include "castor/scene/ballast.hpp"

#include <gtest/gtest.h>

#include "castor/core/errors.hpp"
#include "castor/scene/scene_loader.hpp"

using namespace castor;

namespace {

const std::string kScenes = std::string(CASTOR_SOURCE_DIR) + "/scenes/";

std::string loadError(const std::vector<scene::Override>& o) {
  try {
    scene::loadScene(kScenes + "beaver.toml", o);  // beaver.toml has no [ballast] of its own
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Ballast, APointMassAddsByTheParallelAxisTheorem) {
  robot::Inertial body;
  body.mass_kg = 2.0;
  body.com_L = Vec3(0.01, 0.0, -0.005);
  body.inertia_com_L << 0.01, 0.0, 0.001, 0.0, 0.02, 0.0, 0.001, 0.0, 0.03;
  const double m = 0.5;
  const Vec3 p(0.1, 0.02, -0.03);
  const robot::Inertial out = scene::addPointMass(body, m, p);
  EXPECT_DOUBLE_EQ(out.mass_kg, 2.5);
  EXPECT_TRUE(out.com_L.isApprox((2.0 * body.com_L + m * p) / 2.5, 1e-14));
  // Independently: both parts' inertia about the link origin, then moved to the new centre.
  auto J = [](double mass, const Vec3& r) -> Mat3 { return mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose()); };
  const Mat3 I_origin = body.inertia_com_L + J(body.mass_kg, body.com_L) + J(m, p);
  const Mat3 expected = I_origin - J(out.mass_kg, out.com_L);
  EXPECT_LT((out.inertia_com_L - expected).norm(), 1e-15);
  // Angular momentum of a spin about the new centre: the same from the sum of the parts.
  const Vec3 w(0.3, -1.1, 0.7);
  const Vec3 r_b = body.com_L - out.com_L, r_p = p - out.com_L;
  const Vec3 L_parts = body.inertia_com_L * w + body.mass_kg * r_b.cross(w.cross(r_b)) + m * r_p.cross(w.cross(r_p));
  EXPECT_LT((out.inertia_com_L * w - L_parts).norm(), 1e-15);
  // Zero mass: unchanged.
  EXPECT_EQ(scene::addPointMass(body, 0.0, p).inertia_com_L, body.inertia_com_L);
}

TEST(Ballast, AVolumeMovesTheCentreOfBuoyancyByVolumeWeight) {
  scene::LinkBuoyancy b;
  b.volume_m3 = 0.003;
  b.centre_L = Vec3(-0.02, 0.0, 0.01);
  const scene::LinkBuoyancy out = scene::addVolume(b, 0.001, Vec3(0.06, 0.0, 0.05));
  EXPECT_DOUBLE_EQ(out.volume_m3, 0.004);
  EXPECT_TRUE(out.centre_L.isApprox(Vec3(0.0, 0.0, 0.02), 1e-12));
}

TEST(Ballast, TheSceneTableReachesTheBodyAndItsBuoyancy) {
  const scene::Scene plain =
      scene::loadScene(kScenes + "alternate.toml", {{"ballast.mass", "0"}, {"ballast.position", "[0, 0, 0]"}});
  const scene::Scene weight =
      scene::loadScene(kScenes + "alternate.toml", {{"ballast.mass", "0.2"}, {"ballast.position", "[0.05, 0.0, -0.02]"}});
  const scene::Scene flt =
      scene::loadScene(kScenes + "alternate.toml", {{"ballast.mass", "-0.1"}, {"ballast.position", "[0.05, 0.0, 0.04]"}});
  const robot::Inertial& b0 = plain.robot.links[0].inertial;
  EXPECT_EQ(plain.body_without_ballast.mass_kg, b0.mass_kg);
  // A weight: heavier body, centre moved towards it, buoyancy untouched.
  const robot::Inertial expected = scene::addPointMass(weight.body_without_ballast, 0.2, Vec3(0.05, 0.0, -0.02));
  EXPECT_DOUBLE_EQ(weight.robot.links[0].inertial.mass_kg, weight.body_without_ballast.mass_kg + 0.2);
  EXPECT_TRUE(weight.robot.links[0].inertial.com_L.isApprox(expected.com_L));
  EXPECT_LT((weight.robot.links[0].inertial.inertia_com_L - expected.inertia_com_L).norm(), 1e-15);
  EXPECT_EQ(weight.link_buoyancy[0].volume_m3, plain.link_buoyancy[0].volume_m3);
  // A float: 0.1 kg of net buoyancy is 0.1 L of fresh water at that point; no mass, no inertia.
  EXPECT_EQ(flt.robot.links[0].inertial.mass_kg, b0.mass_kg);
  EXPECT_EQ(flt.robot.links[0].inertial.inertia_com_L, b0.inertia_com_L);
  EXPECT_NEAR(flt.link_buoyancy[0].volume_m3 - plain.link_buoyancy[0].volume_m3, 1e-4, 1e-15);
  EXPECT_NEAR(flt.link_buoyancy[0].volume_m3 * flt.link_buoyancy[0].centre_L.z(),
              plain.link_buoyancy[0].volume_m3 * plain.link_buoyancy[0].centre_L.z() + 1e-4 * 0.04, 1e-15);
  // setBallast replaces, it does not add.
  scene::Scene again = weight;
  scene::setBallast(again, {0.0, Vec3::Zero()});
  EXPECT_EQ(again.robot.links[0].inertial.mass_kg, b0.mass_kg);
  EXPECT_EQ(again.robot.links[0].inertial.inertia_com_L, b0.inertia_com_L);
}

TEST(Ballast, BadValuesAreInputErrors) {
  EXPECT_NE(loadError({{"ballast.mass", "0.1"}, {"ballast.position", "[0.5, 0, 0]"}}).find("outside the body's hull"),
            std::string::npos);
  EXPECT_NE(loadError({{"ballast.mass", "9"}, {"ballast.position", "[0, 0, 0]"}}).find("ballast.mass"), std::string::npos);
  EXPECT_NE(loadError({{"ballast.mass", "nan"}, {"ballast.position", "[0, 0, 0]"}}).find("ballast.mass"), std::string::npos);
  EXPECT_NE(loadError({{"ballast.mass", "0.1"}}).find("ballast.position"), std::string::npos);
  EXPECT_NE(loadError({{"ballast.mass", "0.1"}, {"ballast.position", "[0, 0, 0]"}, {"ballast.x", "1"}}).find("ballast.x"),
            std::string::npos);
}
