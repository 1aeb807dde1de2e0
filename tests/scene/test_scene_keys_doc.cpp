// Tests for plugin/src/scene (scene_loader.cpp, scene_tables_*.cpp, scene_bounds.hpp) against
// docs/scene_keys.md: every key the loader reads is on the page and every key on the page is
// read; each default on the page is the one the loader takes (Scene::defaults_taken); each value
// just past a bound on the page is refused, naming the key and the page's range.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::scene {
namespace {

const std::string kRoot = CASTOR_SOURCE_DIR;
const std::string kScenes = kRoot + "/scenes/";

struct DocRow {
  std::string key, unit, default_text, range;
  int line = 0;
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// "| `key` | unit | default | range | why |" rows; a code span of the default or range is unwrapped.
std::vector<DocRow> docRows() {
  std::ifstream in(kRoot + "/docs/scene_keys.md");
  std::vector<DocRow> rows;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string c; std::getline(ss, c, '|');) cells.push_back(trim(c));
    if (cells.size() < 5) continue;
    auto unquote = [](const std::string& c) {
      return c.size() >= 2 && c.front() == '`' && c.back() == '`' ? c.substr(1, c.size() - 2) : c;
    };
    rows.push_back({unquote(cells[0]), cells[1], cells[2], unquote(cells[3]), n});
  }
  return rows;
}

// The documented name of a key: the link, joint and leg names of a keyed table as placeholders.
std::string docName(const std::string& key) {
  static const std::vector<std::pair<std::regex, std::string>> kPlaceholders = {
      {std::regex(R"(^(feet|limb_drag|links)\.[^.]+\.)"), "$1.<link>."},
      {std::regex(R"(^gait\.joints\.[^.]+\.)"), "gait.joints.<joint>."},
      {std::regex(R"(^gait\.legs\.[^.]+\.)"), "gait.legs.<leg>."},
  };
  std::string k = key;
  for (const auto& [re, by] : kPlaceholders) k = std::regex_replace(k, re, by);
  return k;
}

Scene load(const std::string& scene, const std::vector<std::string>& sets) {
  std::vector<Override> o;
  for (const auto& s : sets) o.push_back(parseOverride(s));
  return loadScene(scene, o);
}

// Scenes that between them read every key the loader knows.
std::vector<Scene> everyTable() {
  const std::string turtle = kRoot + "/tests/corpus/scenes/turtle.toml";
  return {
      load(kScenes + "alternate.toml",
           {"render.stills=[1.0]", "theory.max_dt=0.005", "feet.right_foot.coefficients={model=\"constant\", cd=1.0, cl=0.5}",
            "fluid.current_gust={amplitude=[0.1, 0.0, 0.0], frequency=0.5}",
            "fluid.current_pulse={velocity=[0.0, 0.1, 0.0], start_s=1.0, duration_s=2.0}",
            "links.left_thigh={volume=0.0001, centre_of_buoyancy=[0.0, 0.0, -0.05]}", "limb_drag.left_thigh.strips=4"}),
      load(kScenes + "alternate.toml", {"control.type=pitch_hold", "control.setpoint_deg=2.0"}),
      load(kScenes + "alternate.toml", {"control.type=depth_hold", "control.setpoint_m=-0.5"}),
      load(kScenes + "phase_offset.toml", {}),
      load(kScenes + "alternate.toml", {"body.coefficients=\"" + kRoot + "/data/cfd/results/hull/hull_coefficients.toml\""}),
      load(turtle, {}),
  };
}

std::set<std::string> documentedKeys() {
  std::set<std::string> keys;
  for (const DocRow& r : docRows()) keys.insert(r.key);
  return keys;
}

TEST(SceneKeysDoc, EveryKeyTheLoaderReadsIsDocumentedAndEveryDocumentedKeyIsRead) {
  const std::set<std::string> documented = documentedKeys();
  ASSERT_GT(documented.size(), 100u);
  std::set<std::string> read;
  for (const Scene& sc : everyTable()) {
    for (const auto& [k, origin] : sc.key_origins) read.insert(k);
    for (const auto& [k, v] : sc.defaults_taken) read.insert(k);
  }
  // A table's own key (feet.left_foot) is read too; the page lists the keys inside.
  std::set<std::string> leaves;
  for (const std::string& k : read) {
    const auto next = read.upper_bound(k + ".");
    const bool table = next != read.end() && next->rfind(k + ".", 0) == 0;
    if (!table) leaves.insert(docName(k));
  }
  for (const std::string& k : leaves)
    EXPECT_TRUE(documented.count(k)) << k << " is read by the loader but not in docs/scene_keys.md";
  for (const std::string& k : documented) EXPECT_TRUE(leaves.count(k)) << k << " is in docs/scene_keys.md but no scene read it";
}

// TOML text of a JSON object (the loader's Scene::as_run_json): tables as [headers], the rest inline.
void toToml(const nlohmann::json& j, const std::string& prefix, std::ostringstream& out) {
  std::vector<std::pair<std::string, const nlohmann::json*>> tables;
  auto inlineValue = [](const nlohmann::json& v, auto&& self) -> std::string {
    if (v.is_object()) {
      std::string s = "{";
      for (const auto& [k, e] : v.items()) s += (s.size() > 1 ? ", " : "") + ("\"" + k + "\" = ") + self(e, self);
      return s + "}";
    }
    if (v.is_array()) {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + self(v[i], self);
      return s + "]";
    }
    if (v.is_number_float()) {
      std::ostringstream f;
      f.precision(17);
      f << v.get<double>();
      std::string t = f.str();
      if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
      return t;
    }
    return v.dump();
  };
  for (const auto& [k, v] : j.items()) {
    if (v.is_object()) {
      tables.emplace_back(k, &v);
      continue;
    }
    out << "\"" << k << "\" = " << inlineValue(v, inlineValue) << "\n";
  }
  for (const auto& [k, v] : tables) {
    const std::string name = prefix.empty() ? "\"" + k + "\"" : prefix + ".\"" + k + "\"";
    out << "[" << name << "]\n";
    toToml(*v, name, out);
  }
}

// The shipped scene with every key that has a default removed from its tables (and the optional
// tables added with their required keys alone): what it takes is what the page says.
TEST(SceneKeysDoc, TheDefaultsAreThoseOnThePage) {
  const Scene full = load(kScenes + "alternate.toml", {"control.type=pitch_hold", "theory={}", "render={}",
                                                       "fluid.current_gust={amplitude=[0.1, 0.0, 0.0], frequency=0.5}",
                                                       "fluid.current_pulse={velocity=[0.0, 0.1, 0.0], start_s=1.0, "
                                                       "duration_s=2.0}"});
  nlohmann::json tree = nlohmann::json::parse(full.as_run_json);
  std::map<std::string, DocRow> rows;
  for (const DocRow& r : docRows()) rows[r.key] = r;
  auto hasDefault = [&](const std::string& doc_key) {
    const auto it = rows.find(doc_key);
    return it != rows.end() && it->second.default_text != "required" && it->second.default_text != "—";
  };
  // Remove every key with a default, depth first.
  std::function<void(nlohmann::json&, const std::string&)> strip = [&](nlohmann::json& t, const std::string& prefix) {
    std::vector<std::string> drop;
    for (auto& [k, v] : t.items()) {
      const std::string key = prefix.empty() ? k : prefix + "." + k;
      if (v.is_object() && !hasDefault(docName(key)))
        strip(v, key);
      else if (hasDefault(docName(key)))
        drop.push_back(k);
    }
    for (const auto& k : drop) t.erase(k);
  };
  strip(tree, "");
  tree.erase("extends");
  std::ostringstream text;
  toToml(tree, "", text);
  const Scene minimal = parseScene(text.str(), kScenes + "minimal.toml", kScenes);

  std::map<std::string, std::string> taken;
  for (const auto& [k, v] : minimal.defaults_taken) taken[docName(k)] = v;
  std::size_t compared = 0;
  for (const auto& [key, r] : rows) {
    if (!hasDefault(key)) continue;
    const auto it = taken.find(key);
    ASSERT_NE(it, taken.end()) << key << " (docs/scene_keys.md line " << r.line << ") has a default on the page, but the "
                               << "loader took none for it in\n"
                               << text.str();
    const bool literal = r.default_text.size() > 2 && r.default_text.front() == '`' && r.default_text.back() == '`' &&
                         r.default_text.find('`', 1) == r.default_text.size() - 1;
    if (literal) {
      EXPECT_EQ(it->second, r.default_text.substr(1, r.default_text.size() - 2))
          << key << " (docs/scene_keys.md line " << r.line << ")";
      ++compared;
    }
  }
  EXPECT_GT(compared, 60u);
}

// A value just past an end: the end itself where it is excluded, else a thousandth beyond it.
double pastEnd(double end, bool upper, bool inclusive) {
  if (!inclusive) return end;
  const double step = end != 0.0 ? std::abs(end) * 1e-3 : 1e-3;
  return upper ? end + step : end - step;
}

// What a key needs beside it to be read at all: its table's other required keys.
std::vector<std::string> companions(const std::string& doc_key) {
  if (doc_key.rfind("control.", 0) == 0)
    return {doc_key == "control.setpoint_m" ? "control.type=depth_hold" : "control.type=pitch_hold"};
  if (doc_key == "gait.phase_offset_deg") return {"gait.type=phase_offset"};
  if (doc_key.rfind("fluid.current_gust.", 0) == 0) return {"fluid.current_gust={amplitude=[0.1, 0.0, 0.0], frequency=0.5}"};
  if (doc_key.rfind("fluid.current_pulse.", 0) == 0)
    return {"fluid.current_pulse={velocity=[0.0, 0.1, 0.0], start_s=1.0, duration_s=2.0}"};
  if (doc_key.rfind("feet.<link>.coefficients.", 0) == 0)
    return {"feet.left_foot.coefficients={model=\"constant\", cd=1.0, cl=0.5}"};
  if (doc_key == "links.<link>.volume" || doc_key == "links.<link>.centre_of_buoyancy")
    return {"links.left_thigh={volume=0.0001, centre_of_buoyancy=[0.0, 0.0, -0.05]}"};
  return {};
}

std::string concrete(const std::string& doc_key) {
  std::string k = doc_key;
  for (const auto& [ph, name] :
       std::vector<std::pair<std::string, std::string>>{{"feet.<link>.", "feet.left_foot."},
                                                        {"limb_drag.<link>.", "limb_drag.left_thigh."},
                                                        {"links.<link>.", "links.left_thigh."},
                                                        {"gait.joints.<joint>.", "gait.joints.left_knee."},
                                                        {"gait.legs.<leg>.", "gait.legs.front_left."}})
    if (k.rfind(ph, 0) == 0) k = name + k.substr(ph.size());
  return k;
}

TEST(SceneKeysDoc, AValueJustPastABoundIsRefusedNamingTheKeyAndTheRange) {
  const std::regex range(R"(^([\[(])(-?[0-9.e+-]+), (-?[0-9.e+-]+)([\])])$)");
  const std::string turtle = kRoot + "/tests/corpus/scenes/turtle.toml";
  const nlohmann::json shipped = nlohmann::json::parse(load(kScenes + "alternate.toml", {}).as_run_json);
  std::size_t checked = 0;
  for (const DocRow& r : docRows()) {
    std::smatch m;
    if (!std::regex_match(r.range, m, range)) {
      EXPECT_TRUE(r.range.empty()) << r.key << ": range '" << r.range << "' (docs/scene_keys.md line " << r.line << ")";
      continue;
    }
    const std::string key = concrete(r.key);
    const std::string scene = r.key.rfind("gait.legs.", 0) == 0 ? turtle : kScenes + "alternate.toml";
    // An array key gets every item set to the value.
    std::size_t items = 0;
    {
      const nlohmann::json* at = &shipped;
      std::stringstream ks(key);
      for (std::string part; std::getline(ks, part, '.') && at;) at = at->contains(part) ? &(*at)[part] : nullptr;
      if (at && at->is_array()) items = at->size();
      if (!at && (r.unit == "m" || r.unit == "rad" || r.unit == "m/s") &&
          (key.find("position") != std::string::npos || key.find("rpy") != std::string::npos ||
           key.find("amplitude") != std::string::npos || key.find("velocity") != std::string::npos))
        items = 3;
    }
    for (const bool upper : {false, true}) {
      const double end = std::stod(m[upper ? 3 : 2]);
      const bool inclusive = (upper ? m[4] : m[1]) == (upper ? "]" : "[");
      const double v = pastEnd(end, upper, inclusive);
      std::ostringstream value;
      value.precision(17);
      if (items) {
        value << "[";
        for (std::size_t i = 0; i < items; ++i) value << (i ? ", " : "") << v << (std::floor(v) == v ? ".0" : "");
        value << "]";
      } else {
        const bool integer = r.range.find('.') == std::string::npos && r.range.find('e') == std::string::npos &&
                             (key.find("seed") != std::string::npos || key.find("blade_elements") != std::string::npos ||
                              key.find("strips") != std::string::npos || key.rfind("render.", 0) == 0);
        if (integer)
          value << static_cast<long long>(upper ? end + 1 : end - 1);
        else
          value << v << (std::floor(v) == v && std::abs(v) < 1e15 ? ".0" : "");
      }
      std::vector<std::string> sets = companions(r.key);
      sets.push_back(key + "=" + value.str());
      try {
        load(scene, sets);
        ADD_FAILURE() << key << " = " << value.str() << " was accepted; docs/scene_keys.md line " << r.line << " says "
                      << r.range;
      } catch (const InputError& e) {
        EXPECT_NE(e.where().find(key), std::string::npos) << key << " = " << value.str() << ": " << e.what();
        EXPECT_NE(e.detail().find(r.range), std::string::npos)
            << key << " = " << value.str() << ": the message does not give the page's range " << r.range << ": " << e.what();
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 150u);
}

}  // namespace
}  // namespace castor::scene
