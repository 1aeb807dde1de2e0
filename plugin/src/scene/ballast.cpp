#include "castor/scene/ballast.hpp"

#include <cmath>
#include <limits>

#include "castor/mesh/mesh_cache.hpp"

namespace castor::scene {

robot::Inertial addPointMass(const robot::Inertial& body, double mass_kg, const Vec3& p_B) {
  if (mass_kg == 0.0) return body;
  robot::Inertial out;
  out.mass_kg = body.mass_kg + mass_kg;
  out.com_L = (body.mass_kg * body.com_L + mass_kg * p_B) / out.mass_kg;
  auto steiner = [](double m, const Vec3& d) -> Mat3 { return m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()); };
  out.inertia_com_L = body.inertia_com_L + steiner(body.mass_kg, body.com_L - out.com_L) + steiner(mass_kg, p_B - out.com_L);
  return out;
}

LinkBuoyancy addVolume(const LinkBuoyancy& body, double volume_m3, const Vec3& p_B) {
  if (volume_m3 == 0.0) return body;
  LinkBuoyancy out = body;
  out.volume_m3 = body.volume_m3 + volume_m3;
  out.centre_L = (body.volume_m3 * body.centre_L + volume_m3 * p_B) / out.volume_m3;
  return out;
}

bool hullBounds(const robot::RobotModel& model, Vec3& lo, Vec3& hi, mesh::MeshCache* meshes) {
  for (const auto& v : model.links[0].visuals) {
    if (v.shape != robot::Visual::Shape::mesh) continue;
    lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const Vec3& p : meshes ? meshes->vertices(v.mesh_path, v.mesh_scale) : mesh::meshVertices(v.mesh_path, v.mesh_scale)) {
      lo = lo.cwiseMin(v.origin_L * p);
      hi = hi.cwiseMax(v.origin_L * p);
    }
    return true;
  }
  return false;
}

void setBallast(Scene& sc, const Ballast& b) {
  sc.ballast = b;
  robot::Inertial& body = sc.robot.links[0].inertial;
  body = sc.body_without_ballast;
  if (!sc.link_buoyancy.empty()) sc.link_buoyancy[0] = sc.body_buoyancy_without_ballast;
  if (b.mass_kg > 0.0) {
    body = addPointMass(body, b.mass_kg, b.position_B);
  } else if (b.mass_kg < 0.0 && !sc.link_buoyancy.empty()) {
    sc.link_buoyancy[0] = addVolume(sc.link_buoyancy[0], -b.mass_kg / sc.density_kgm3, b.position_B);
  }
}

}  // namespace castor::scene
