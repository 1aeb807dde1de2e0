#include "castor/scene/scene_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"
#include "castor/mesh/triangle_mesh.hpp"
#include "castor/scene/load_cache.hpp"
#include "resolved_tree.hpp"
#include "scene_tables.hpp"
#include "toml_section.hpp"

namespace castor::scene {

namespace fs = std::filesystem;
using detail::Section;

namespace {

// toml++ 3.3 recurses once per part of a dotted key or table header ([a.b.c]) and overflows the
// stack at about 40,000 parts; inside an inline table its time and memory grow with the square of
// the parts (measured: 4,000 parts 2.3 s and 135 MB; 50,000 parts passed 6 GB before it was
// stopped). castor's keys have at most 4 parts, so a text with a longer chain of dotted parts is
// refused before toml++ sees it. Returns the line of the first chain longer than kMaxKeyParts, 0
// if none. Strings (one- and multi-line) and comments are skipped; a number such as 1.5 is a
// chain of 2, which is harmless.
constexpr std::size_t kMaxKeyParts = 64;

}  // namespace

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
          if (text[j] == '\\' && c == '"')
            ++j;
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

std::string tomlSyntaxMessage(const std::string& description, const std::string& text, std::size_t line) {
  if (description.find("cannot redefine existing") == std::string::npos) return "TOML syntax error: " + description;
  // The key (or table header) on that line, as written.
  std::size_t at = 0;
  for (std::size_t l = 1; l < line && at != std::string::npos; ++l) {
    at = text.find('\n', at);
    if (at != std::string::npos) ++at;
  }
  std::string row = at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
  const auto eq = row.find('=');
  std::string key = row.find('[') == row.find_first_not_of(" \t") ? row : row.substr(0, eq == std::string::npos ? 0 : eq);
  while (!key.empty() && (key.back() == ' ' || key.back() == '\t' || key.back() == '\r')) key.pop_back();
  key.erase(0, std::min(key.size(), key.find_first_not_of(" \t")));
  if (key.size() > 100) key = key.substr(0, 100) + "...";
  if (key.empty()) return "TOML syntax error: a key is given twice (TOML takes each key once in a table)";
  if (key.front() == '[') return "TOML syntax error: the table " + key + " is given twice (TOML takes each table once)";
  return "TOML syntax error: the key " + key + " is given twice in its table (TOML takes each key once)";
}

namespace {

void refuseOverlongDottedKeys(const std::string& text, const std::string& source_name) {
  if (const std::size_t line = lineOfOverlongDottedKey(text))
    throw InputError(source_name, "line " + std::to_string(line),
                     "a dotted key of more than " + std::to_string(kMaxKeyParts) + " parts; castor's keys have at most 4");
}

// Forgets the sources of `n` and everything under it (a node an override replaces: its memory may
// hold a node made after it).
void forgetSources(const toml::node& n, detail::CopiedSources& sources) {
  sources.erase(&n);
  if (const toml::table* t = n.as_table())
    for (auto&& [k, v] : *t) forgetSources(v, sources);
  else if (const toml::array* a = n.as_array())
    for (const toml::node& e : *a) forgetSources(e, sources);
}

void applyOverride(toml::table& root, const Override& o, const std::string& file, detail::CopiedSources& sources) {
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
      throw InputError("--set " + o.key + "=" + o.value, path,
                       "is not a table in " + file + ", so it has no key '" + parts[i + 1] + "'");
    t = n->as_table();
  }
  toml::table parsed;
  if (lineOfOverlongDottedKey(o.value))
    throw InputError(
        "--set " + o.key + "=" + (o.value.size() > 80 ? o.value.substr(0, 80) + "..." : o.value), o.key,
        "the value has a dotted key of more than " + std::to_string(kMaxKeyParts) + " parts; castor's keys have at most 4");
  try {
    parsed = toml::parse("v = " + o.value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", o.value);  // a bare word: take it as a string
  }
  if (const toml::node* old = t->get(parts.back())) forgetSources(*old, sources);
  t->insert_or_assign(parts.back(), std::move(*parsed.get("v")));
}

}  // namespace

// Keys added since castor's first release to the tables a scene of that release has. A scene
// written for it lacks them and loads with their defaults, which defaultsNote names. A key added
// to one of those tables later goes here too, with a default in docs/scene_keys.md.
constexpr const char* kKeysSinceFirstRelease[] = {
    "analysis.paper_scene",      "robot.initial_velocity", "robot.initial_angular_velocity",
    "hydro.limb_drag",           "hydro.foot_added_mass",  "hydro.foot_added_mass_law",
    "hydro.munk_moment",         "gait.web_phase_lag_deg", "drive.enabled",
    "fluid.kinematic_viscosity",
};

std::size_t Scene::numSteps() const { return static_cast<std::size_t>(std::llround(duration_s / dt_s)); }

KeyOrigin Scene::origin(const std::string& dotted_key) const {
  const auto it = key_origins.find(dotted_key);
  return it != key_origins.end() ? it->second : KeyOrigin{path, dotted_key};
}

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
    throw InputError("--set " + text.substr(0, 80) + "...", "",
                     "a key of more than " + std::to_string(kMaxKeyParts) + " parts; castor's keys have at most 4");
  return o;
}

toml::table detail::parseToml(const std::string& text, const std::string& source_name) {
  refuseOverlongDottedKeys(text, source_name);
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw InputError(source_name, "line " + std::to_string(e.source().begin.line),
                     tomlSyntaxMessage(std::string(e.description()), text, e.source().begin.line));
  }
}

std::string detail::readText(const std::string& path, const std::string& what) {
  // Not a directory, FIFO or device (reading /dev/zero would never end).
  if (const std::string why = whyNotRegularFile(path); !why.empty()) throw InputError(path, "", "the " + what + " " + why);
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {

using detail::parseToml;
using detail::readText;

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
                           std::vector<std::string> chain, std::vector<std::string>& bases_read) {
  toml::node* ext = root.get("extends");
  if (!ext) return root;
  const std::string where = "extends (line " + std::to_string(ext->source().begin.line) + ")";
  if (!ext->is_string()) throw InputError(source_name, where, "expected the path of a base scene as a string");
  const std::string base_path = detail::resolvePath(base_dir, *ext->value<std::string>());
  if (const std::string why = whyNotRegularFile(base_path); !why.empty())
    throw InputError(source_name, where, "the base scene '" + base_path + "' " + why);
  chain.push_back(identity(source_name));
  if (std::find(chain.begin(), chain.end(), identity(base_path)) != chain.end())
    throw InputError(source_name, where,
                     "the base scene '" + base_path + "' extends this one, directly or through others: a cycle");
  if (chain.size() > 16) throw InputError(source_name, where, "scenes extend each other more than 16 deep");
  const std::string dir = fs::path(base_path).parent_path().string();
  bases_read.push_back(base_path);
  toml::table base = resolveExtends(parseToml(readText(base_path, "base scene"), base_path), base_path, dir.empty() ? "." : dir,
                                    chain, bases_read);
  root.erase("extends");
  mergeInto(base, root);
  return base;
}

std::shared_ptr<detail::ResolvedTree> resolveTree(std::string key, const std::string& toml_text, const std::string& source_name,
                                                  const std::string& base_dir) {
  auto t = std::make_shared<detail::ResolvedTree>();
  t->key = std::move(key);
  std::vector<std::string> bases;
  t->root = resolveExtends(parseToml(toml_text, source_name), source_name, base_dir, {}, bases);
  for (const std::string& b : bases) t->base_stamps.emplace_back(b, mesh::fileStamp(b));
  return t;
}

// Records, for every node of `copy`, the node of `from` it copies (toml++'s copies drop sources).
void recordSources(const toml::node& from, const toml::node& copy, detail::CopiedSources& sources) {
  sources.emplace(&copy, &from);
  if (const toml::table* t = from.as_table()) {
    const toml::table& c = *copy.as_table();
    for (auto&& [k, v] : *t) recordSources(v, *c.get(k.str()), sources);
  } else if (const toml::array* a = from.as_array()) {
    const toml::array& c = *copy.as_array();
    for (std::size_t i = 0; i < a->size(); ++i) recordSources(*a->get(i), *c.get(i), sources);
  }
}

// The scene from `root` (the resolved tree, or a copy of a kept one whose sources are in
// `sources`), with the overrides applied to it.
Scene parseResolved(toml::table& root, detail::CopiedSources& sources, const std::string& source_name,
                    const std::string& base_dir, const std::vector<std::string>& bases, const std::vector<Override>& overrides,
                    LoadCache& cache) {
  detail::Source src;
  src.file = source_name;
  src.copied = &sources;
  for (const Override& o : overrides) {
    applyOverride(root, o, source_name, sources);
    src.overridden.insert(o.key);
    src.overrides.emplace_back(o.key, o.value);
  }
  Scene sc;
  sc.path = source_name;
  if (whyNotRegularFile(source_name).empty()) sc.input_files.push_back(source_name);
  sc.input_files.insert(sc.input_files.end(), bases.begin(), bases.end());
  {
    std::ostringstream js;
    js << toml::json_formatter{root};
    sc.as_run_json = js.str();
  }
  Section top(&root, "", &src);
  const detail::ScenePaths paths{source_name, base_dir, &sc.input_files, &cache};

  // In this order: a table's checks may use what the tables before it gave.
  detail::parseSimulation(top, sc);
  detail::parseAnalysis(top, sc);
  detail::parseOutput(top, sc);
  detail::parseRobot(top, sc, paths);
  detail::parseFluid(top, sc);
  detail::parseHydro(top, sc);
  detail::parseGait(top, sc);
  const std::string hull_coefficients = detail::takeHullCoefficients(root, top, sc, paths);
  sc.body = detail::parseBody(top);
  sc.body.coefficients_file = hull_coefficients;
  sc.feet = detail::parseFeet(top, sc, paths);
  sc.limb_drag_segments = detail::parseLimbDrag(top, sc);
  sc.link_buoyancy = detail::parseLinks(top, sc, paths);
  detail::parseBallast(top, sc, paths);
  sc.drive = detail::parseDrive(top, sc.drive);
  sc.limits = detail::parseLimits(top, sc.limits);
  sc.render = detail::parseRender(top, sc.render, sc.duration_s);
  sc.sensors = detail::parseSensors(top, sc, paths);
  sc.control = detail::parseControl(top, sc);
  sc.theory = detail::parseTheory(top, sc.theory, sc.sample_rate_hz, sc.control.enabled());
  top.finish();
  sc.key_origins = std::move(src.origins);
  sc.defaults_taken = std::move(src.defaults);
  return sc;
}

}  // namespace

Scene parseScene(const std::string& toml_text, const std::string& source_name, const std::string& base_dir,
                 const std::vector<Override>& overrides) {
  // The tree is this load's own: the overrides go into it, its nodes keep their sources. The
  // cache lives for this load only, so a mesh two checks read is read once.
  LoadCache once;
  std::vector<std::string> bases;
  toml::table root = resolveExtends(parseToml(toml_text, source_name), source_name, base_dir, {}, bases);
  detail::CopiedSources none;
  return parseResolved(root, none, source_name, base_dir, bases, overrides, once);
}

Scene parseScene(const std::string& toml_text, const std::string& source_name, const std::string& base_dir,
                 const std::vector<Override>& overrides, LoadCache& cache) {
  std::string key = source_name + '\0' + base_dir + '\0' + toml_text;
  std::shared_ptr<const detail::ResolvedTree> tree = cache.tree(key);
  if (!tree) {
    tree = resolveTree(std::move(key), toml_text, source_name, base_dir);
    cache.keep(tree);
  }
  // The kept tree is shared and never changed: this load's overrides go into a copy, whose nodes
  // point back into it (`tree` holds it for the load).
  toml::table root = tree->root;
  detail::CopiedSources sources;
  recordSources(tree->root, root, sources);
  std::vector<std::string> bases;
  for (const auto& [base, stamp] : tree->base_stamps) bases.push_back(base);
  return parseResolved(root, sources, source_name, base_dir, bases, overrides, cache);
}

std::string defaultsNote(const Scene& sc) {
  std::string list;
  for (const auto& [k, v] : sc.defaults_taken)
    if (std::find(std::begin(kKeysSinceFirstRelease), std::end(kKeysSinceFirstRelease), k) != std::end(kKeysSinceFirstRelease))
      list += (list.empty() ? "" : ", ") + k + " = " + v;
  if (list.empty()) return "";
  return sc.path + ": keys added since castor's first release took their defaults (docs/scene_keys.md): " + list;
}

std::string ignoredKeysNote(const Scene& sc) {
  if (sc.ignored_keys.empty()) return "";
  std::string list;
  for (const std::string& k : sc.ignored_keys) list += (list.empty() ? "" : ", ") + k;
  return sc.path + ": deprecated keys, ignored (docs/scene_keys.md): " + list +
         "; the limbs' drag is integrated exactly along each segment (docs/physics.md §4.6)";
}

Scene loadScene(const std::string& path, const std::vector<Override>& overrides) {
  const std::string text = readText(path, "scene file");
  const std::string dir = fs::path(path).parent_path().string();
  return parseScene(text, path, dir.empty() ? "." : dir, overrides);
}

Scene loadScene(const std::string& path, const std::vector<Override>& overrides, LoadCache& cache) {
  const std::string text = readText(path, "scene file");
  const std::string dir = fs::path(path).parent_path().string();
  return parseScene(text, path, dir.empty() ? "." : dir, overrides, cache);
}

LoadCache::LoadCache() = default;
LoadCache::~LoadCache() = default;

std::shared_ptr<const detail::ResolvedTree> LoadCache::tree(const std::string& key) {
  std::shared_ptr<const detail::ResolvedTree> t;
  {
    std::lock_guard<std::mutex> lock(trees_mutex_);
    const auto it = std::find_if(trees_.begin(), trees_.end(), [&](const auto& k) { return k->key == key; });
    if (it == trees_.end()) return nullptr;
    t = *it;
  }
  for (const auto& [path, stamp] : t->base_stamps)
    if (mesh::fileStamp(path) != stamp) return nullptr;
  return t;
}

void LoadCache::keep(std::shared_ptr<const detail::ResolvedTree> tree) {
  std::lock_guard<std::mutex> lock(trees_mutex_);
  trees_.erase(std::remove_if(trees_.begin(), trees_.end(), [&](const auto& k) { return k->key == tree->key; }), trees_.end());
  if (trees_.size() >= kKeptTrees) trees_.erase(trees_.begin());
  trees_.push_back(std::move(tree));
}

}  // namespace castor::scene
