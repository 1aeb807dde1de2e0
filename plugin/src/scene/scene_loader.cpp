#include "castor/scene/scene_loader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/mesh/triangle_mesh.hpp"
#include "castor/robot/urdf_loader.hpp"
#include "toml_section.hpp"

namespace castor::scene {

namespace fs = std::filesystem;
using detail::Range;
using detail::Section;

namespace {

constexpr double kDeg = M_PI / 180.0;
// Explicit PD with semi-implicit Euler is stable for (w h)^2 + 4 zeta (w h) < 4 (w h < 0.83 at
// zeta = 1); the gains are set from each joint's composite inertia, which overestimates the
// effective inertia of a joint on a floating base, so keep a factor-two margin.
constexpr double kMaxDriveOmegaDt = 0.4;

std::string resolve(const std::string& base_dir, const std::string& p) {
  fs::path path(p);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  return path.lexically_normal().string();
}

int legIndex(Section& s, const std::string& k) {
  return s.string(k, {"left", "right"}) == "left" ? 0 : 1;
}

void applyOverride(toml::table& root, const Override& o, const std::string& file) {
  toml::table* t = &root;
  std::string path;
  std::stringstream ss(o.key);
  std::vector<std::string> parts;
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    path += (path.empty() ? "" : ".") + parts[i];
    toml::node* n = t->get(parts[i]);
    if (!n) {
      t->insert(parts[i], toml::table{});
      n = t->get(parts[i]);
    }
    if (!n->is_table())
      throw InputError("--set " + o.key + "=" + o.value, path, "is not a table in " + file + ", so it has no key '" + parts[i + 1] + "'");
    t = n->as_table();
  }
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + o.value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", o.value);  // a bare word: take it as a string
  }
  t->insert_or_assign(parts.back(), *parsed.get("v"));
}

hydro::CoefficientLaw readCoefficients(Section& foot, const std::string& base_dir) {
  hydro::CoefficientLaw law;
  if (!foot.has("coefficients") || foot.isString("coefficients")) {
    foot.string("coefficients", {"flat_plate"});
    law.model = hydro::CoefficientModel::flat_plate;
    return law;
  }
  Section c = foot.table("coefficients");
  const std::string model = c.string("model", {"flat_plate", "constant", "table"});
  if (model == "flat_plate") {
    law.model = hydro::CoefficientModel::flat_plate;
  } else if (model == "constant") {
    law.model = hydro::CoefficientModel::constant;
    law.constant.drag = c.number("cd", Range::nonNegative());
    law.constant.lift = c.number("cl", Range::any());
  } else {
    law.model = hydro::CoefficientModel::table;
    law.table = hydro::readCoefficientTable(resolve(base_dir, c.string("file")));
  }
  c.finish();
  return law;
}

Vec3 unitVector(Section& s, const std::string& k) {
  const Vec3 v = s.vec3(k);
  if (v.norm() < 1e-9) s.fail(k, "is a zero vector, expected a direction");
  return v.normalized();
}


}  // namespace

std::size_t Scene::numSteps() const { return static_cast<std::size_t>(std::llround(duration_s / dt_s)); }

std::size_t Scene::sampleEvery() const {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(1.0 / (sample_rate_hz * dt_s))));
}

Override parseOverride(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + text, "", "expected KEY=VALUE with a dotted key, e.g. gait.frequency=1.2");
  Override o{text.substr(0, eq), text.substr(eq + 1)};
  if (o.key.front() == '.' || o.key.back() == '.' || o.key.find("..") != std::string::npos)
    throw InputError("--set " + text, o.key, "is not a dotted key like simulation.dt");
  if (o.value.empty()) throw InputError("--set " + text, o.key, "has no value");
  return o;
}

namespace {

toml::table parseToml(const std::string& text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw InputError(source_name, "line " + std::to_string(e.source().begin.line),
                     "TOML syntax error: " + std::string(e.description()));
  }
}

std::string readText(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in || fs::is_directory(path)) throw InputError(path, "", "cannot open the " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Moves every key of `child` over `base`, merging tables key by key. Moving keeps each node's
// source (file and line) for error messages.
void mergeInto(toml::table& base, toml::table& child) {
  for (auto&& [k, v] : child) {
    toml::node* b = base.get(k);
    if (b && b->is_table() && v.is_table()) {
      mergeInto(*b->as_table(), *v.as_table());
      continue;
    }
    v.visit([&, key = k](auto&& n) { base.insert_or_assign(key, std::move(n)); });
  }
}

// A scene may start from another: `extends = "beaver.toml"` (relative to the scene's folder);
// its own keys replace or extend the base's.
toml::table resolveExtends(toml::table root, const std::string& source_name, const std::string& base_dir, int depth) {
  toml::node* ext = root.get("extends");
  if (!ext) return root;
  if (!ext->is_string())
    throw InputError(source_name, "extends (line " + std::to_string(ext->source().begin.line) + ")",
                     "expected the path of a base scene as a string");
  if (depth > 8) throw InputError(source_name, "extends", "scenes extend each other more than 8 deep (a cycle?)");
  const std::string base_path = resolve(base_dir, *ext->value<std::string>());
  if (!fs::is_regular_file(base_path))
    throw InputError(source_name, "extends (line " + std::to_string(ext->source().begin.line) + ")",
                     "the base scene '" + base_path + "' does not exist");
  const std::string dir = fs::path(base_path).parent_path().string();
  toml::table base = resolveExtends(parseToml(readText(base_path, "base scene"), base_path), base_path,
                                    dir.empty() ? "." : dir, depth + 1);
  root.erase("extends");
  mergeInto(base, root);
  return base;
}

}  // namespace

Scene parseScene(const std::string& toml_text, const std::string& source_name, const std::string& base_dir,
                 const std::vector<Override>& overrides) {
  toml::table root = resolveExtends(parseToml(toml_text, source_name), source_name, base_dir, 0);
  detail::Source src;
  src.file = source_name;
  for (const Override& o : overrides) {
    applyOverride(root, o, source_name);
    src.overridden.insert(o.key);
    src.overrides.emplace_back(o.key, o.value);
  }

  Scene sc;
  sc.path = source_name;
  {
    std::ostringstream js;
    js << toml::json_formatter{root};
    sc.as_run_json = js.str();
  }
  Section top(&root, "", &src);

  // [simulation]
  Section sim = top.table("simulation");
  sc.duration_s = sim.number("duration", Range::positive());
  sc.dt_s = sim.number("dt", Range::positive());
  if (sc.dt_s > sc.duration_s)
    sim.fail("dt", "is " + std::to_string(sc.dt_s) + " s, larger than simulation.duration = " + std::to_string(sc.duration_s) + " s");
  sc.gravity_W = sim.vec3("gravity", Vec3(0, 0, -9.81), Range::any());
  sim.finish();

  // [analysis]
  if (auto an = top.optionalTable("analysis")) {
    sc.settle_time_s = an->number("settle_time", 10.0, Range::nonNegative());
    if (sc.settle_time_s >= sc.duration_s)
      an->fail("settle_time", "is " + std::to_string(sc.settle_time_s) + " s, expected less than simulation.duration = " +
                                  std::to_string(sc.duration_s) + " s (amplitudes are measured after it)");
    an->finish();
  } else if (sc.settle_time_s >= sc.duration_s) {
    top.fail("analysis", "missing: the default settle time of 10 s is not shorter than simulation.duration = " +
                             std::to_string(sc.duration_s) + " s; set analysis.settle_time");
  }

  // [output]
  if (auto out = top.optionalTable("output")) {
    sc.sample_rate_hz = out->number("sample_rate", 100.0, Range::positive());
    out->finish();
  }
  if (sc.sample_rate_hz * sc.dt_s > 1.0 + 1e-9)
    top.fail("output", "output.sample_rate = " + std::to_string(sc.sample_rate_hz) + " Hz is faster than the time step allows (1/dt = " +
                           std::to_string(1.0 / sc.dt_s) + " Hz)");

  // [robot]
  Section rob = top.table("robot");
  const std::string urdf_path = resolve(base_dir, rob.string("urdf"));
  try {
    sc.robot = robot::loadUrdf(urdf_path);
  } catch (const InputError& e) {
    if (!fs::exists(urdf_path)) rob.fail("urdf", "the URDF file '" + urdf_path + "' does not exist");
    throw;
  }
  sc.fixed_base = rob.boolean("fixed_base");
  sc.initial_position_W = rob.vec3("initial_position", Vec3::Zero(), Range::any());
  {
    const Vec3 rpy = rob.vec3("initial_rpy_deg", Vec3::Zero(), Range::closed(-180.0, 180.0));
    sc.initial_attitude = {rpy.x() * kDeg, rpy.y() * kDeg, rpy.z() * kDeg};
    if (std::abs(rpy.y()) >= 89.0) rob.fail("initial_rpy_deg", "pitch must be within (-89, 89) degrees (Z-Y-X Euler singularity)");
  }
  sc.initial_velocity_W = rob.vec3("initial_velocity", Vec3::Zero(), Range::any());
  rob.finish();
  const robot::RobotModel& model = sc.robot;

  // [fluid]
  Section fl = top.table("fluid");
  sc.density_kgm3 = fl.number("density", Range::positive());
  sc.current.mean_W = fl.vec3("current");
  if (auto gust = fl.optionalTable("current_gust")) {
    sc.current.amplitude_W = gust->vec3("amplitude");
    sc.current.frequency_hz = gust->number("frequency", Range::positive());
    sc.current.phase_rad = gust->number("phase_deg", 0.0, Range::any()) * kDeg;
    gust->finish();
  }
  fl.finish();

  // [hydro]
  Section hy = top.table("hydro");
  sc.feet_forces = hy.boolean("feet");
  sc.body_forces = hy.boolean("body");
  sc.buoyancy = hy.boolean("buoyancy");
  sc.added_mass = hy.boolean("added_mass");
  hy.finish();

  // [gait]
  Section ga = top.table("gait");
  {
    const std::string type = ga.string("type", {"alternate", "synchronous", "phase_offset", "none"});
    using gait::GaitType;
    sc.gait.type = type == "alternate" ? GaitType::alternate
                   : type == "synchronous" ? GaitType::synchronous
                   : type == "phase_offset" ? GaitType::phase_offset
                                            : GaitType::none;
    sc.gait.frequency_hz = ga.number("frequency", Range::positive());
    sc.gait.power_stroke_fraction =
        ga.number("power_stroke_fraction", Range::closed(gait::minPowerStrokeFraction(), gait::maxPowerStrokeFraction()));
    sc.gait.ramp_cycles = ga.number("ramp_cycles", Range::nonNegative());
    if (sc.gait.type == GaitType::phase_offset) {
      sc.gait.leg_phase_offset_rad = ga.number("phase_offset_deg", Range::closed(-360.0, 360.0)) * kDeg;
    } else if (ga.has("phase_offset_deg")) {
      ga.fail("phase_offset_deg", "is only used with gait.type = \"phase_offset\" (found gait.type = \"" + type + "\")");
    }
    sc.gait.web_switch_fraction = ga.number("web_switch_fraction", 0.05, Range::open(0.0, 0.5));
    const double d = sc.gait.power_stroke_fraction;
    if (sc.gait.web_switch_fraction > std::min(d, 1.0 - d))
      ga.fail("web_switch_fraction", "must not exceed the shorter stroke (power_stroke_fraction " + std::to_string(d) + ")");
    sc.gait.web_phase_lag_rad = ga.number("web_phase_lag_deg", 0.0, Range::closed(-360.0, 360.0)) * kDeg;

    Section joints = ga.table("joints");
    sc.joint_motions.assign(model.numJoints(), gait::JointMotion{});
    std::vector<bool> seen(model.numJoints(), false);
    for (const std::string& name : joints.keys()) {
      const int j = model.jointIndex(name);
      if (j < 0) {
        std::string best;
        std::size_t bd = 1000;
        for (const auto& jj : model.joints)
          if (detail::editDistance(jj.name, name) < bd) bd = detail::editDistance(jj.name, name), best = jj.name;
        joints.fail(name, "is not a joint of " + model.source_path + (bd <= 3 ? " (did you mean '" + best + "'?)" : ""));
      }
      Section js = joints.table(name);
      gait::JointMotion& m = sc.joint_motions[static_cast<std::size_t>(j)];
      m.offset_rad = js.number("offset_deg", Range::closed(-360.0, 360.0)) * kDeg;
      if (js.has("leg")) {
        m.leg = legIndex(js, "leg");
        m.amplitude_rad = js.number("amplitude_deg", Range::closed(0.0, 180.0)) * kDeg;
        m.phase_lag_rad = js.number("phase_lag_deg", Range::closed(-360.0, 360.0)) * kDeg;
      } else if (js.has("amplitude_deg") || js.has("phase_lag_deg")) {
        js.fail(js.has("amplitude_deg") ? "amplitude_deg" : "phase_lag_deg",
                "is given but the joint has no 'leg', so it is held at its offset; add leg = \"left\" or \"right\"");
      }
      const robot::Joint& rj = model.joints[static_cast<std::size_t>(j)];
      if (!rj.continuous && (m.offset_rad - m.amplitude_rad < rj.lower_rad - 1e-9 || m.offset_rad + m.amplitude_rad > rj.upper_rad + 1e-9))
        js.fail("offset_deg", "offset +- amplitude leaves the joint's URDF limits [" + std::to_string(rj.lower_rad / kDeg) + ", " +
                                  std::to_string(rj.upper_rad / kDeg) + "] deg");
      js.finish();
      seen[static_cast<std::size_t>(j)] = true;
    }
    for (std::size_t j = 0; j < model.numJoints(); ++j)
      if (!seen[j]) joints.failTable("has no entry for joint '" + model.joints[j].name + "' of " + model.source_path +
                                     " (every joint needs an offset_deg; add leg, amplitude_deg and phase_lag_deg to move it)");
  }
  ga.finish();

  // [body]
  Section bo = top.table("body");
  sc.body.tow_force_B = bo.vec3("tow_force");
  sc.body.cfd.x = bo.array3("cfd_fit_x");
  sc.body.cfd.y = bo.array3("cfd_fit_y");
  sc.body.cfd.z = bo.array3("cfd_fit_z");
  sc.body.cfd.max_speed_mps = bo.number("cfd_max_speed", Range::positive());
  sc.body.centre_of_pressure_L = bo.vec3("centre_of_pressure");
  sc.body.damping.linear = bo.vec6("damping_linear", Range::nonNegative());
  sc.body.damping.quadratic = bo.vec6("damping_quadratic", Range::nonNegative());
  sc.body.added_mass = bo.vec6("added_mass", Range::nonNegative());
  bo.finish();

  // [feet.<link>]
  Section fe = top.table("feet");
  for (const std::string& name : fe.keys()) {
    Section f = fe.table(name);
    FootSpec spec;
    spec.link = model.linkIndex(name);
    if (spec.link < 0) fe.fail(name, "is not a link of " + model.source_path);
    if (spec.link == 0) fe.fail(name, "is the root link (the body); a foot must be a limb link");
    spec.leg = legIndex(f, "leg");
    spec.area_extended_m2 = f.number("area_extended", Range::positive());
    spec.area_contracted_m2 = f.number("area_contracted", Range::positive());
    if (spec.area_contracted_m2 > spec.area_extended_m2)
      f.fail("area_contracted", "is larger than area_extended; the web contracts for the recovery stroke");
    spec.geometry.centre_L = f.vec3("centre");
    spec.geometry.axis_L = unitVector(f, "axis");
    spec.geometry.normal_L = unitVector(f, "normal");
    if (std::abs(spec.geometry.axis_L.dot(spec.geometry.normal_L)) > 1e-6)
      f.fail("normal", "is not perpendicular to 'axis' (the normal of a plate is normal to its length)");
    spec.geometry.length_m = f.number("length", Range::positive());
    spec.geometry.blade_elements = f.integer("blade_elements", 1, 256);
    spec.coefficients = readCoefficients(f, base_dir);
    f.finish();
    for (const FootSpec& other : sc.feet)
      if (other.leg == spec.leg) f.fail("leg", "another foot already follows this leg's web schedule");
    sc.feet.push_back(spec);
  }
  fe.finish();

  // [links.<link>]: buoyancy
  if (auto li = top.optionalTable("links")) {
    sc.link_buoyancy.resize(model.links.size());
    std::vector<bool> seen(model.links.size(), false);
    for (const std::string& name : li->keys()) {
      const int l = model.linkIndex(name);
      if (l < 0) li->fail(name, "is not a link of " + model.source_path);
      Section ls = li->table(name);
      LinkBuoyancy& b = sc.link_buoyancy[static_cast<std::size_t>(l)];
      b.link = l;
      if (ls.isString("volume")) {
        ls.string("volume", {"mesh"});
        const robot::Link& link = model.links[static_cast<std::size_t>(l)];
        const robot::Visual* mesh_visual = nullptr;
        for (const auto& v : link.visuals)
          if (v.shape == robot::Visual::Shape::mesh) { mesh_visual = &v; break; }
        if (!mesh_visual) ls.fail("volume", "is \"mesh\" but link '" + name + "' has no mesh visual in " + model.source_path);
        const mesh::VolumeProperties vp = mesh::closedMeshVolume(mesh_visual->mesh_path, mesh_visual->mesh_scale);
        b.volume_m3 = vp.volume_m3 * std::abs(mesh_visual->origin_L.linear().determinant());
        b.centre_L = mesh_visual->origin_L * vp.centroid;
        b.source = mesh_visual->mesh_path;
        if (ls.has("centre_of_buoyancy")) ls.fail("centre_of_buoyancy", "is given but volume = \"mesh\" takes it from the mesh");
      } else {
        b.volume_m3 = ls.number("volume", Range::nonNegative());
        b.centre_L = ls.vec3("centre_of_buoyancy");
        b.source = "scene";
      }
      ls.finish();
      seen[static_cast<std::size_t>(l)] = true;
    }
    for (std::size_t l = 0; l < model.links.size(); ++l)
      if (!seen[l]) li->failTable("has no entry for link '" + model.links[l].name + "' (give volume = 0 for a link that displaces no water)");
    li->finish();
  } else if (sc.buoyancy) {
    top.fail("links", "missing: hydro.buoyancy = true needs a [links.<name>] volume for every link");
  } else {
    sc.link_buoyancy.resize(model.links.size());
    for (std::size_t l = 0; l < model.links.size(); ++l) sc.link_buoyancy[l].link = static_cast<int>(l);
  }

  // [drive]
  if (auto dr = top.optionalTable("drive")) {
    sc.drive.enabled = dr->boolean("enabled", sc.drive.enabled);
    sc.drive.bandwidth_hz = dr->number("bandwidth_hz", sc.drive.bandwidth_hz, Range::positive());
    sc.drive.damping_ratio = dr->number("damping_ratio", sc.drive.damping_ratio, Range::closed(0.1, 5.0));
    sc.drive.feedforward = dr->boolean("feedforward", sc.drive.feedforward);
    dr->finish();
  }
  {
    const double wdt = 2.0 * M_PI * sc.drive.bandwidth_hz * sc.dt_s;
    if (wdt > kMaxDriveOmegaDt)
      sim.fail("dt", "is " + std::to_string(sc.dt_s) + " s, too large for the joint drive at drive.bandwidth_hz = " +
                         std::to_string(sc.drive.bandwidth_hz) + ": it is stable for 2 pi bandwidth dt <= " +
                         std::to_string(kMaxDriveOmegaDt) + ", i.e. dt <= " +
                         std::to_string(kMaxDriveOmegaDt / (2.0 * M_PI * sc.drive.bandwidth_hz)) + " s");
  }

  // [limits]
  if (auto lm = top.optionalTable("limits")) {
    sc.limits.max_speed_mps = lm->number("max_speed", sc.limits.max_speed_mps, Range::positive());
    sc.limits.max_angular_speed_radps = lm->number("max_angular_speed", sc.limits.max_angular_speed_radps, Range::positive());
    sc.limits.max_tracking_error_rad = lm->number("max_tracking_error", sc.limits.max_tracking_error_rad, Range::positive());
    lm->finish();
  }

  // [theory]
  if (auto th = top.optionalTable("theory")) {
    using TS = TheorySpec;
    const std::string mm = th->string("mass_matrix", "urdf", {"urdf", "paper_full", "paper_diagonal"});
    sc.theory.mass_matrix = mm == "urdf" ? TS::MassMatrix::urdf : mm == "paper_full" ? TS::MassMatrix::paper_full
                                                                                     : TS::MassMatrix::paper_diagonal;
    const std::string kin = th->string("kinematics", "euler_rates", {"euler_rates", "small_angle"});
    sc.theory.kinematics = kin == "euler_rates" ? TS::Kinematics::euler_rates : TS::Kinematics::small_angle;
    sc.theory.body_motion_feedback = th->boolean("body_motion_feedback", true);
    sc.theory.hydrostatics = th->boolean("hydrostatics", true);
    sc.theory.point_masses = th->boolean("point_masses", false);
    sc.theory.foot_force_at_centre = th->boolean("foot_force_at_centre", false);
    th->finish();
  }

  top.finish();
  return sc;
}

Scene loadScene(const std::string& path, const std::vector<Override>& overrides) {
  const std::string text = readText(path, "scene file");
  const std::string dir = fs::path(path).parent_path().string();
  return parseScene(text, path, dir.empty() ? "." : dir, overrides);
}

}  // namespace castor::scene
