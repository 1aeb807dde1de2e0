#include "castor/robot/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <Eigen/Eigenvalues>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"
#include "castor/core/number_text.hpp"
#include "castor/mesh/mesh_cache.hpp"
#include "castor/robot/package_uri.hpp"
#include "urdf_text.hpp"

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
    errors_ = errors_ || level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR;
  }
  const std::string& text() const { return text_; }
  /// urdfdom reports some errors (a mass that is not a number) and still returns a model with
  /// the value left at zero: such a model must not be used.
  bool errors() const { return errors_; }

 private:
  std::string text_;
  bool errors_ = false;
};

// The tags of an XML text in order, for the checks below that urdfdom leaves out: each start
// tag (self_closing when it ends in "/>") and end tag with its name and byte offset. Comments,
// CDATA, declarations and processing instructions are skipped, and quoted attribute values are
// read past, so that none of them can hide or fake a tag. `visit` returns false to stop.
enum class TagKind { start, self_closing, end };
void forEachXmlTag(const std::string& xml,
                   const std::function<bool(const std::string& name, TagKind kind, std::size_t at)>& visit) {
  const std::size_t n = xml.size();
  auto skipPast = [&](std::size_t from, const char* end) {
    const std::size_t at = xml.find(end, from);
    return at == std::string::npos ? n : at + std::strlen(end);
  };
  for (std::size_t i = 0; i < n;) {
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skipPast(i + 4, "-->");
      continue;
    }
    if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skipPast(i + 9, "]]>");
      continue;
    }
    if (i + 1 < n && (xml[i + 1] == '?' || xml[i + 1] == '!')) {
      i = skipPast(i + 2, ">");
      continue;
    }
    const bool closing = i + 1 < n && xml[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    std::string name;
    while (j < n && !std::isspace(static_cast<unsigned char>(xml[j])) && xml[j] != '>' && xml[j] != '/') name += xml[j++];
    char quote = 0, last = 0;
    for (; j < n; ++j) {
      const char c = xml[j];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        break;
      } else if (!std::isspace(static_cast<unsigned char>(c))) {
        last = c;
      }
    }
    const TagKind kind = closing ? TagKind::end : last == '/' ? TagKind::self_closing : TagKind::start;
    if (!visit(name, kind, i)) return;
    i = j + 1;
  }
}

// Deepest element nesting of an XML text. TinyXML, under urdfdom, parses nested elements
// recursively and overflows the stack (measured: crashes at 40,000 levels with an 8 MB stack,
// fine at 20,000); a URDF needs 5 (robot, link, visual, geometry, mesh).
std::size_t xmlNestingDepth(const std::string& xml) {
  std::size_t depth = 0, deepest = 0;
  forEachXmlTag(xml, [&](const std::string&, TagKind kind, std::size_t) {
    if (kind == TagKind::end) {
      if (depth > 0) --depth;
    } else if (kind == TagKind::start) {
      deepest = std::max(deepest, ++depth);
    }
    return true;
  });
  return deepest;
}
constexpr std::size_t kMaxXmlDepth = 1000;

// An element URDF allows once inside its parent given twice (two <mass> in one <inertial>):
// urdfdom reads the first and ignores the rest without a word. Returns the byte offset of the
// second one and fills `what`, or npos.
std::size_t repeatedElement(const std::string& xml, std::string& what) {
  static const std::map<std::string, std::vector<std::string>> kOnce = {
      {"inertial", {"origin", "mass", "inertia"}},
      {"joint", {"origin", "parent", "child", "axis", "limit", "dynamics"}},
      {"visual", {"origin", "geometry", "material"}},
      {"collision", {"origin", "geometry"}},
      {"link", {"inertial"}},
  };
  struct Open {
    std::string name;
    std::vector<std::string> children;
  };
  std::vector<Open> stack;
  std::size_t found = std::string::npos;
  forEachXmlTag(xml, [&](const std::string& name, TagKind kind, std::size_t at) {
    if (kind == TagKind::end) {
      if (!stack.empty()) stack.pop_back();
      return true;
    }
    if (!stack.empty()) {
      Open& parent = stack.back();
      const auto once = kOnce.find(parent.name);
      if (once != kOnce.end() && std::find(once->second.begin(), once->second.end(), name) != once->second.end()) {
        if (std::find(parent.children.begin(), parent.children.end(), name) != parent.children.end()) {
          what = "a second <" + name + "> in one <" + parent.name +
                 ">, which takes one (urdfdom would read the first and "
                 "ignore this one); expected one <" +
                 name + ">";
          found = at;
          return false;
        }
        parent.children.push_back(name);
      }
    }
    if (kind == TagKind::start) stack.push_back({name, {}});
    return true;
  });
  return found;
}

// Where `text` stops being UTF-8 (the byte offset of the first byte of a sequence that is
// truncated, overlong, a surrogate, above U+10FFFF or not a sequence at all), or npos if it is
// UTF-8 throughout (RFC 3629, section 4). TinyXML 2.6, under urdfdom, trusts a lead byte's
// length: a lead byte at the very end of the text makes it read past the end (found by fuzz_urdf).
std::size_t firstInvalidUtf8(const std::string& text) {
  const auto* b = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  auto continuation = [&](std::size_t at, unsigned char lo = 0x80, unsigned char hi = 0xBF) {
    return at < n && b[at] >= lo && b[at] <= hi;
  };
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = b[i];
    std::size_t len = 0;
    if (c < 0x80)
      len = 1;
    else if (c >= 0xC2 && c <= 0xDF)
      len = continuation(i + 1) ? 2 : 0;
    else if (c >= 0xE0 && c <= 0xEF) {
      const unsigned char lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;  // no overlong, no surrogate
      len = continuation(i + 1, lo, hi) && continuation(i + 2) ? 3 : 0;
    } else if (c >= 0xF0 && c <= 0xF4) {
      const unsigned char lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;  // no overlong, <= U+10FFFF
      len = continuation(i + 1, lo, hi) && continuation(i + 2) && continuation(i + 3) ? 4 : 0;
    }
    if (len == 0) return i;
    i += len;
  }
  return std::string::npos;
}

std::string lineAndColumn(const std::string& text, std::size_t at) {
  const std::size_t line =
      1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  const std::size_t newline = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
  const std::size_t column = at - (newline == std::string::npos ? 0 : newline + 1) + 1;
  return "line " + std::to_string(line) + ", byte " + std::to_string(column);
}

// console_bridge's output handler is one for the process: one parse at a time captures it.
class ScopedHandler {
 public:
  explicit ScopedHandler(console_bridge::OutputHandler* h) : lock_(mutex()) { console_bridge::useOutputHandler(h); }
  ~ScopedHandler() { console_bridge::restorePreviousOutputHandler(); }
  ScopedHandler(const ScopedHandler&) = delete;
  ScopedHandler& operator=(const ScopedHandler&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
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

// Bounds on a URDF's numbers, with their reasons (as docs/scene_keys.md gives the scene's): past
// them no swimming robot castor can model has the value, and the arithmetic on it overflows.
constexpr double kMaxLinkMass_kg = 1e4;                      // 10 t
constexpr double kMaxInertia_kgm2 = 1e4;                     // a 10 t link 2 m across
constexpr double kMaxOffset_m = 10.0;                        // frames of one robot lie within 10 m of each other
constexpr double kMaxShapeSize_m = 100.0;                    // a visual shape
constexpr double kMaxAxisComponent = 1e3;                    // its length is divided out; squared it must not overflow
constexpr double kMaxJointLimit_rad = 100.0;                 // 16 turns
constexpr double kMinMeshScale = 1e-6, kMaxMeshScale = 1e3;  // micrometres to kilometres per unit
constexpr double kMaxEffort = 1e6;                           // N m, rad/s

std::string offsetProblem(const Pose& T) {
  if (!finite(T)) return "is not finite";
  const Vec3 p = T.translation();
  if (p.cwiseAbs().maxCoeff() > kMaxOffset_m)
    return "is (" + numberText(p.x()) + ", " + numberText(p.y()) + ", " + numberText(p.z()) + ") m, farther than " +
           numberText(kMaxOffset_m) + " m from its link's frame; expected a robot's link within 10 m";
  return "";
}

struct Loader {
  std::string file;
  std::string base_dir;
  RobotModel model;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const { throw InputError(file, where, what); }

  static bool finiteVec(const urdf::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

  Inertial readInertial(const urdf::Link& l) const {
    const std::string where = "link '" + l.name + "'";
    if (!l.inertial) fail(where, "has no <inertial>; every link needs a mass and an inertia");
    const urdf::Inertial& in = *l.inertial;
    if (!std::isfinite(in.mass) || in.mass <= 0.0)
      fail(where, "mass is " + numberText(in.mass) + ", expected a finite value > 0 kg");
    if (in.mass > kMaxLinkMass_kg)
      fail(where, "mass is " + numberText(in.mass) + " kg; expected at most " + numberText(kMaxLinkMass_kg) +
                      " kg (a link of a swimming robot)");
    const Pose T = toPose(in.origin);
    if (const std::string why = offsetProblem(T); !why.empty()) fail(where, "inertial origin " + why);
    Mat3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite()) fail(where, "inertia has a non-finite entry");
    if (I.cwiseAbs().maxCoeff() > kMaxInertia_kgm2)
      fail(where, "inertia has an entry of " + numberText(I.cwiseAbs().maxCoeff()) + " kg m^2; expected at most " +
                      numberText(kMaxInertia_kgm2) + " kg m^2 (a 10 t link 2 m across)");
    Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
    const Vec3 ev = eig.eigenvalues();  // ascending
    const double scale = std::max(1e-12, ev.cwiseAbs().maxCoeff());
    if (ev.minCoeff() <= 1e-12 * scale || ev.minCoeff() <= 0.0)
      fail(where, "inertia is not positive definite (principal moments " + numberText(ev[0]) + ", " + numberText(ev[1]) + ", " +
                      numberText(ev[2]) + " kg m^2)");
    if (ev[0] + ev[1] < ev[2] * (1.0 - 1e-9))
      fail(where, "inertia violates the triangle inequality (principal moments " + numberText(ev[0]) + " + " + numberText(ev[1]) +
                      " < " + numberText(ev[2]) + " kg m^2): no rigid body has it; expected I1 + I2 >= I3");
    Inertial out;
    out.mass_kg = in.mass;
    out.com_L = T.translation();
    out.inertia_com_L = T.linear() * I * T.linear().transpose();
    return out;
  }

  std::string resolveMesh(const std::string& link, const std::string& filename) const {
    std::string f = filename;
    if (f.rfind("file://", 0) == 0) f = f.substr(7);
    if (f.rfind("package://", 0) == 0) {
      std::string why;
      f = resolvePackageUri(f, why);
      if (f.empty()) fail("link '" + link + "'", "mesh '" + filename + "' " + why);
    }
    fs::path p(f);
    if (p.is_relative()) p = fs::path(base_dir) / p;
    p = p.lexically_normal();
    if (const std::string why = whyNotRegularFile(p.string()); !why.empty())
      fail("link '" + link + "'", "mesh file '" + p.string() + "' " + why);
    return p.string();
  }

  std::vector<Visual> readVisuals(const urdf::Link& l, const Pose& T_target_link) const {
    std::vector<Visual> out;
    for (const auto& v : l.visual_array) {
      if (!v || !v->geometry) continue;
      Visual vis;
      const std::string where = "link '" + l.name + "'";
      if (const std::string why = offsetProblem(toPose(v->origin)); !why.empty()) fail(where, "visual origin " + why);
      vis.origin_L = T_target_link * toPose(v->origin);
      if (v->material) vis.rgba = {v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a};
      for (double c : vis.rgba)
        if (!(c >= 0.0 && c <= 1.0)) fail(where, "visual colour has a component outside [0, 1]");
      switch (v->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*v->geometry);
          vis.shape = Visual::Shape::box;
          vis.size_m = Vec3(b.dim.x, b.dim.y, b.dim.z);
          if (!finiteVec(b.dim) || vis.size_m.minCoeff() < 0.0 || vis.size_m.maxCoeff() > kMaxShapeSize_m)
            fail(where, "visual box size must be finite, >= 0 and at most 100 m");
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*v->geometry);
          vis.shape = Visual::Shape::cylinder;
          vis.radius_m = c.radius;
          vis.length_m = c.length;
          if (!(vis.radius_m >= 0.0 && vis.length_m >= 0.0 && vis.radius_m <= kMaxShapeSize_m && vis.length_m <= kMaxShapeSize_m))
            fail(where, "visual cylinder radius and length must be finite, >= 0 and at most 100 m");
          break;
        }
        case urdf::Geometry::SPHERE: {
          vis.shape = Visual::Shape::sphere;
          vis.radius_m = static_cast<const urdf::Sphere&>(*v->geometry).radius;
          if (!(vis.radius_m >= 0.0 && vis.radius_m <= kMaxShapeSize_m))
            fail(where, "visual sphere radius must be finite, >= 0 and at most 100 m");
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& m = static_cast<const urdf::Mesh&>(*v->geometry);
          vis.shape = Visual::Shape::mesh;
          vis.mesh_path = resolveMesh(l.name, m.filename);
          vis.mesh_scale = Vec3(m.scale.x, m.scale.y, m.scale.z);
          // A mirroring or flattening scale would turn a mesh's volume (buoyancy) negative or zero.
          if (!finiteVec(m.scale) || !(vis.mesh_scale.minCoeff() > 0.0))
            fail(where, "mesh scale must be finite and > 0 in every axis (found " + numberText(m.scale.x) + " " +
                            numberText(m.scale.y) + " " + numberText(m.scale.z) + ")");
          if (vis.mesh_scale.minCoeff() < kMinMeshScale || vis.mesh_scale.maxCoeff() > kMaxMeshScale)
            fail(where, "mesh scale " + numberText(m.scale.x) + " " + numberText(m.scale.y) + " " + numberText(m.scale.z) +
                            " is outside [1e-06, 1000] (metres per unit of the file: micrometres to kilometres)");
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

  // Adds the tree below the root depth first, in file order (so link i + 1's parent joint is
  // joint i), with an explicit stack: a URDF's depth is the user's, the call stack's is not.
  // Each link must be reached exactly once: a link with two parents or a joint back to an
  // ancestor is a closed chain, which urdfdom accepts but a btMultiBody tree cannot be.
  void addTree(const urdf::Link& root) {
    struct Pending {
      urdf::JointSharedPtr joint;
      int target;            // model link the joint's parent urdf link is merged into
      Pose T_target_parent;  // pose of that urdf link's frame in the target link
    };
    std::vector<Pending> stack;
    auto pushChildren = [&stack](const urdf::Link& l, int target, const Pose& T) {
      for (auto it = l.child_joints.rbegin(); it != l.child_joints.rend(); ++it) stack.push_back({*it, target, T});
    };
    std::map<std::string, std::string> parent_joint{{root.name, ""}};
    pushChildren(root, 0, Pose::Identity());
    while (!stack.empty()) {
      const Pending p = stack.back();
      stack.pop_back();
      const urdf::Joint& uj = *p.joint;
      const std::string where = "joint '" + uj.name + "'";
      const urdf::LinkConstSharedPtr child = uj.child_link_name.empty() ? nullptr : urdf_model->getLink(uj.child_link_name);
      if (!child) fail(where, "child link '" + uj.child_link_name + "' does not exist");
      const auto [seen, first] = parent_joint.emplace(child->name, uj.name);
      if (!first)
        fail(where, "its child link '" + child->name + "' is already " +
                        (seen->second.empty() ? std::string("the root") : "the child of joint '" + seen->second + "'") +
                        ": the links must form a tree (closed chains are not supported)");
      if (const std::string why = offsetProblem(toPose(uj.parent_to_joint_origin_transform)); !why.empty())
        fail(where, "origin " + why);
      const Pose origin = p.T_target_parent * toPose(uj.parent_to_joint_origin_transform);
      switch (uj.type) {
        case urdf::Joint::FIXED: {
          // Merge the child into the target link.
          lump(model.links[p.target].inertial, readInertial(*child), origin);
          auto vis = readVisuals(*child, origin);
          model.links[p.target].visuals.insert(model.links[p.target].visuals.end(), vis.begin(), vis.end());
          pushChildren(*child, p.target, origin);
          break;
        }
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: {
          Joint j;
          j.name = uj.name;
          j.continuous = uj.type == urdf::Joint::CONTINUOUS;
          j.parent_link = p.target;
          j.T_LpJ = origin;
          const Vec3 axis(uj.axis.x, uj.axis.y, uj.axis.z);
          if (!axis.allFinite() || axis.cwiseAbs().maxCoeff() > kMaxAxisComponent || axis.norm() < 1e-9)
            fail(where, "axis is (" + numberText(axis.x()) + ", " + numberText(axis.y()) + ", " + numberText(axis.z()) +
                            "); expected a direction: not zero, each component finite and at most 1000 in magnitude");
          j.axis_J = axis.normalized();
          if (!j.continuous) {
            if (!uj.limits) fail(where, "a revolute joint needs <limit lower upper>");
            j.lower_rad = uj.limits->lower;
            j.upper_rad = uj.limits->upper;
            if (!(std::abs(j.lower_rad) <= kMaxJointLimit_rad && std::abs(j.upper_rad) <= kMaxJointLimit_rad))
              fail(where, "limit lower and upper must be finite and within +-100 rad (16 turns)");
            if (!(j.lower_rad < j.upper_rad))
              fail(where, "limit lower = " + numberText(j.lower_rad) + " is not below upper = " + numberText(j.upper_rad) +
                              "; expected lower < upper");
          }
          if (uj.limits) {
            j.effort_Nm = uj.limits->effort;
            j.velocity_radps = uj.limits->velocity;
            if (!(j.effort_Nm >= 0.0 && j.velocity_radps >= 0.0 && j.effort_Nm <= kMaxEffort && j.velocity_radps <= kMaxEffort))
              fail(where, "limit effort and velocity must be finite, >= 0 and at most 1e6 (N m, rad/s)");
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
          pushChildren(*child, j.child_link, Pose::Identity());
          break;
        }
        case urdf::Joint::PRISMATIC: fail(where, "type 'prismatic' is not supported (expected revolute, continuous or fixed)");
        case urdf::Joint::FLOATING: fail(where, "type 'floating' is not supported (expected revolute, continuous or fixed)");
        case urdf::Joint::PLANAR: fail(where, "type 'planar' is not supported (expected revolute, continuous or fixed)");
        default: fail(where, "has an unknown type (expected revolute, continuous or fixed)");
      }
    }
    for (const auto& [name, link] : urdf_model->links_)
      if (!parent_joint.count(name))
        fail("link '" + name + "'", "is not connected to the root link '" + root.name + "' (its joints form a closed loop)");
  }

  urdf::ModelInterfaceSharedPtr urdf_model;
};

// Points whose convex hull contains a visual's geometry, in the link frame: a mesh's vertices, a
// primitive's bounding-box corners. Empty if a mesh cannot be read (the buoyancy, which needs it,
// reports that with its scene key).
std::vector<Vec3> hullPoints(const Visual& v, mesh::MeshCache& meshes) {
  std::vector<Vec3> out;
  if (v.shape == Visual::Shape::mesh) {
    try {
      for (const Vec3& p : meshes.vertices(v.mesh_path, v.mesh_scale)) out.push_back(v.origin_L * p);
    } catch (const InputError&) {
      out.clear();
    }
    return out;
  }
  Vec3 half = Vec3::Zero();
  if (v.shape == Visual::Shape::box) half = 0.5 * v.size_m;
  if (v.shape == Visual::Shape::sphere) half = Vec3::Constant(v.radius_m);
  if (v.shape == Visual::Shape::cylinder) half = Vec3(v.radius_m, v.radius_m, 0.5 * v.length_m);
  for (int i = 0; i < 8; ++i)
    out.push_back(v.origin_L *
                  Vec3((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(), (i & 4) ? half.z() : -half.z()));
  return out;
}

std::vector<std::string> realizabilityWarnings(const Link& link, mesh::MeshCache& meshes) {
  std::vector<Vec3> pts;
  std::vector<std::string> sources;
  for (const Visual& v : link.visuals) {
    const std::vector<Vec3> p = hullPoints(v, meshes);
    if (p.empty()) continue;
    pts.insert(pts.end(), p.begin(), p.end());
    sources.push_back(v.shape == Visual::Shape::mesh ? fs::path(v.mesh_path).filename().string() : std::string("a primitive"));
  }
  if (pts.empty()) return {};
  // Every bit of mass lies inside the geometry's convex hull, so about a principal axis e_k
  // through the centre of mass I_k = sum m_i d_i^2 <= m max over the hull of d^2, and a convex
  // function's maximum over a polytope is at a vertex.
  Eigen::SelfAdjointEigenSolver<Mat3> eig(link.inertial.inertia_com_L);
  const Mat3 axes = eig.eigenvectors();
  Vec3 bound = Vec3::Zero();
  for (const Vec3& p : pts) {
    const Vec3 d = axes.transpose() * (p - link.inertial.com_L);
    bound = bound.cwiseMax(Vec3(d.y() * d.y() + d.z() * d.z(), d.x() * d.x() + d.z() * d.z(), d.x() * d.x() + d.y() * d.y()));
  }
  bound *= link.inertial.mass_kg;
  std::string where;
  for (std::size_t i = 0; i < sources.size(); ++i) where += (i ? ", " : "") + sources[i];
  std::vector<std::string> out;
  const char* names = "xyz";
  for (int k = 0; k < 3; ++k) {
    const double I = eig.eigenvalues()[k];
    if (I <= bound[k] * (1.0 + 1e-9)) continue;
    const Vec3 e = axes.col(k);
    int dominant = 0;
    e.cwiseAbs().maxCoeff(&dominant);
    std::ostringstream m;
    m << "link '" << link.name << "': principal inertia " << I << " kg m^2 (about "
      << (e.cwiseAbs().maxCoeff() > 0.999 ? "" : "~") << names[dominant] << ") exceeds " << bound[k] << " kg m^2, the most its "
      << link.inertial.mass_kg << " kg can have inside its geometry (" << where
      << "): m max(d^2) over it about the centre of mass (" << I / bound[k] << " times that)";
    out.push_back(m.str());
  }
  return out;
}

}  // namespace

std::vector<std::string> inertiaRealizabilityWarnings(const Link& link) {
  mesh::MeshCache once;
  return realizabilityWarnings(link, once);
}

namespace {

// urdfdom links hold their children by shared_ptr, so a joint loop is a reference cycle that
// would never be freed: cut every link's child lists before the model goes.
class CycleBreaker {
 public:
  explicit CycleBreaker(const urdf::ModelInterfaceSharedPtr& m) : model_(m) {}
  ~CycleBreaker() {
    if (!model_) return;
    for (auto& [name, link] : model_->links_) {
      link->child_links.clear();
      link->child_joints.clear();
    }
  }
  CycleBreaker(const CycleBreaker&) = delete;
  CycleBreaker& operator=(const CycleBreaker&) = delete;

 private:
  const urdf::ModelInterfaceSharedPtr& model_;
};

}  // namespace

RobotModel detail::parseUrdfText(const std::string& xml, const std::string& source_name, const std::string& base_dir,
                                 mesh::MeshCache& meshes) {
  Loader L;
  L.file = source_name;
  L.base_dir = base_dir;
  if (const std::size_t bad = firstInvalidUtf8(xml); bad != std::string::npos) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(xml[bad])));
    throw InputError(
        source_name, lineAndColumn(xml, bad),
        std::string("the text is not UTF-8 (byte ") + hex + " does not start a complete UTF-8 character); a URDF must be UTF-8");
  }
  if (xmlNestingDepth(xml) > kMaxXmlDepth)
    throw InputError(source_name, "",
                     "XML elements nested more than " + std::to_string(kMaxXmlDepth) +
                         " deep; a URDF needs 5 levels (robot, link, visual, geometry, mesh)");
  std::string repeated;
  if (const std::size_t at = repeatedElement(xml, repeated); at != std::string::npos)
    throw InputError(source_name, lineAndColumn(xml, at), repeated);
  CapturingHandler handler;
  CycleBreaker breaker(L.urdf_model);
  {
    ScopedHandler scope(&handler);
    try {
      L.urdf_model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      throw InputError(source_name, "", std::string("not a valid URDF: ") + e.what());
    }
  }
  if (!L.urdf_model || handler.errors())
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
  L.addTree(*root);
  for (const Link& link : L.model.links)
    for (const std::string& w : realizabilityWarnings(link, meshes)) L.model.warnings.push_back(source_name + ": " + w);
  return L.model;
}

RobotModel parseUrdf(const std::string& xml, const std::string& source_name, const std::string& base_dir) {
  mesh::MeshCache once;  // a mesh two links share is read once
  return detail::parseUrdfText(xml, source_name, base_dir, once);
}

RobotModel loadUrdf(const std::string& path) {
  const std::string xml = detail::readUrdfFile(path);
  return parseUrdf(xml, path, detail::urdfFolder(path));
}

namespace detail {

std::string readUrdfFile(const std::string& path) {
  if (const std::string why = whyNotRegularFile(path); !why.empty()) throw InputError(path, "", "the URDF file " + why);
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string urdfFolder(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

}  // namespace detail

}  // namespace castor::robot
