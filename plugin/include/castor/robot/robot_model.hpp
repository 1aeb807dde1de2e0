#pragma once
// The robot as both simulators and the renderer see it: a tree of rigid links joined by revolute
// joints, loaded from URDF (urdf_loader.hpp). No Bullet types here.
//
// Ordering is topological and fixed: links[0] is the root (the body); joints[i] connects
// links[joints[i].parent_link] to links[i + 1]. So link i + 1's parent joint is joint i.

#include <array>
#include <string>
#include <vector>

#include "castor/core/types.hpp"

namespace castor::robot {

using Pose = Eigen::Isometry3d;

struct Inertial {
  double mass_kg = 0.0;
  Vec3 com_L = Vec3::Zero();              // centre of mass in the link frame, m
  Mat3 inertia_com_L = Mat3::Identity();  // about the centre of mass, link axes, kg m^2
};

struct Visual {
  enum class Shape { box, cylinder, sphere, mesh };
  Shape shape = Shape::box;
  Vec3 size_m = Vec3::Zero();  // box edge lengths
  double radius_m = 0.0;       // cylinder, sphere
  double length_m = 0.0;       // cylinder, along its z axis
  std::string mesh_path;       // absolute, resolved against the URDF's folder
  Vec3 mesh_scale = Vec3::Ones();
  Pose origin_L = Pose::Identity();  // visual frame in the link frame
  std::array<double, 4> rgba{0.7, 0.7, 0.7, 1.0};
};

struct Link {
  std::string name;
  Inertial inertial;
  std::vector<Visual> visuals;
  int parent_joint = -1;  // -1 for the root
};

/// The link's first mesh visual (the hull's shape on the root link), or null if it has none.
const Visual* firstMeshVisual(const Link& link);

struct Joint {
  std::string name;
  bool continuous = false;  // revolute without limits
  int parent_link = -1;
  int child_link = -1;                      // always (joint index + 1)
  Pose T_LpJ = Pose::Identity();            // joint frame in the parent link frame at q = 0
  Vec3 axis_J = Vec3::UnitY();              // unit rotation axis in the joint (= child link) frame
  double lower_rad = 0.0, upper_rad = 0.0;  // position limits (ignored if continuous)
  double effort_Nm = 0.0;                   // 0: no limit given
  double velocity_radps = 0.0;              // 0: no limit given
};

struct RobotModel {
  std::string name;
  std::string source_path;  // the URDF file
  std::vector<Link> links;
  std::vector<Joint> joints;
  /// What the loader found suspicious but not impossible (an inertia its mass cannot have inside
  /// its geometry); the command line prints these.
  std::vector<std::string> warnings;

  int linkIndex(const std::string& name) const;   // -1 if absent
  int jointIndex(const std::string& name) const;  // -1 if absent
  std::size_t numJoints() const { return joints.size(); }
  double totalMass_kg() const;
  /// Indices of the joints from the root to `link` (root side first).
  std::vector<int> chainTo(int link) const;
};

}  // namespace castor::robot
