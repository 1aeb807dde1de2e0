#pragma once
// Shared by the reference tests: the shipped scene with overrides, and whole-robot quantities
// computed from the Bullet state through the library's public API.

#include <string>
#include <vector>

#include "castor/reference/reference_simulation.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::test {

inline scene::Scene sceneWith(const std::vector<std::string>& sets, const std::string& file = "alternate.toml") {
  std::vector<scene::Override> o;
  for (const auto& s : sets) o.push_back(scene::parseOverride(s));
  return scene::loadScene(std::string(CASTOR_SOURCE_DIR) + "/scenes/" + file, o);
}

inline void runFor(reference::ReferenceSimulation& sim, double seconds, double dt) {
  const auto n = static_cast<long>(std::llround(seconds / dt));
  for (long i = 0; i < n; ++i) sim.step();
}

struct Mechanics {
  double kinetic_J = 0.0;
  Vec3 momentum_W = Vec3::Zero();          // kg m/s
  Vec3 angular_momentum_W = Vec3::Zero();  // about the world origin, kg m^2/s
};

inline Mechanics mechanics(reference::ReferenceSimulation& sim) {
  reference::BulletRobot& robot = sim.robot();
  std::vector<reference::LinkState> states;
  robot.linkStates(states);
  Mechanics m;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const robot::Inertial& in = robot.model().links[i].inertial;
    const Mat3 R_WL = states[i].R_WP * robot.T_LP(static_cast<int>(i)).linear().transpose();
    const Mat3 I_W = R_WL * in.inertia_com_L * R_WL.transpose();
    const Vec3& v = states[i].v_W;
    const Vec3& w = states[i].omega_W;
    m.kinetic_J += 0.5 * in.mass_kg * v.squaredNorm() + 0.5 * w.dot(I_W * w);
    m.momentum_W += in.mass_kg * v;
    m.angular_momentum_W += I_W * w + states[i].p_WPo.cross(in.mass_kg * v);
  }
  return m;
}

}  // namespace castor::test
