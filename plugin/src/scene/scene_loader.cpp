#include "castor/scene/scene_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"
#include "castor/hydro/added_mass.hpp"
#include "castor/mesh/triangle_mesh.hpp"
#include "castor/robot/urdf_loader.hpp"
#include "castor/scene/ballast.hpp"
#include "castor/scene/stability.hpp"
#include "toml_section.hpp"

namespace castor::scene {

namespace fs = std::filesystem;
using detail::Range;
using detail::Section;

namespace {

constexpr double kDeg = M_PI / 180.0;
// The drive's stability ratio (stability.hpp) is computed at sampled postures, without the
// velocity terms and the fluid's loads: keep a factor-two margin on the loop gain. Measured on
// the beaver (alternate gait, dt = 1 ms): the computed limit w dt = 0.62 (feed-forward) and 0.072
// (PD alone) against observed divergence between 0.57 and 0.63, and between 0.069 and 0.075.
constexpr double kMaxDriveRatio = 0.5;
// Step counts are exact integers in a double (t = n dt) up to 2^53.
constexpr double kMaxSteps = 9007199254740992.0;

std::string resolve(const std::string& base_dir, const std::string& p) {
  fs::path path(p);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  return path.lexically_normal().string();
}

// A path read from a scene resolves against the folder of the file it is written in (a base
// scene's paths against the base's folder); an override's against the scene's folder.
std::string resolveKey(Section& s, const std::string& k, const std::string& value, const std::string& top_file,
                       const std::string& base_dir) {
  const std::string file = s.definedIn(k);
  if (file.empty() || file == top_file) return resolve(base_dir, value);
  const std::string dir = fs::path(file).parent_path().string();
  return resolve(dir.empty() ? "." : dir, value);
}

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// toml++ 3.3 recurses once per part of a dotted key or table header ([a.b.c]) and overflows the
// stack at about 40,000 parts; inside an inline table its time and memory grow with the square of
// the parts (measured: 4,000 parts 2.3 s and 135 MB; 50,000 parts passed 6 GB before it was
// stopped). castor's keys have at most 4 parts, so a text with a longer chain of dotted parts is
// refused before toml++ sees it. Returns the line of the first chain longer than kMaxKeyParts, 0
// if none. Strings (one- and multi-line) and comments are skipped; a number such as 1.5 is a
// chain of 2, which is harmless.
constexpr std::size_t kMaxKeyParts = 64;

std::size_t lineOfOverlongDottedKey(const std::string& text) {
  std::size_t line = 1, chain = 0;
  bool after_dot = false, after_part = false;
  const std::size_t n = text.size();
  auto bare = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; };
  for (std::size_t i = 0; i < n;) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (bare(c) || c == '"' || c == '\'') {
      // One key part: a bare word or a quoted string.
      if (c == '"' || c == '\'') {
        const bool multi = text.compare(i, 3, std::string(3, c)) == 0;
        const std::string close = multi ? std::string(3, c) : std::string(1, c);
        std::size_t j = i + close.size();
        while (j < n && text.compare(j, close.size(), close) != 0) {
          if (text[j] == '\\' && c == '"') ++j;
          else if (text[j] == '\n') {
            ++line;
            if (!multi) break;
          }
          ++j;
        }
        i = std::min(n, j + close.size());
      } else {
        while (i < n && bare(text[i])) ++i;
      }
      chain = after_dot ? chain + 1 : 1;
      if (chain > kMaxKeyParts) return line;
      after_dot = false;
      after_part = true;
      continue;
    }
    if (c == '.' && after_part) {
      after_dot = true;
      after_part = false;
    } else if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
      chain = 0;
      after_dot = after_part = false;
      continue;
    } else if (c != ' ' && c != '\t') {
      chain = 0;
      after_dot = after_part = false;
    }
    ++i;
  }
  return 0;
}

void refuseOverlongDottedKeys(const std::string& text, const std::string& source_name) {
  if (const std::size_t line = lineOfOverlongDottedKey(text))
    throw InputError(source_name, "line " + std::to_string(line),
                     "a dotted key of more than " + std::to_string(kMaxKeyParts) + " parts; castor's keys have at most 4");
}

// Derived quantities (limits, ratios), to three significant digits.
std::string num3(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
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
  if (lineOfOverlongDottedKey(o.value))
    throw InputError("--set " + o.key + "=" + (o.value.size() > 80 ? o.value.substr(0, 80) + "..." : o.value), o.key,
                     "the value has a dotted key of more than " + std::to_string(kMaxKeyParts) + " parts; castor's keys have at most 4");
  try {
    parsed = toml::parse("v = " + o.value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", o.value);  // a bare word: take it as a string
  }
  t->insert_or_assign(parts.back(), *parsed.get("v"));
}

hydro::CoefficientLaw readCoefficients(Section& foot, const std::string& top_file, const std::string& base_dir) {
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
    const std::string file = c.string("file");
    try {
      law.table = hydro::readCoefficientTable(resolveKey(c, "file", file, top_file, base_dir));
    } catch (const InputError& e) {
      // Say which scene key asked for the table.
      const std::string by = c.definedIn("file").empty() ? "--set " + c.key("file") + "=" + file : c.key("file") + " in " + c.definedIn("file");
      throw InputError(e.file(), e.where(), e.detail() + " (the coefficient table named by " + by + ")");
    }
  }
  c.finish();
  return law;
}

std::string nearestLink(const robot::RobotModel& model, const std::string& name) {
  std::string best;
  std::size_t bd = 1000;
  for (const auto& l : model.links)
    if (detail::editDistance(l.name, name) < bd) bd = detail::editDistance(l.name, name), best = l.name;
  return bd <= 3 ? " (did you mean '" + best + "'?)" : "";
}

Vec3 unitVector(Section& s, const std::string& k) {
  const Vec3 v = s.vec3(k);
  if (!std::isfinite(v.norm())) s.fail(k, "is too long to normalise, expected a direction of moderate length");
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
  if (std::count(o.key.begin(), o.key.end(), '.') >= static_cast<long>(kMaxKeyParts))
    throw InputError("--set " + text.substr(0, 80) + "...", "", "a key of more than " + std::to_string(kMaxKeyParts) +
                                                                 " parts; castor's keys have at most 4");
  return o;
}

namespace {

toml::table parseToml(const std::string& text, const std::string& source_name) {
  refuseOverlongDottedKeys(text, source_name);
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw InputError(source_name, "line " + std::to_string(e.source().begin.line),
                     "TOML syntax error: " + std::string(e.description()));
  }
}

std::string readText(const std::string& path, const std::string& what) {
  // Not a directory, FIFO or device (reading /dev/zero would never end).
  if (const std::string why = whyNotRegularFile(path); !why.empty()) throw InputError(path, "", "the " + what + " " + why);
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the " + what);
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
std::string identity(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  return ec ? fs::path(path).lexically_normal().string() : p.string();
}

toml::table resolveExtends(toml::table root, const std::string& source_name, const std::string& base_dir,
                           std::vector<std::string> chain) {
  toml::node* ext = root.get("extends");
  if (!ext) return root;
  const std::string where = "extends (line " + std::to_string(ext->source().begin.line) + ")";
  if (!ext->is_string()) throw InputError(source_name, where, "expected the path of a base scene as a string");
  const std::string base_path = resolve(base_dir, *ext->value<std::string>());
  if (const std::string why = whyNotRegularFile(base_path); !why.empty())
    throw InputError(source_name, where, "the base scene '" + base_path + "' " + why);
  chain.push_back(identity(source_name));
  if (std::find(chain.begin(), chain.end(), identity(base_path)) != chain.end())
    throw InputError(source_name, where, "the base scene '" + base_path + "' extends this one, directly or through others: a cycle");
  if (chain.size() > 16) throw InputError(source_name, where, "scenes extend each other more than 16 deep");
  const std::string dir = fs::path(base_path).parent_path().string();
  toml::table base = resolveExtends(parseToml(readText(base_path, "base scene"), base_path), base_path,
                                    dir.empty() ? "." : dir, chain);
  root.erase("extends");
  mergeInto(base, root);
  return base;
}

}  // namespace

namespace {

// Rejects a time step that an explicitly applied part of the step cannot keep stable
// (stability.hpp): the joint drive, then each axis of the hull's damping and lagged added mass.
void checkStepStability(const Scene& sc, Section& top) {
  const double h = sc.dt_s;
  Section sim = top.table("simulation");
  {
    const double w = 2.0 * M_PI * sc.drive.bandwidth_hz, z = sc.drive.damping_ratio;
    const double lambda = driveGainRatio(sc);
    const double ratio = pdStepRatio(lambda, w * h, z);
    if (ratio > kMaxDriveRatio) {
      // Largest w h with lambda (w h)(w h + 4 z) / 4 <= kMaxDriveRatio.
      const double wh_max = -2.0 * z + std::sqrt(4.0 * z * z + 4.0 * kMaxDriveRatio / lambda);
      sim.fail("dt", "is " + num(h) + " s, too large for the joint drive (drive.bandwidth_hz = " + num(sc.drive.bandwidth_hz) +
                         ", damping_ratio = " + num(z) + ", feedforward = " + (sc.drive.feedforward ? "true" : "false") +
                         "): its PD, stepped explicitly, acts " + num3(lambda) +
                         " times stiffer on this robot than its gains assume and is stable for lambda (w dt)(w dt + 4 zeta) < 4; "
                         "expected at most half that, dt <= " + num3(wh_max / w) + " s, or drive.bandwidth_hz <= " +
                         num3(wh_max / (2.0 * M_PI * h)) + (sc.drive.feedforward ? "" : ", or drive.feedforward = true"));
    }
  }

  // The body as the least inertia the hull's loads can act on: its own link, with the folded
  // added mass (the legs, free or driven, only add to it).
  const robot::Inertial& body = sc.robot.links[0].inertial;
  const hydro::AddedMassSplit split = sc.added_mass ? hydro::splitAddedMass(sc.body.added_mass) : hydro::AddedMassSplit{};
  const double m = body.mass_kg + split.folded_mass_kg;
  const Mat3 I_inv = (body.inertia_com_L + Mat3(split.folded_inertia_kgm2.asDiagonal())).inverse();
  // Speeds through the water up to the divergence limits (the run may legitimately reach them).
  const double current = sc.current.mean_W.norm() + sc.current.amplitude_W.norm() + sc.current.pulse_W.norm();
  const double V = sc.limits.max_speed_mps + current, W = sc.limits.max_angular_speed_radps;
  static const char* kAxis[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  Section bo = top.table("body");
  for (int i = 0; i < 6; ++i) {
    const bool rot = i >= 3;
    const double speed = rot ? W : V;
    const double mass = rot ? 1.0 / I_inv(i - 3, i - 3) : m;
    const double lin = sc.body_forces ? sc.body.damping.linear[i] : 0.0;
    const double quad = sc.body_forces ? 2.0 * sc.body.damping.quadratic[i] * speed : 0.0;
    // The CFD fit's surge force -(c0 + c1 |u| + c2 u^2) sign(u) has slope c1 + 2 c2 |u|.
    const double cfd = (sc.body_forces && i == 0)
                           ? std::max({0.0, sc.body.cfd.x[1], sc.body.cfd.x[1] + 2.0 * sc.body.cfd.x[2] * speed})
                           : 0.0;
    const double lag = rot ? 0.0 : split.residual_mass_kg[i];
    const double c = lin + quad + cfd;
    if (dampingStepRatio(c, h, lag, mass) < 1.0) continue;
    const std::string unit = rot ? " kg m^2" : " kg", speed_name = rot ? "limits.max_angular_speed" : "limits.max_speed";
    const std::string who = std::string(kAxis[i]) + " (item " + std::to_string(i + 1) + ")";
    if (lag >= mass)
      bo.fail("added_mass", who + ": the part above the folded isotropic added mass, " + num3(lag) +
                                " kg, is applied from the last step's acceleration and exceeds the body's own " + num3(mass) +
                                " kg (with the folded part): each step amplifies the last; expected less than " + num3(mass) + " kg");
    const std::string key = cfd > std::max(lin, quad) ? "cfd_fit_x" : quad > lin ? "damping_quadratic" : "damping_linear";
    std::string what = who + ": the hull's damping, applied explicitly each step" +
                       (quad > 0.0 || cfd > 0.0 ? ", linearised at " + speed_name + " = " + num(rot ? W : sc.limits.max_speed_mps) +
                                                      (rot ? " rad/s" : " m/s")
                                                : std::string()) +
                       ", is " + num3(c) + (rot ? " N m s" : " N s/m") + " on the body's " + num3(mass) + unit +
                       (lag > 0.0 ? " with " + num3(lag) + " kg of lagged added mass" : std::string()) +
                       "; explicit damping is stable for c dt + 2 M_lag < 2 m; expected simulation.dt < " +
                       num3((2.0 * mass - 2.0 * lag) / c) + " s";
    if (quad > 0.0 && key != "damping_linear") {
      const double v_max = ((2.0 * mass - 2.0 * lag) / h - lin - (i == 0 ? std::max(0.0, sc.body.cfd.x[1]) : 0.0)) /
                           (2.0 * (sc.body.damping.quadratic[i] + (i == 0 ? std::max(0.0, sc.body.cfd.x[2]) : 0.0)));
      if (v_max > current && !rot) what += " or " + speed_name + " < " + num3(v_max - current) + " m/s";
      if (v_max > 0.0 && rot) what += " or " + speed_name + " < " + num3(v_max) + " rad/s";
    }
    bo.fail(key, what);
  }
}

}  // namespace

Scene parseScene(const std::string& toml_text, const std::string& source_name, const std::string& base_dir,
                 const std::vector<Override>& overrides) {
  toml::table root = resolveExtends(parseToml(toml_text, source_name), source_name, base_dir, {});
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
    sim.fail("dt", "is " + num(sc.dt_s) + " s, larger than simulation.duration = " + num(sc.duration_s) + " s");
  if (sc.duration_s / sc.dt_s > kMaxSteps)
    sim.fail("duration", "is " + num(sc.duration_s) + " s, " + num(sc.duration_s / sc.dt_s) +
                             " time steps of simulation.dt; expected at most 2^53 steps (counted exactly)");
  sc.gravity_W = sim.vec3("gravity", Vec3(0, 0, -9.81), Range::any());
  sim.finish();

  // [analysis]
  if (auto an = top.optionalTable("analysis")) {
    sc.settle_time_s = an->number("settle_time", 10.0, Range::nonNegative());
    sc.paper_scene = an->boolean("paper_scene", sc.paper_scene);
    if (sc.settle_time_s >= sc.duration_s)
      an->fail("settle_time", "is " + num(sc.settle_time_s) + " s, expected less than simulation.duration = " +
                                  num(sc.duration_s) + " s (amplitudes are measured after it)");
    an->finish();
  } else if (sc.settle_time_s >= sc.duration_s) {
    top.fail("analysis", "missing: the default settle time of 10 s is not shorter than simulation.duration = " +
                             num(sc.duration_s) + " s; set analysis.settle_time");
  }

  // [output]
  {
    std::optional<Section> out = top.optionalTable("output");
    if (out) sc.sample_rate_hz = out->number("sample_rate", 100.0, Range::positive());
    auto failRate = [&](const std::string& what) {
      if (out && out->has("sample_rate")) out->fail("sample_rate", what);
      top.fail("output", "the default output.sample_rate " + what);
    };
    if (sc.sample_rate_hz * sc.duration_s < 1.0)
      failRate("is " + num(sc.sample_rate_hz) + " Hz, which gives no sample after t = 0 in simulation.duration = " +
               num(sc.duration_s) + " s; expected at least 1 / duration = " + num(1.0 / sc.duration_s) + " Hz");
    if (sc.sample_rate_hz * sc.dt_s > 1.0 + 1e-9)
      failRate("is " + num(sc.sample_rate_hz) + " Hz, faster than the time step allows; expected at most 1 / simulation.dt = " +
               num(1.0 / sc.dt_s) + " Hz");
    if (out) out->finish();
  }

  // [robot]
  Section rob = top.table("robot");
  const std::string urdf_path = resolveKey(rob, "urdf", rob.string("urdf"), source_name, base_dir);
  try {
    sc.robot = robot::loadUrdf(urdf_path);
  } catch (const InputError& e) {
    if (const std::string why = whyNotRegularFile(urdf_path); !why.empty())
      rob.fail("urdf", "the URDF file '" + urdf_path + "' " + why);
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
  // A pulse of current (a gust from the side or below): velocity, start, duration, edge time.
  if (auto pulse = fl.optionalTable("current_pulse")) {
    sc.current.pulse_W = pulse->vec3("velocity");
    sc.current.pulse_start_s = pulse->number("start_s", Range::nonNegative());
    sc.current.pulse_duration_s = pulse->number("duration_s", Range::positive());
    sc.current.pulse_rise_s = pulse->number("rise_s", std::min(0.5, 0.5 * sc.current.pulse_duration_s),
                                            Range::nonNegative());
    if (2.0 * sc.current.pulse_rise_s > sc.current.pulse_duration_s)
      pulse->fail("rise_s", "is " + num(sc.current.pulse_rise_s) + " s: both edges must fit in duration_s = " +
                                num(sc.current.pulse_duration_s) + " s; expected rise_s <= duration_s / 2");
    pulse->finish();
  }
  fl.finish();

  // [hydro]
  Section hy = top.table("hydro");
  sc.feet_forces = hy.boolean("feet");
  sc.body_forces = hy.boolean("body");
  sc.buoyancy = hy.boolean("buoyancy");
  sc.added_mass = hy.boolean("added_mass");
  sc.limb_drag = hy.boolean("limb_drag");
  sc.foot_added_mass = hy.boolean("foot_added_mass");
  sc.munk_moment = hy.boolean("munk_moment");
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
      ga.fail("web_switch_fraction", "must not exceed the shorter stroke (power_stroke_fraction " + num(d) + ")");
    sc.gait.web_phase_lag_rad = ga.number("web_phase_lag_deg", 0.0, Range::closed(-360.0, 360.0)) * kDeg;
    // The web area switches smoothly (physics.md 4.1); a switch shorter than a step is a jump.
    if (sc.gait.type != GaitType::none && sc.gait.web_switch_fraction / sc.gait.frequency_hz < sc.dt_s)
      ga.fail("frequency", "is " + num(sc.gait.frequency_hz) + " Hz: the web switch (web_switch_fraction = " +
                               num(sc.gait.web_switch_fraction) + " of a cycle) lasts " +
                               num(sc.gait.web_switch_fraction / sc.gait.frequency_hz) + " s, less than simulation.dt = " +
                               num(sc.dt_s) + " s; expected frequency <= " + num(sc.gait.web_switch_fraction / sc.dt_s) + " Hz");

    // A robot without joints (a hull alone) needs no empty [gait.joints].
    Section joints = model.numJoints() == 0 ? ga.tableOrEmpty("joints") : ga.table("joints");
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
        js.fail(m.amplitude_rad > 0.0 ? "amplitude_deg" : "offset_deg",
                "offset_deg +- amplitude_deg = " + num(m.offset_rad / kDeg) + " +- " + num(m.amplitude_rad / kDeg) +
                    " deg leaves the joint's URDF limits [" + num(rj.lower_rad / kDeg) + ", " + num(rj.upper_rad / kDeg) + "] deg");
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

  // [feet.<link>]: may be left out only where no foot force is asked for, so that a scene that
  // wants feet cannot lose them to a missing table.
  if (!top.has("feet") && (sc.feet_forces || sc.foot_added_mass))
    top.failMissing("feet", "a table [feet.<link>] per webbed foot, since hydro.feet or hydro.foot_added_mass is true "
                            "(set both to false for a robot without feet)");
  Section fe = top.tableOrEmpty("feet");
  for (const std::string& name : fe.keys()) {
    Section f = fe.table(name);
    FootSpec spec;
    spec.link = model.linkIndex(name);
    if (spec.link < 0) fe.fail(name, "is not a link of " + model.source_path + nearestLink(model, name));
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
    spec.coefficients = readCoefficients(f, source_name, base_dir);
    f.finish();
    for (const FootSpec& other : sc.feet)
      if (other.leg == spec.leg) f.fail("leg", "another foot already follows this leg's web schedule");
    sc.feet.push_back(spec);
  }
  fe.finish();

  // [limb_drag.<link>]: cross-flow drag of every limb link that is not a foot
  {
    std::vector<bool> seen(model.links.size(), false);
    if (auto ld = top.optionalTable("limb_drag")) {
      for (const std::string& name : ld->keys()) {
        const int l = model.linkIndex(name);
        if (l < 0) ld->fail(name, "is not a link of " + model.source_path + nearestLink(model, name));
        if (l == 0) ld->fail(name, "is the root link (the body), whose drag is the [body] hull's");
        for (const FootSpec& f : sc.feet)
          if (f.link == l) ld->fail(name, "is a foot ([feet." + name + "]); its web has the foot force law");
        Section s = ld->table(name);
        LimbDragSpec spec;
        spec.link = l;
        spec.segment.start_L = s.vec3("start");
        spec.segment.axis_L = unitVector(s, "axis");
        spec.segment.length_m = s.number("length", Range::positive());
        spec.segment.diameter_m = s.number("diameter", Range::positive());
        spec.segment.drag_coefficient = s.number("drag_coefficient", Range::nonNegative());
        spec.segment.strips = s.integer("strips", 1, 256);
        s.finish();
        seen[static_cast<std::size_t>(l)] = true;
        sc.limb_drag_segments.push_back(spec);
      }
      ld->finish();
    }
    if (sc.limb_drag) {
      for (std::size_t l = 1; l < model.links.size(); ++l) {
        bool foot = false;
        for (const FootSpec& f : sc.feet) foot = foot || f.link == static_cast<int>(l);
        if (!foot && !seen[l])
          top.fail("limb_drag", "has no [limb_drag." + model.links[l].name + "] segment: hydro.limb_drag = true needs one for "
                                "every link that is neither the body nor a foot (start, axis, length, diameter, "
                                "drag_coefficient, strips), or set hydro.limb_drag = false");
      }
    } else {
      sc.limb_drag_segments.clear();
    }
  }

  // [links.<link>]: buoyancy
  if (auto li = top.optionalTable("links")) {
    sc.link_buoyancy.resize(model.links.size());
    std::vector<bool> seen(model.links.size(), false);
    for (const std::string& name : li->keys()) {
      const int l = model.linkIndex(name);
      if (l < 0) li->fail(name, "is not a link of " + model.source_path + nearestLink(model, name));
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
        mesh::VolumeProperties vp;
        try {
          vp = mesh::closedMeshVolume(mesh_visual->mesh_path, mesh_visual->mesh_scale);
        } catch (const InputError& e) {
          // Say which scene key asked for the mesh, and through which URDF.
          const std::string at = ls.definedIn("volume").empty() ? sc.path : ls.definedIn("volume");
          throw InputError(e.file(), e.where(), e.detail() + " (the buoyancy mesh of link '" + name + "' in " + model.source_path +
                                                    ", for links." + name + ".volume = \"mesh\" in " + at + ")");
        }
        b.volume_m3 = vp.volume_m3 * std::abs(mesh_visual->origin_L.linear().determinant());
        if (const std::string why = mesh::displacementProblem(b.volume_m3, sc.density_kgm3, link.inertial.mass_kg, name);
            sc.buoyancy && !why.empty())
          throw InputError(mesh_visual->mesh_path, "", why + " (the buoyancy mesh of link '" + name + "' in " + model.source_path +
                                                           ", for links." + name + ".volume = \"mesh\" in " +
                                                           (ls.definedIn("volume").empty() ? sc.path : ls.definedIn("volume")) + ")");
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

  // [ballast]: applied to the body here, so both simulators see it (physics.md 4.7).
  sc.body_without_ballast = sc.robot.links[0].inertial;
  sc.body_buoyancy_without_ballast = sc.link_buoyancy[0];
  if (auto ba = top.optionalTable("ballast")) {
    Ballast b;
    const double robot_kg = model.totalMass_kg();
    b.mass_kg = ba->number("mass", Range::any());
    if (std::abs(b.mass_kg) > robot_kg)
      ba->fail("mass", "is " + num(b.mass_kg) + " kg, more than the whole robot's " + num(robot_kg) +
                           " kg; expected |mass| <= " + num(robot_kg) + " kg (a weight, or a float's net buoyancy if negative)");
    b.position_B = ba->vec3("position");
    // Ballast is carried in or on the hull: within the body mesh's bounding box.
    Vec3 lo, hi;
    if (hullBounds(model, lo, hi) &&
        ((b.position_B.array() < lo.array()).any() || (b.position_B.array() > hi.array()).any())) {
      std::ostringstream m;
      m << "is [" << num(b.position_B.x()) << ", " << num(b.position_B.y()) << ", " << num(b.position_B.z())
        << "] m, outside the body's hull (x " << num(lo.x()) << " ... " << num(hi.x()) << ", y " << num(lo.y()) << " ... "
        << num(hi.y()) << ", z " << num(lo.z()) << " ... " << num(hi.z()) << " m in the body frame); expected a point in or on the hull";
      ba->fail("position", m.str());
    }
    ba->finish();
    setBallast(sc, b);
  }

  // [drive]
  if (auto dr = top.optionalTable("drive")) {
    sc.drive.enabled = dr->boolean("enabled", sc.drive.enabled);
    sc.drive.bandwidth_hz = dr->number("bandwidth_hz", sc.drive.bandwidth_hz, Range::positive());
    sc.drive.damping_ratio = dr->number("damping_ratio", sc.drive.damping_ratio, Range::closed(0.1, 5.0));
    sc.drive.feedforward = dr->boolean("feedforward", sc.drive.feedforward);
    dr->finish();
  }
  // [limits]
  if (auto lm = top.optionalTable("limits")) {
    sc.limits.max_speed_mps = lm->number("max_speed", sc.limits.max_speed_mps, Range::positive());
    sc.limits.max_angular_speed_radps = lm->number("max_angular_speed", sc.limits.max_angular_speed_radps, Range::positive());
    sc.limits.max_tracking_error_rad = lm->number("max_tracking_error", sc.limits.max_tracking_error_rad, Range::positive());
    lm->finish();
  }

  // [render]
  if (auto rd = top.optionalTable("render")) {
    sc.render.camera = rd->string("camera", "follow", {"follow", "side", "top", "fixed"});
    sc.render.width = rd->integer("width", 960, 16, 7680);
    sc.render.height = rd->integer("height", 540, 16, 4320);
    if (sc.render.width % 2 || sc.render.height % 2) rd->fail("width", "width and height must be even (H.264 with yuv420p)");
    sc.render.fps = rd->integer("fps", 30, 1, 240);
    sc.render.still_times_s = rd->numberList("stills", Range::closed(0.0, sc.duration_s), /*optional=*/true);
    sc.render.gl = rd->string("gl", "auto", {"egl", "osmesa", "auto"});
    rd->finish();
  }

  // [sensors] (physics.md 4.8): each sub-table mounts one sensor; without it the sensor is off.
  // Defaults are of the order of a consumer MEMS IMU (gyro 0.014 deg/s/sqrt(Hz), accelerometer
  // 175 ug/sqrt(Hz), bias instability a few deg/h and tens of ug) and a 30-bar pressure sensor
  // whose 0.2 mbar resolution is 2 mm of water.
  if (auto se = top.optionalTable("sensors")) {
    auto rate = [&](Section& s, double fallback) {
      const double hz = s.number("rate_hz", fallback, Range::positive());
      if (hz * sc.dt_s > 1.0 + 1e-9)
        s.fail("rate_hz", "is " + num(hz) + " Hz, faster than the time step allows; expected at most 1 / simulation.dt = " +
                              num(1.0 / sc.dt_s) + " Hz (a sensor samples at most once a step)");
      return hz;
    };
    // A sensor is fixed in or on the hull: within the body mesh's bounding box.
    auto mount = [&](Section& s) {
      const Vec3 p = s.vec3("position_B_m", Vec3::Zero(), Range::any());
      Vec3 lo, hi;
      if (hullBounds(model, lo, hi) && ((p.array() < lo.array()).any() || (p.array() > hi.array()).any())) {
        std::ostringstream m;
        m << "is [" << num(p.x()) << ", " << num(p.y()) << ", " << num(p.z()) << "] m, outside the body's hull (x "
          << num(lo.x()) << " ... " << num(hi.x()) << ", y " << num(lo.y()) << " ... " << num(hi.y()) << ", z " << num(lo.z())
          << " ... " << num(hi.z()) << " m in the body frame); expected a point in or on the hull";
        s.fail("position_B_m", m.str());
      }
      return p;
    };
    constexpr long kMaxSeed = 2147483647;
    if (auto im = se->optionalTable("imu")) {
      sensors::ImuSpec imu;
      imu.mount.p_BoS_B = mount(*im);
      const Vec3 rpy = im->vec3("rpy_B_rad", Vec3::Zero(), Range::closed(-2.0 * M_PI, 2.0 * M_PI));
      imu.mount.R_BS = rotationFromEuler({rpy.x(), rpy.y(), rpy.z()});
      imu.rate_hz = rate(*im, 100.0);
      imu.gyro.density = im->number("gyro_noise_density", 2.4e-4, Range::nonNegative());
      imu.gyro.bias_instability = im->number("gyro_bias_instability", 2.0e-5, Range::nonNegative());
      imu.accel.density = im->number("acc_noise_density", 1.7e-3, Range::nonNegative());
      imu.accel.bias_instability = im->number("acc_bias_instability", 4.0e-4, Range::nonNegative());
      imu.gyro.bias_time_s = imu.accel.bias_time_s = im->number("bias_correlation_time_s", 100.0, Range::positive());
      imu.seed = static_cast<std::uint64_t>(im->integer("seed", 1, 0, kMaxSeed));
      im->finish();
      sc.sensors.imu = imu;
    }
    if (auto de = se->optionalTable("depth")) {
      sensors::DepthSpec depth;
      depth.p_BoS_B = mount(*de);
      depth.rate_hz = rate(*de, 10.0);
      depth.noise_m = de->number("noise_std_m", 0.002, Range::nonNegative());
      depth.surface_z_m = de->number("surface_z_m", 0.0, Range::any());
      depth.seed = static_cast<std::uint64_t>(de->integer("seed", 2, 0, kMaxSeed));
      de->finish();
      sc.sensors.depth = depth;
    }
    se->finish();
  }

  // [control] (docs/physics.md §4.9): a closed-loop controller modulating the gait.
  if (auto co = top.optionalTable("control")) {
    using control::ControllerType;
    control::ControlSpec& c = sc.control;
    const std::string type = co->string("type", "none", {"none", "heading_hold", "pitch_hold", "depth_hold", "external"});
    c.type = type == "heading_hold" ? ControllerType::heading_hold
             : type == "pitch_hold" ? ControllerType::pitch_hold
             : type == "depth_hold" ? ControllerType::depth_hold
             : type == "external"   ? ControllerType::external
                                    : ControllerType::none;
    c.rate_hz = co->number("rate_hz", 100.0, Range::positive());
    if (c.rate_hz * sc.dt_s > 1.0 + 1e-9)
      co->fail("rate_hz", "is " + num(c.rate_hz) + " Hz, faster than the time step allows; expected at most 1 / simulation.dt = " +
                              num(1.0 / sc.dt_s) + " Hz");
    c.ideal_sensors = co->boolean("ideal_sensors", false);
    c.cycle_average = co->boolean("cycle_average", true);
    c.tilt_time_constant_s = co->number("tilt_time_constant_s", c.tilt_time_constant_s, Range::positive());
    // Defaults by controller: output per unit error (amplitude difference per rad, hip bias rad
    // per rad of pitch or per m of depth).
    const bool heading = c.type == ControllerType::heading_hold, depth = c.type == ControllerType::depth_hold;
    c.pid.kp = co->number("kp", heading ? 4.0 : depth ? 1.0 : 8.0, Range::nonNegative());
    c.pid.ki = co->number("ki", heading ? 0.5 : depth ? 0.1 : 1.0, Range::nonNegative());
    c.pid.kd = co->number("kd", 2.0, Range::nonNegative());
    c.pid.output_limit = co->number("output_limit", heading ? 0.3 : 0.3, Range::positive());
    if (depth) {
      c.setpoint_given = co->has("setpoint_m");
      c.setpoint = co->number("setpoint_m", 0.0, Range::any());
    } else if (c.enabled()) {
      c.setpoint_given = co->has("setpoint_deg");
      c.setpoint = co->number("setpoint_deg", 0.0, Range::closed(-180.0, 180.0)) * kDeg;
    }
    control::ModulationLimits& l = c.limits;
    l.amplitude_scale_min = co->number("amplitude_scale_min", l.amplitude_scale_min, Range::open(0.0, 1.0));
    l.amplitude_scale_max = co->number("amplitude_scale_max", l.amplitude_scale_max, Range::closed(1.0, 3.0));
    l.amplitude_scale_rate_per_s = co->number("amplitude_scale_rate_per_s", l.amplitude_scale_rate_per_s, Range::positive());
    l.hip_bias_max_rad = co->number("hip_bias_max_deg", l.hip_bias_max_rad / kDeg, Range::closed(0.0, 45.0)) * kDeg;
    l.hip_bias_min_rad = -l.hip_bias_max_rad;
    l.hip_bias_rate_radps = co->number("hip_bias_rate_degps", l.hip_bias_rate_radps / kDeg, Range::positive()) * kDeg;
    l.phase_offset_max_rad = co->number("phase_offset_max_deg", l.phase_offset_max_rad / kDeg, Range::closed(0.0, 180.0)) * kDeg;
    l.phase_offset_min_rad = -l.phase_offset_max_rad;
    l.phase_offset_rate_radps = co->number("phase_offset_rate_degps", l.phase_offset_rate_radps / kDeg, Range::positive()) * kDeg;
    const double f0 = sc.gait.frequency_hz;
    l.frequency_min_hz = co->number("frequency_min_hz", std::min(l.frequency_min_hz, f0), Range::positive());
    l.frequency_max_hz = co->number("frequency_max_hz", std::max(l.frequency_max_hz, f0), Range::positive());
    if (!(l.frequency_min_hz <= f0 && f0 <= l.frequency_max_hz))
      co->fail("frequency_min_hz", "and frequency_max_hz (" + num(l.frequency_min_hz) + " ... " + num(l.frequency_max_hz) +
                                       " Hz) must contain gait.frequency = " + num(f0) + " Hz");
    l.frequency_rate_hzps = co->number("frequency_rate_hzps", l.frequency_rate_hzps, Range::positive());
    l.filter_hz = co->number("filter_hz", l.filter_hz, Range::positive());
    if (l.filter_hz * sc.dt_s > 0.05)
      co->fail("filter_hz", "is " + num(l.filter_hz) + " Hz: its filter is stepped at simulation.dt = " + num(sc.dt_s) +
                                " s and needs 2 pi filter_hz dt < 0.3; expected at most " + num(0.05 / sc.dt_s) + " Hz");
    // An external controller reads whichever sensors the scene mounts (absent ones are empty).
    if (c.enabled() && c.type != ControllerType::external && !c.ideal_sensors) {
      if (depth && !sc.sensors.depth)
        co->fail("type", "is \"depth_hold\", which reads the depth sensor, but the scene mounts none; add [sensors.depth] or "
                         "set control.ideal_sensors = true");
      if (!depth && !sc.sensors.imu)
        co->fail("type", "is \"" + type + "\", which reads the IMU, but the scene mounts none; add [sensors.imu] or set "
                         "control.ideal_sensors = true");
    }
    co->finish();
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
    sc.theory.limb_drag = th->boolean("limb_drag", true);
    sc.theory.foot_added_mass = th->boolean("foot_added_mass", true);
    sc.theory.munk_moment = th->boolean("munk_moment", true);
    th->finish();
  }

  top.finish();
  checkStepStability(sc, top);
  return sc;
}

Scene loadScene(const std::string& path, const std::vector<Override>& overrides) {
  const std::string text = readText(path, "scene file");
  const std::string dir = fs::path(path).parent_path().string();
  return parseScene(text, path, dir.empty() ? "." : dir, overrides);
}

}  // namespace castor::scene
