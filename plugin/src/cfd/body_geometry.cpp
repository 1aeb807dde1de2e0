#include "castor/cfd/body_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "castor/core/errors.hpp"
#include "castor/io/sha256.hpp"
#include "castor/mesh/primitives.hpp"

namespace castor::cfd {

namespace {

void setBounds(BodyGeometry& b) {
  Vec3 lo = b.surface_B.vertices.front(), hi = lo;
  for (const Vec3& v : b.surface_B.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  b.centre_B = 0.5 * (lo + hi);
  b.extent_m = hi - lo;
  b.length_m = b.extent_m.maxCoeff();
}

}  // namespace

BodyGeometry sphereBody(double d) {
  BodyGeometry b;
  b.kind = BodyKind::sphere;
  b.surface_B = mesh::sphereMesh(0.5 * d, 48, 96);
  setBounds(b);
  b.reference_length_m = d;
  b.reference_area_m2 = M_PI * d * d / 4.0;
  b.source = "castor: sphere";
  return b;
}

BodyGeometry plateBody(double side, double thickness) { return rectangularPlateBody(side, side, thickness); }

BodyGeometry rectangularPlateBody(double width_m, double length_m, double thickness_m) {
  BodyGeometry b;
  b.kind = BodyKind::plate;
  b.surface_B = mesh::boxMesh(Vec3(thickness_m, width_m, length_m));
  setBounds(b);
  b.reference_length_m = std::min(width_m, length_m);
  b.reference_area_m2 = width_m * length_m;
  b.sharp_edges = true;
  b.source = "castor: plate";
  return b;
}

BodyGeometry placedPlateBody(double width_m, double length_m, double thickness_m, const Vec3& p_B, const Mat3& R_B,
                             const Vec3& moment_point_B, const std::string& source) {
  BodyGeometry b = rectangularPlateBody(width_m, length_m, thickness_m);
  for (Vec3& v : b.surface_B.vertices) v = p_B + R_B * v;
  if (R_B.determinant() < 0.0)
    for (auto& t : b.surface_B.triangles) std::swap(t[1], t[2]);
  setBounds(b);
  b.moment_point_B = moment_point_B;
  b.source = source;
  return b;
}

BodyGeometry hullBody(const robot::RobotModel& robot) {
  if (robot.links.empty()) throw InputError(robot.source_path, "", "has no links");
  const robot::Link& root = robot.links.front();
  const robot::Visual* visual = robot::firstMeshVisual(root);
  if (!visual)
    throw InputError(robot.source_path, "link '" + root.name + "'",
                     "has no mesh visual; castor cfd meshes the hull from the root link's visual mesh");
  mesh::TriangleMesh m = mesh::loadMesh(visual->mesh_path, visual->mesh_scale);
  if (const std::string why = mesh::closednessProblem(m); !why.empty())
    throw InputError(visual->mesh_path, "", why + " (the hull castor cfd meshes must be closed)");
  for (Vec3& v : m.vertices) v = visual->origin_L * v;
  if (visual->origin_L.linear().determinant() < 0.0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);  // a mirroring origin turns the facets inside out
  BodyGeometry b;
  b.kind = BodyKind::hull;
  b.surface_B = std::move(m);
  setBounds(b);
  b.reference_length_m = b.extent_m.x();
  double frontal = 0.0;
  for (const auto& t : b.surface_B.triangles) {
    const Vec3 n2A =
        (b.surface_B.vertices[t[1]] - b.surface_B.vertices[t[0]]).cross(b.surface_B.vertices[t[2]] - b.surface_B.vertices[t[0]]);
    if (n2A.x() > 0.0) frontal += 0.5 * n2A.x();
  }
  b.reference_area_m2 = frontal;
  b.moment_point_B = Vec3::Zero();
  b.source = visual->mesh_path;
  b.source_sha256 = io::digestFile(visual->mesh_path).sha256;
  return b;
}

}  // namespace castor::cfd
