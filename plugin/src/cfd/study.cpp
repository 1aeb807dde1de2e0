#include "castor/cfd/study.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "castor/cfd/body_geometry.hpp"
#include "castor/cfd/web_trajectory.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"
#include "castor/core/nearest_name.hpp"
#include "castor/core/number_text.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::cfd {

namespace fs = std::filesystem;

namespace {

std::string lineOf(const toml::node& n) {
  const auto line = n.source().begin.line;
  return line > 0 ? " (line " + std::to_string(line) + ")" : "";
}

// Checked reads from one table of the study (a group, or [defaults] as its fallback), each key
// read once; finish() refuses the keys nobody read.
class Table {
 public:
  Table(std::string file, std::string name, const toml::table* t, const toml::table* defaults)
      : file_(std::move(file)), name_(std::move(name)), t_(t), defaults_(defaults) {}

  const toml::node* get(const std::string& k) {
    read_.insert(k);
    if (const toml::node* n = t_ ? t_->get(k) : nullptr) return n;
    return defaults_ ? defaults_->get(k) : nullptr;
  }
  std::string key(const std::string& k) const { return name_.empty() ? k : name_ + "." + k; }
  [[noreturn]] void fail(const std::string& k, const std::string& what) const { throw InputError(file_, key(k), what); }

  double number(const std::string& k, double fallback, double lo, double hi, bool required = false) {
    const toml::node* n = get(k);
    if (!n) {
      if (required) fail(k, "missing; expected a number in [" + numberText(lo) + ", " + numberText(hi) + "]");
      return fallback;
    }
    return checkNumber(k, *n, lo, hi);
  }
  std::vector<double> numbers(const std::string& k, double lo, double hi, bool required, std::vector<double> fallback = {}) {
    const toml::node* n = get(k);
    if (!n) {
      if (required) fail(k, "missing; expected a list of numbers in [" + numberText(lo) + ", " + numberText(hi) + "]");
      return fallback;
    }
    const toml::array* a = n->as_array();
    if (!a || a->empty()) fail(k, "is not a non-empty list" + lineOf(*n) + "; expected e.g. [0.1, 0.2]");
    std::vector<double> out;
    for (const auto& e : *a) out.push_back(checkNumber(k, e, lo, hi));
    return out;
  }
  int integer(const std::string& k, int fallback, int lo, int hi) {
    const toml::node* n = get(k);
    if (!n) return fallback;
    if (!n->is_integer() || *n->value<int64_t>() < lo || *n->value<int64_t>() > hi)
      fail(k, "is not an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + lineOf(*n));
    return static_cast<int>(*n->value<int64_t>());
  }
  std::vector<int> integers(const std::string& k, std::vector<int> fallback, int lo, int hi) {
    const toml::node* n = get(k);
    if (!n) return fallback;
    const toml::array* a = n->as_array();
    if (!a || a->empty()) fail(k, "is not a non-empty list of integers" + lineOf(*n));
    std::vector<int> out;
    for (const auto& e : *a) {
      if (!e.is_integer() || *e.value<int64_t>() < lo || *e.value<int64_t>() > hi)
        fail(k, "has an entry that is not an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + lineOf(e));
      out.push_back(static_cast<int>(*e.value<int64_t>()));
    }
    return out;
  }
  std::string string(const std::string& k, const std::string& fallback, const std::vector<std::string>& allowed) {
    const toml::node* n = get(k);
    if (!n) return fallback;
    if (!n->is_string()) fail(k, "is not a string" + lineOf(*n));
    const std::string v = *n->value<std::string>();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(k, "is \"" + v + "\"" + lineOf(*n) + "; expected one of " + list);
    }
    return v;
  }
  std::vector<std::string> strings(const std::string& k) {
    const toml::node* n = get(k);
    if (!n) fail(k, "missing; expected a list of names");
    const toml::array* a = n->as_array();
    if (!a || a->empty()) fail(k, "is not a non-empty list of names" + lineOf(*n));
    std::vector<std::string> out;
    for (const auto& e : *a) {
      if (!e.is_string()) fail(k, "has an entry that is not a string" + lineOf(e));
      out.push_back(*e.value<std::string>());
    }
    return out;
  }
  bool has(const std::string& k) const { return (t_ && t_->contains(k)) || (defaults_ && defaults_->contains(k)); }

  /// Refuses keys of the group's table that were not read (the defaults' keys are checked once,
  /// against every group's keys, by the caller).
  void finish() const {
    if (!t_) return;
    for (const auto& [k, v] : *t_) {
      const std::string name(k.str());
      if (read_.count(name)) continue;
      std::vector<std::string> known(read_.begin(), read_.end());
      const auto near = nearestName(name, known, 3);
      fail(name, "is not a key of this table" + lineOf(v) + (near ? "; did you mean '" + *near + "'?" : ""));
    }
  }
  const std::set<std::string>& read() const { return read_; }

 private:
  double checkNumber(const std::string& k, const toml::node& n, double lo, double hi) const {
    if (!n.is_number()) fail(k, "is not a number" + lineOf(n));
    const double v = *n.value<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
      fail(k, "is " + numberText(v) + lineOf(n) + "; expected a number in [" + numberText(lo) + ", " + numberText(hi) + "]");
    return v;
  }

  std::string file_, name_;
  const toml::table* t_;
  const toml::table* defaults_;
  std::set<std::string> read_;
};

// A number in a case id: shortest text, no exponent for ordinary values ("0.2", "7.5", "10000").
std::string idNumber(double v) {
  std::ostringstream s;
  s.precision(6);
  s << std::fixed << v;
  std::string t = s.str();
  t.erase(t.find_last_not_of('0') + 1);
  if (!t.empty() && t.back() == '.') t.pop_back();
  if (t == "-0") t = "0";
  return t;
}

struct Common {
  std::vector<int> levels;
  GridSpec grid;
  FlowModel model = FlowModel::k_omega_sst;
  int max_iterations = 1500;
  double intensity = 0.01, viscosity_ratio = 1.0;
  std::string reference;
  double tolerance = 0.0;
};

Common readCommon(Table& t, const std::string& study_dir, FlowModel default_model) {
  Common c;
  c.levels = t.integers("levels", {1}, 0, 4);
  c.grid.ratio = t.number("grid_ratio", 1.4, 1.3, 2.0);
  c.grid.surface_cells_per_length = t.number("surface_cells_per_length", 64.0, 8.0, 1000.0);
  c.grid.prism_layers = t.integer("prism_layers", 3, 0, 20);
  const std::string model =
      t.string("model", default_model == FlowModel::laminar ? "laminar" : "k_omega_sst", {"laminar", "k_omega_sst"});
  c.model = model == "laminar" ? FlowModel::laminar : FlowModel::k_omega_sst;
  c.max_iterations = t.integer("max_iterations", 1500, 10, 100000);
  c.intensity = t.number("turbulence_intensity", 0.01, 1e-4, 0.5);
  c.viscosity_ratio = t.number("eddy_viscosity_ratio", 1.0, 1e-3, 1e4);
  if (t.has("reference")) {
    const std::string ref = t.string("reference", "", {});
    c.reference = (fs::path(study_dir) / ref).lexically_normal().string();
    if (const std::string why = whyNotRegularFile(c.reference); !why.empty())
      t.fail("reference", "names " + c.reference + ", which " + why);
    c.tolerance = t.number("tolerance", 0.0, 1e-6, 10.0, true);
  }
  return c;
}

CfdCase baseCase(const Common& c, const Study& s, int level) {
  CfdCase k;
  k.density_kgm3 = s.density_kgm3;
  k.kinematic_viscosity_m2ps = s.kinematic_viscosity_m2ps;
  k.model = c.model;
  k.grid = c.grid;
  k.grid.level = level;
  k.max_iterations = c.max_iterations;
  k.turbulence_intensity = c.intensity;
  k.eddy_viscosity_ratio = c.viscosity_ratio;
  return k;
}

// The timing keys every oscillation group shares.
Oscillation readOscillationTiming(Table& t) {
  Oscillation o;
  o.cycles = t.number("cycles", 4.0, 1.5, 100.0);
  o.ramp_cycles = t.number("ramp_cycles", 1.0, 0.0, o.cycles - 1.0);
  o.steps_per_cycle = t.integer("steps_per_cycle", 200, 8, 100000);
  return o;
}

Vec3 hullVelocity(double speed, double incidence, double sideslip) {
  return speed * Vec3(std::cos(incidence) * std::cos(sideslip), std::sin(sideslip), std::sin(incidence) * std::cos(sideslip));
}

}  // namespace

Study loadStudy(const std::string& path) {
  if (const std::string why = whyNotRegularFile(path); !why.empty()) throw InputError(path, "", "the study file " + why);
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, "line " + std::to_string(e.source().begin.line), std::string(e.description()));
  }
  Study s;
  s.path = path;
  s.name = fs::path(path).stem().string();
  const std::string dir = fs::path(path).parent_path().string();
  static const std::set<std::string> kTop = {
      "scene", "defaults", "sphere", "plate", "hull", "hull_oscillation", "plate_oscillation", "web"};
  for (const auto& [k, v] : doc) {
    const std::string name(k.str());
    if (kTop.count(name)) continue;
    const auto near = nearestName(name, std::vector<std::string>(kTop.begin(), kTop.end()), 3);
    throw InputError(path, name, "is not a key of a study file" + lineOf(v) + (near ? "; did you mean '" + *near + "'?" : ""));
  }
  const toml::node* scene_node = doc.get("scene");
  if (!scene_node || !scene_node->is_string())
    throw InputError(path, "scene",
                     "missing; expected the castor scene whose water and robot the cases use, e.g. \"../scenes/beaver.toml\"");
  s.scene_path = (fs::path(dir) / *scene_node->value<std::string>()).lexically_normal().string();
  scene::Scene sc;
  try {
    sc = scene::loadScene(s.scene_path);
  } catch (const InputError& e) {
    throw InputError(e.file(), e.where(), e.detail() + " (the scene of the study " + path + ")");
  }
  s.density_kgm3 = sc.density_kgm3;
  s.kinematic_viscosity_m2ps = sc.kinematic_viscosity_m2ps;
  s.viscosity_defaulted = !sc.key_origins.count("fluid.kinematic_viscosity");
  s.scene_fit = sc.body.cfd;
  s.scene_damping = sc.body.damping;
  s.scene_added_mass = sc.body.added_mass;

  const toml::table* defaults = nullptr;
  if (const toml::node* d = doc.get("defaults")) {
    defaults = d->as_table();
    if (!defaults) throw InputError(path, "defaults", "is not a table" + lineOf(*d));
  }
  std::set<std::string> read_somewhere;
  std::optional<BodyGeometry> hull;
  std::set<std::string> ids;

  auto addCase = [&](CfdCase k, StudyGroup& g) {
    if (!ids.insert(k.id).second) throw InputError(path, g.table, "makes case " + k.id + " again (listed twice?)");
    g.cases.push_back(s.cases.size());
    s.cases.push_back(std::move(k));
  };

  const std::pair<const char*, GroupKind> kinds[] = {{"sphere", GroupKind::sphere},
                                                     {"plate", GroupKind::plate},
                                                     {"hull", GroupKind::hull},
                                                     {"hull_oscillation", GroupKind::hull_oscillation},
                                                     {"plate_oscillation", GroupKind::plate_oscillation},
                                                     {"web", GroupKind::web}};
  for (const auto& [kind_name, kind] : kinds) {
    const toml::node* node = doc.get(kind_name);
    if (!node) continue;
    const toml::array* list = node->as_array();
    if (!list || !list->is_array_of_tables())
      throw InputError(path, kind_name, "is not an array of tables" + lineOf(*node) + "; expected [[" + kind_name + "]] tables");
    for (std::size_t gi = 0; gi < list->size(); ++gi) {
      StudyGroup g;
      g.kind = kind;
      g.table = std::string(kind_name) + "[" + std::to_string(gi) + "]";
      const int group_index = static_cast<int>(s.groups.size());
      Table t(path, g.table, list->get(gi)->as_table(), defaults);
      const bool oscillation = kind == GroupKind::hull_oscillation || kind == GroupKind::plate_oscillation;
      std::vector<double> osc_speeds;
      if (kind == GroupKind::hull_oscillation) osc_speeds = t.numbers("speed", 0.0, 5.0, false, {0.0});
      if (kind == GroupKind::plate_oscillation) osc_speeds = {0.0};  // still water: the added-mass reference's
      const bool still_only = oscillation && osc_speeds.size() == 1 && osc_speeds[0] == 0.0;
      // A web's stroke at Re ~ 5e4 separates at its edges at once: laminar by default, as the plate's.
      const Common c = readCommon(t, dir, still_only || kind == GroupKind::web ? FlowModel::laminar : FlowModel::k_omega_sst);
      g.reference_path = c.reference;
      g.tolerance = c.tolerance;
      if (kind == GroupKind::sphere || kind == GroupKind::plate) {
        BodyGeometry body;
        std::string prefix;
        if (kind == GroupKind::sphere) {
          body = sphereBody(t.number("diameter", 0.0, 1e-4, 100.0, true));
          prefix = "sphere";
        } else {
          const double side = t.number("side", 0.0, 1e-4, 100.0, true);
          const double thick = t.number("thickness", 0.0, 1e-6, side / 5.0, true);
          body = plateBody(side, thick);
          prefix = "plate";
        }
        for (double re : t.numbers("reynolds", 1.0, 1e8, true))
          for (int level : c.levels) {
            CfdCase k = baseCase(c, s, level);
            k.group = group_index;
            k.body = body;
            k.velocity_B = Vec3(re * s.kinematic_viscosity_m2ps / body.reference_length_m, 0.0, 0.0);
            k.id = prefix + "-Re" + idNumber(re) + "-g" + std::to_string(level);
            addCase(std::move(k), g);
          }
      } else if (kind == GroupKind::plate_oscillation) {
        // A rectangular plate heaved normal to itself (along x, its normal) in still water.
        const double width = t.number("width", 0.0, 1e-4, 100.0, true);
        const double length = t.number("length", 0.0, 1e-4, 100.0, true);
        const double thick = t.number("thickness", 0.0, 1e-6, std::min(width, length) / 5.0, true);
        const BodyGeometry body = rectangularPlateBody(width, length, thick);
        const auto amps = t.numbers("amplitude_m", 1e-6, 10.0, true);
        const auto freqs = t.numbers("frequency_hz", 1e-3, 100.0, true);
        const Oscillation o = readOscillationTiming(t);
        for (double amp : amps)
          for (double f : freqs)
            for (int level : c.levels) {
              CfdCase k = baseCase(c, s, level);
              k.group = group_index;
              k.body = body;
              k.oscillation = o;
              k.oscillation->dof = 0;
              k.oscillation->amplitude = amp;
              k.oscillation->frequency_hz = f;
              k.id = "plate-" + idNumber(width * 1000.0) + "x" + idNumber(length * 1000.0) + "x" + idNumber(thick * 1000.0) +
                     "mm-A" + idNumber(amp * 1000.0) + "mm-f" + idNumber(f) + "-g" + std::to_string(level);
              addCase(std::move(k), g);
            }
      } else if (kind == GroupKind::web) {
        // One foot's web carried along a scene's gait, the body held in a stream (web_trajectory.hpp):
        // the study's scene, or the group's own (another gait of the same robot in the same water).
        scene::Scene group_scene;
        std::string gait_scene_path = s.scene_path;
        const bool own_scene = t.has("scene");
        if (own_scene) {
          gait_scene_path = (fs::path(dir) / t.string("scene", "", {})).lexically_normal().string();
          try {
            group_scene = scene::loadScene(gait_scene_path);
          } catch (const InputError& e) {
            throw InputError(e.file(), e.where(), e.detail() + " (the scene of " + g.table + " in the study " + path + ")");
          }
          if (group_scene.density_kgm3 != sc.density_kgm3 || group_scene.kinematic_viscosity_m2ps != sc.kinematic_viscosity_m2ps)
            t.fail("scene", "names " + gait_scene_path + ", whose water (density " + std::to_string(group_scene.density_kgm3) +
                                " kg/m^3, viscosity " + std::to_string(group_scene.kinematic_viscosity_m2ps) +
                                " m^2/s) is not the study scene's; expected the same water");
        }
        const scene::Scene& gs = own_scene ? group_scene : sc;
        g.role = t.string("role", "fit", {"fit", "hold_out"}) == "fit" ? WebRole::fit : WebRole::hold_out;
        const std::string foot_link = t.string("foot", "", {});
        std::size_t foot = gs.feet.size();
        std::vector<std::string> names;
        for (std::size_t i = 0; i < gs.feet.size(); ++i) {
          const std::string& name = gs.robot.links[static_cast<std::size_t>(gs.feet[i].link)].name;
          names.push_back(name);
          if (name == foot_link) foot = i;
        }
        if (foot == gs.feet.size()) {
          std::string feet;
          for (const auto& nm : names) feet += (feet.empty() ? "" : ", ") + nm;
          t.fail("foot", foot_link.empty() ? "missing; expected one of the scene's feet: " + feet
                                           : "is \"" + foot_link + "\"; expected one of the scene's feet: " + feet);
        }
        const scene::FootSpec& web_foot = gs.feet[foot];
        const double length = web_foot.geometry.length_m, width = web_foot.area_extended_m2 / length;
        const double thick = t.number("thickness", 0.0025, 1e-6, std::min(width, length) / 5.0);
        const auto speeds = t.numbers("speed", 0.0, 5.0, true);
        const double period = 1.0 / gs.gait.frequency_hz;
        TabulatedMotion m;
        m.foot = foot_link;
        m.scene_path = gait_scene_path;
        m.foot_index = foot;
        m.period_s = period;
        m.cycles = t.number("cycles", 3.0, 2.0, 100.0);
        m.steps_per_cycle = t.integer("steps_per_cycle", 200, 8, 100000);
        // From the first whole cycle after the gait's start-up ramp by default.
        m.start_s = period * t.number("start_cycle", std::ceil(gs.gait.ramp_cycles) + 1.0, 0.0, 1000.0);
        const std::vector<WebPose> traj = webTrajectory(gs, foot, m.start_s, m.cycles * period, m.steps_per_cycle);
        m.rows = webMotionTable(traj);
        m.centre_B = traj.front().p_BFo_m;
        const BodyGeometry body = placedPlateBody(width, length, thick, traj.front().p_BFo_m, traj.front().R_BF,
                                                  traj.front().p_BHo_m, "castor: the web of " + foot_link);
        for (double u : speeds)
          for (int level : c.levels) {
            CfdCase k = baseCase(c, s, level);
            k.group = group_index;
            k.body = body;
            k.velocity_B = Vec3(u, 0.0, 0.0);
            k.tabulated = m;
            // The study scene's gait keeps its short id; another scene's stem names its gait.
            k.id = "web-" + (own_scene ? fs::path(gait_scene_path).stem().string() + "-" : std::string()) + foot_link + "-u" +
                   idNumber(u) + "-g" + std::to_string(level);
            addCase(std::move(k), g);
          }
      } else {
        if (!hull) {
          hull = hullBody(sc.robot);
          s.hull_mesh = hull->source;
          s.hull_mesh_sha256 = hull->source_sha256;
          s.hull_centre_B = hull->centre_B;
          s.hull_extent_m = hull->extent_m;
        }
        if (kind == GroupKind::hull) {
          const auto speeds = t.numbers("speed", 1e-4, 20.0, true);
          const auto incidences = t.numbers("incidence_deg", -90.0, 90.0, false, {0.0});
          const auto sideslips = t.numbers("sideslip_deg", -90.0, 90.0, false, {0.0});
          if (t.has("gci_speed")) {
            g.gci_speed_mps = t.number("gci_speed", 0.0, 1e-4, 20.0);
            g.gci_tolerance = t.number("gci_tolerance", 0.05, 1e-6, 1.0);
          }
          for (double u : speeds)
            for (double a : incidences)
              for (double b : sideslips)
                for (int level : c.levels) {
                  CfdCase k = baseCase(c, s, level);
                  k.group = group_index;
                  k.body = *hull;
                  k.incidence_rad = a * M_PI / 180.0;
                  k.sideslip_rad = b * M_PI / 180.0;
                  k.velocity_B = hullVelocity(u, k.incidence_rad, k.sideslip_rad);
                  k.id = "hull-u" + idNumber(u) + "-a" + idNumber(a) + "-b" + idNumber(b) + "-g" + std::to_string(level);
                  addCase(std::move(k), g);
                }
        } else {
          const auto dofs = t.strings("dof");
          std::vector<int> dof_index;
          bool rotation = false, translation = false;
          for (const auto& d : dofs) {
            const int i = dofIndex(d);
            if (i < 0) t.fail("dof", "names '" + d + "'; expected surge, sway, heave, roll, pitch or yaw");
            dof_index.push_back(i);
            (i < 3 ? translation : rotation) = true;
          }
          std::vector<double> amp_deg, amp_m;
          if (rotation) amp_deg = t.numbers("amplitude_deg", 1e-3, 45.0, true);
          if (translation) amp_m = t.numbers("amplitude_m", 1e-5, 10.0, true);
          const auto freqs = t.numbers("frequency_hz", 1e-3, 100.0, true);
          const Oscillation o = readOscillationTiming(t);
          for (int dof : dof_index)
            for (double amp : dof < 3 ? amp_m : amp_deg)
              for (double f : freqs)
                for (double u : osc_speeds)
                  for (int level : c.levels) {
                    CfdCase k = baseCase(c, s, level);
                    k.group = group_index;
                    k.body = *hull;
                    k.velocity_B = Vec3(u, 0.0, 0.0);
                    k.oscillation = o;
                    k.oscillation->dof = dof;
                    k.oscillation->amplitude = dof < 3 ? amp : amp * M_PI / 180.0;
                    k.oscillation->frequency_hz = f;
                    k.id = std::string("hull-") + dofName(dof) + "-A" + idNumber(dof < 3 ? amp * 1000.0 : amp) +
                           (dof < 3 ? "mm" : "") + "-f" + idNumber(f) + "-u" + idNumber(u) + "-g" + std::to_string(level);
                    addCase(std::move(k), g);
                  }
        }
      }
      t.finish();
      read_somewhere.insert(t.read().begin(), t.read().end());
      s.groups.push_back(std::move(g));
    }
  }
  if (defaults)
    for (const auto& [k, v] : *defaults) {
      const std::string name(k.str());
      if (read_somewhere.count(name)) continue;
      throw InputError(path, "defaults." + name, "is not a key any group of this study reads" + lineOf(v));
    }
  if (s.cases.empty())
    throw InputError(path, "",
                     "lists no cases; expected [[sphere]], [[plate]], [[hull]], [[hull_oscillation]], [[plate_oscillation]] or "
                     "[[web]] tables");
  return s;
}

const char* dofName(int dof) {
  static const char* kNames[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  return dof >= 0 && dof < 6 ? kNames[dof] : "?";
}

int dofIndex(const std::string& name) {
  for (int i = 0; i < 6; ++i)
    if (name == dofName(i)) return i;
  return -1;
}

}  // namespace castor::cfd
