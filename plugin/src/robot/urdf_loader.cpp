#include "castor/robot/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <Eigen/Eigenvalues>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "castor/core/errors.hpp"

namespace castor::robot {

namespace {

namespace fs = std::filesystem;

// Collects urdfdom's console_bridge messages so they reach the user inside one InputError
// instead of being printed loose on stderr.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

class ScopedHandler {
 public:
  explicit ScopedHandler(console_bridge::OutputHandler* h) { console_bridge::useOutputHandler(h); }
  ~ScopedHandler() { console_bridge::restorePreviousOutputHandler(); }
};

Pose toPose(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Pose T = Pose::Identity();
  T.linear() = Quat(w, x, y, z).normalized().toRotationMatrix();
  T.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return T;
}

bool finite(const Pose& T) { return T.matrix().allFinite(); }

struct Loader {
  std::string file;
  std::string base_dir;
  RobotModel model;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const { throw InputError(file, where, what); }

  Inertial readInertial(const urdf::Link& l) const {
    const std::string where = "link '" + l.name + "'";
    if (!l.inertial) fail(where, "has no <inertial>; every link needs a mass and an inertia");
    const urdf::Inertial& in = *l.inertial;
    if (!std::isfinite(in.mass) || in.mass <= 0.0)
      fail(where, "mass is " + std::to_string(in.mass) + ", expected a finite value > 0 kg");
    const Pose T = toPose(in.origin);
    if (!finite(T)) fail(where, "inertial origin is not finite");
    Mat3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite()) fail(where, "inertia has a non-finite entry");
    Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
    const Vec3 ev = eig.eigenvalues();  // ascending
    const double scale = std::max(1e-12, ev.cwiseAbs().maxCoeff());
    if (ev.minCoeff() <= 1e-12 * scale || ev.minCoeff() <= 0.0)
      fail(where, "inertia is not positive definite (principal moments " + std::to_string(ev[0]) + ", " +
                      std::to_string(ev[1]) + ", " + std::to_string(ev[2]) + " kg m^2)");
    if (ev[0] + ev[1] < ev[2] * (1.0 - 1e-9))
      fail(where, "inertia violates the triangle inequality (I1 + I2 >= I3): no rigid body has it");
    Inertial out;
    out.mass_kg = in.mass;
    out.com_L = T.translation();
    out.inertia_com_L = T.linear() * I * T.linear().transpose();
    return out;
  }

  std::string resolveMesh(const std::string& link, const std::string& filename) const {
    std::string f = filename;
    if (f.rfind("file://", 0) == 0) f = f.substr(7);
    if (f.rfind("package://", 0) == 0)
      fail("link '" + link + "'", "mesh '" + filename + "' uses package://, which needs ROS; give a path relative to the URDF");
    fs::path p(f);
    if (p.is_relative()) p = fs::path(base_dir) / p;
    p = p.lexically_normal();
    if (!fs::is_regular_file(p)) fail("link '" + link + "'", "mesh file '" + p.string() + "' does not exist");
    return p.string();
  }

  std::vector<Visual> readVisuals(const urdf::Link& l, const Pose& T_target_link) const {
    std::vector<Visual> out;
    for (const auto& v : l.visual_array) {
      if (!v || !v->geometry) continue;
      Visual vis;
      vis.origin_L = T_target_link * toPose(v->origin);
      if (v->material) vis.rgba = {v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a};
      switch (v->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*v->geometry);
          vis.shape = Visual::Shape::box;
          vis.size_m = Vec3(b.dim.x, b.dim.y, b.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*v->geometry);
          vis.shape = Visual::Shape::cylinder;
          vis.radius_m = c.radius;
          vis.length_m = c.length;
          break;
        }
        case urdf::Geometry::SPHERE: {
          vis.shape = Visual::Shape::sphere;
          vis.radius_m = static_cast<const urdf::Sphere&>(*v->geometry).radius;
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& m = static_cast<const urdf::Mesh&>(*v->geometry);
          vis.shape = Visual::Shape::mesh;
          vis.mesh_path = resolveMesh(l.name, m.filename);
          vis.mesh_scale = Vec3(m.scale.x, m.scale.y, m.scale.z);
          break;
        }
      }
      out.push_back(vis);
    }
    return out;
  }

  // Merges `in` (given in a frame whose pose in the target link is T) into `acc`.
  static void lump(Inertial& acc, const Inertial& in, const Pose& T) {
    const double m = acc.mass_kg + in.mass_kg;
    const Vec3 c_in = T * in.com_L;
    const Vec3 c = (acc.mass_kg * acc.com_L + in.mass_kg * c_in) / m;
    auto shift = [](const Mat3& Ic, double mass, const Vec3& d) {
      return Ic + mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
    };
    const Mat3 I_in = T.linear() * in.inertia_com_L * T.linear().transpose();
    acc.inertia_com_L = shift(acc.inertia_com_L, acc.mass_kg, acc.com_L - c) + shift(I_in, in.mass_kg, c_in - c);
    acc.com_L = c;
    acc.mass_kg = m;
  }

  // Adds the subtree below urdf link `l` whose frame sits at T_target_l in model link `target`.
  void addChildren(const urdf::Link& l, int target, const Pose& T_target_l) {
    for (const auto& uj : l.child_joints) {
      const std::string where = "joint '" + uj->name + "'";
      const urdf::LinkConstSharedPtr child = uj->child_link_name.empty() ? nullptr : nullptrSafe(uj->child_link_name);
      if (!child) fail(where, "child link '" + uj->child_link_name + "' does not exist");
      const Pose origin = T_target_l * toPose(uj->parent_to_joint_origin_transform);
      if (!finite(origin)) fail(where, "origin is not finite");
      switch (uj->type) {
        case urdf::Joint::FIXED: {
          // Merge the child into the target link.
          lump(model.links[target].inertial, readInertial(*child), origin);
          auto vis = readVisuals(*child, origin);
          model.links[target].visuals.insert(model.links[target].visuals.end(), vis.begin(), vis.end());
          addChildren(*child, target, origin);
          break;
        }
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: {
          Joint j;
          j.name = uj->name;
          j.continuous = uj->type == urdf::Joint::CONTINUOUS;
          j.parent_link = target;
          j.origin_P = origin;
          const Vec3 axis(uj->axis.x, uj->axis.y, uj->axis.z);
          if (!axis.allFinite() || axis.norm() < 1e-9) fail(where, "axis is zero or not finite");
          j.axis_J = axis.normalized();
          if (!j.continuous) {
            if (!uj->limits) fail(where, "a revolute joint needs <limit lower upper>");
            j.lower_rad = uj->limits->lower;
            j.upper_rad = uj->limits->upper;
            if (!(j.lower_rad < j.upper_rad)) fail(where, "limit lower must be < upper");
          }
          if (uj->limits) {
            j.effort_Nm = uj->limits->effort;
            j.velocity_radps = uj->limits->velocity;
            if (j.effort_Nm < 0.0 || j.velocity_radps < 0.0) fail(where, "limit effort and velocity must be >= 0");
          }
          const int joint_index = static_cast<int>(model.joints.size());
          j.child_link = joint_index + 1;
          model.joints.push_back(j);
          Link link;
          link.name = child->name;
          link.parent_joint = joint_index;
          link.inertial = readInertial(*child);
          link.visuals = readVisuals(*child, Pose::Identity());
          model.links.push_back(link);
          addChildren(*child, j.child_link, Pose::Identity());
          break;
        }
        case urdf::Joint::PRISMATIC: fail(where, "type 'prismatic' is not supported (expected revolute, continuous or fixed)");
        case urdf::Joint::FLOATING: fail(where, "type 'floating' is not supported (expected revolute, continuous or fixed)");
        case urdf::Joint::PLANAR: fail(where, "type 'planar' is not supported (expected revolute, continuous or fixed)");
        default: fail(where, "has an unknown type (expected revolute, continuous or fixed)");
      }
    }
  }

  urdf::ModelInterfaceSharedPtr urdf_model;
  urdf::LinkConstSharedPtr nullptrSafe(const std::string& name) const { return urdf_model->getLink(name); }
};

}  // namespace

RobotModel parseUrdf(const std::string& xml, const std::string& source_name, const std::string& base_dir) {
  Loader L;
  L.file = source_name;
  L.base_dir = base_dir;
  CapturingHandler handler;
  {
    ScopedHandler scope(&handler);
    L.urdf_model = urdf::parseURDF(xml);
  }
  if (!L.urdf_model)
    throw InputError(source_name, "", "not a valid URDF" + (handler.text().empty() ? std::string() : ": " + handler.text()));
  const urdf::LinkConstSharedPtr root = L.urdf_model->getRoot();
  if (!root) throw InputError(source_name, "", "the URDF has no root link");
  L.model.name = L.urdf_model->getName();
  L.model.source_path = source_name;
  Link base;
  base.name = root->name;
  base.inertial = L.readInertial(*root);
  base.visuals = L.readVisuals(*root, Pose::Identity());
  L.model.links.push_back(base);
  L.addChildren(*root, 0, Pose::Identity());
  return L.model;
}

RobotModel loadUrdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parseUrdf(ss.str(), path, dir.empty() ? "." : dir);
}

}  // namespace castor::robot
