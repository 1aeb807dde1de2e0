#include "castor/app/sweep_spec.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <exception>
#include <fstream>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <unordered_map>
#include <random>
#include <set>
#include <sstream>
#include <thread>
#include <toml++/toml.h>
#include <unistd.h>

#include "castor/app/provenance.hpp"
#include "castor/app/run.hpp"
#include "castor/app/run_length.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"
#include "castor/io/sha256.hpp"
#include "castor/mesh/triangle_mesh.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::app {

namespace fs = std::filesystem;

namespace {

std::string lineOf(const toml::node& n) {
  const auto line = n.source().begin.line;
  return line > 0 ? " (line " + std::to_string(line) + ")" : "";
}

std::string quoteTomlString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// A grid value as the TOML text --set takes: numbers in their shortest exact form, strings quoted.
std::string valueText(const toml::node& n, const std::string& file, const std::string& key) {
  if (auto i = n.as_integer()) return std::to_string(i->get());
  if (auto d = n.as_floating_point()) {
    if (!std::isfinite(d->get()))
      throw InputError(file, key, "has a value that is not finite" + lineOf(n) + "; expected finite numbers");
    return tomlNumber(d->get());
  }
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  if (auto s = n.as_string()) return quoteTomlString(s->get());
  if (auto a = n.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) out += (k ? "," : "") + valueText(*a->get(k), file, key);
    return out + "]";
  }
  throw InputError(file, key,
                   "has a value that is a table" + lineOf(n) + "; expected numbers, strings, booleans or arrays of them");
}

void checkKey(const std::string& key, const std::string& file, const std::string& where, const toml::node& n) {
  try {
    scene::parseOverride(key + "=0");
  } catch (const InputError& e) {
    throw InputError(file, where, "names '" + key + "'" + lineOf(n) + ", which is not a scene key: " + e.detail());
  }
}

std::vector<std::string> keyList(const toml::table& t, const std::string& file, const std::string& where) {
  const toml::node* k = t.get("keys");
  const toml::array* a = k ? k->as_array() : nullptr;
  if (!a || a->empty())
    throw InputError(file, where + ".keys", "must be a non-empty list of dotted scene keys" + (k ? lineOf(*k) : lineOf(t)));
  std::vector<std::string> keys;
  for (const auto& e : *a) {
    if (!e.is_string())
      throw InputError(file, where + ".keys", "has an entry that is not a string" + lineOf(e) + "; expected dotted scene keys");
    keys.push_back(*e.value<std::string>());
    checkKey(keys.back(), file, where + ".keys", e);
  }
  return keys;
}

void refuseUnknown(const toml::table& t, const std::set<std::string>& known, const std::string& file, const std::string& prefix) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (!known.count(key)) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      throw InputError(file, prefix + key, "is not a sweep key" + lineOf(v) + "; expected one of " + list);
    }
  }
}

// A grid entry: `key = [values]`, `name = {keys = [...], values = [...]}`, or a table of either.
void readGrid(const toml::table& t, const std::string& prefix, const std::string& file, std::vector<SweepParameter>& out) {
  for (const auto& [k, v] : t) {
    const std::string name = prefix + std::string(k.str());
    const std::string where = "grid." + name;
    SweepParameter p;
    p.name = name;
    const toml::array* values = v.as_array();
    if (const toml::table* sub = v.as_table()) {
      if (!sub->contains("keys")) {
        readGrid(*sub, name + ".", file, out);
        continue;
      }
      refuseUnknown(*sub, {"keys", "values"}, file, where + ".");
      p.keys = keyList(*sub, file, where);
      const toml::node* vn = sub->get("values");
      values = vn ? vn->as_array() : nullptr;
      if (!values)
        throw InputError(file, where + ".values", "is missing or not a list" + lineOf(v) + "; expected the values to sweep");
    } else if (values) {
      checkKey(name, file, where, v);
      p.keys = {name};
    } else {
      throw InputError(file, where, "is not a list" + lineOf(v) + "; expected a list of values, e.g. [0.8, 1.0, 1.2]");
    }
    if (values->empty()) throw InputError(file, where, "is an empty list" + lineOf(v) + "; expected at least one value");
    std::set<std::string> seen;
    for (const auto& e : *values) {
      p.values.push_back(valueText(e, file, where));
      if (!seen.insert(p.values.back()).second)
        throw InputError(file, where, "lists " + p.values.back() + " twice" + lineOf(e) + "; expected distinct values");
    }
    out.push_back(p);
  }
}

// [set]: scene keys every run sets to one value (dotted keys, or nested tables of them).
void readFixed(const toml::table& t, const std::string& prefix, const std::string& file,
               std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [k, v] : t) {
    const std::string name = prefix + std::string(k.str());
    if (const toml::table* sub = v.as_table()) {
      readFixed(*sub, name + ".", file, out);
      continue;
    }
    checkKey(name, file, "set." + name, v);
    out.emplace_back(name, valueText(v, file, "set." + name));
  }
}

double rangeEnd(const toml::node& n, const std::string& file, const std::string& where) {
  const auto d = n.value<double>();
  if (!d || !std::isfinite(*d) || n.is_boolean())
    throw InputError(file, where, "has an end that is not a finite number" + lineOf(n) + "; expected [low, high]");
  return *d;
}

void readRanges(const toml::table& t, const std::string& prefix, const std::string& file, std::vector<SweepParameter>& out) {
  for (const auto& [k, v] : t) {
    const std::string name = prefix + std::string(k.str());
    const std::string where = "sample.ranges." + name;
    SweepParameter p;
    p.name = name;
    const toml::array* range = v.as_array();
    if (const toml::table* sub = v.as_table()) {
      if (!sub->contains("keys")) {
        readRanges(*sub, name + ".", file, out);
        continue;
      }
      refuseUnknown(*sub, {"keys", "range"}, file, where + ".");
      p.keys = keyList(*sub, file, where);
      const toml::node* rn = sub->get("range");
      range = rn ? rn->as_array() : nullptr;
      if (!range) throw InputError(file, where + ".range", "is missing or not a list" + lineOf(v) + "; expected [low, high]");
    } else if (range) {
      checkKey(name, file, where, v);
      p.keys = {name};
    } else {
      throw InputError(file, where, "is not a range" + lineOf(v) + "; expected [low, high]");
    }
    if (range->size() != 2)
      throw InputError(file, where, "has " + std::to_string(range->size()) + " entries" + lineOf(v) + "; expected [low, high]");
    p.low = rangeEnd(*range->get(0), file, where);
    p.high = rangeEnd(*range->get(1), file, where);
    if (!(p.low < p.high))
      throw InputError(file, where,
                       "is [" + tomlNumber(p.low) + ", " + tomlNumber(p.high) + "]" + lineOf(v) + "; expected low < high");
    out.push_back(p);
  }
}

std::string shellQuote(const std::string& s) {
  if (!s.empty() &&
      s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._=+-/:,@%") == std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Uniform in [0, 1) from 53 bits: the same numbers on every platform (std::uniform_real_distribution
// is not specified exactly).
double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

// The sample's points, point i's parameter p at [i * parameters + p]. Seeded and sequential: the
// same design on every platform (and the same as when the points were kept as text).
std::vector<double> samplePoints(const SweepSpec& spec) {
  const std::size_t n = spec.sample_count, np = spec.sample.size();
  std::vector<double> points(n * np);
  if (np == 0) return points;
  std::mt19937_64 g(spec.sample_seed);
  std::vector<std::size_t> stratum(n);
  for (std::size_t p = 0; p < np; ++p) {
    const SweepParameter& par = spec.sample[p];
    for (std::size_t i = 0; i < n; ++i) stratum[i] = i;
    if (spec.sample_method == "latin_hypercube")
      for (std::size_t i = n; i-- > 1;) std::swap(stratum[i], stratum[g() % (i + 1)]);
    for (std::size_t i = 0; i < n; ++i) {
      const double u = spec.sample_method == "latin_hypercube"
                           ? (static_cast<double>(stratum[i]) + unit(g)) / static_cast<double>(n)
                           : unit(g);
      points[i * np + p] = par.low + u * (par.high - par.low);
    }
  }
  return points;
}

}  // namespace

std::string tomlNumber(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a TOML float
  return s;
}

std::string SweepRun::setList() const {
  std::string s;
  for (const auto& [k, v] : sets) s += (s.empty() ? "" : " ") + std::string("--set ") + shellQuote(k + "=" + v);
  return s;
}

SweepSpec loadSweepSpec(const std::string& path) {
  const std::string why = whyNotRegularFile(path);
  if (!why.empty()) throw InputError(path, "", "the sweep file " + why);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the sweep file");
  std::stringstream text;
  text << in.rdbuf();
  return parseSweepSpec(text.str(), path);
}

SweepSpec parseSweepSpec(const std::string& text, const std::string& path) {
  // Refused before toml++ sees it, as a scene's (scene_loader.hpp).
  if (const std::size_t line = scene::lineOfOverlongDottedKey(text))
    throw InputError(path, "line " + std::to_string(line), "a dotted key of more than 64 parts; a sweep's keys have at most 5");
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, "line " + std::to_string(e.source().begin.line),
                     scene::tomlSyntaxMessage(std::string(e.description()), text, e.source().begin.line));
  }
  refuseUnknown(root, {"scene", "simulators", "keep", "grid", "sample", "set"}, path, "");
  SweepSpec spec;
  spec.path = path;

  const toml::node* scene = root.get("scene");
  if (!scene || !scene->is_string())
    throw InputError(path, "scene", "is missing or not a string; expected the scene file, relative to the sweep file");
  const fs::path dir = fs::path(path).parent_path();
  spec.scene_path = (dir / *scene->value<std::string>()).lexically_normal().string();
  const std::string scene_why = whyNotRegularFile(spec.scene_path);
  if (!scene_why.empty()) throw InputError(path, "scene", "names " + spec.scene_path + ", which " + scene_why + lineOf(*scene));

  auto choice = [&](const char* key, const std::string& fallback, const std::vector<std::string>& allowed) {
    const toml::node* n = root.get(key);
    if (!n) return fallback;
    const auto s = n->value<std::string>();
    if (!n->is_string() || std::find(allowed.begin(), allowed.end(), *s) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
      throw InputError(
          path, key,
          "is " + (n->is_string() ? "\"" + *s + "\"" : std::string("not a string")) + lineOf(*n) + "; expected one of " + list);
    }
    return *s;
  };
  const std::string sims = choice("simulators", "both", {"reference", "theory", "both"});
  spec.simulators = sims == "reference" ? SweepSimulators::reference
                    : sims == "theory"  ? SweepSimulators::theory
                                        : SweepSimulators::both;
  spec.keep_all = choice("keep", "summary", {"summary", "all"}) == "all";

  if (const toml::node* g = root.get("grid")) {
    if (!g->is_table())
      throw InputError(path, "grid", "is not a table" + lineOf(*g) + "; expected [grid] with scene keys and their values");
    readGrid(*g->as_table(), "", path, spec.grid);
    if (spec.grid.empty())
      throw InputError(path, "grid", "is empty" + lineOf(*g) + "; expected at least one scene key and its values");
  }
  if (const toml::node* sn = root.get("sample")) {
    const toml::table* s = sn->as_table();
    if (!s)
      throw InputError(path, "sample",
                       "is not a table" + lineOf(*sn) + "; expected [sample] with method, count, seed and ranges");
    refuseUnknown(*s, {"method", "count", "seed", "ranges"}, path, "sample.");
    const toml::node* m = s->get("method");
    const auto ms = m ? m->value<std::string>() : std::nullopt;
    if (!m || !m->is_string() || (*ms != "random" && *ms != "latin_hypercube"))
      throw InputError(path, "sample.method",
                       (m ? "is not \"random\" or \"latin_hypercube\"" + lineOf(*m) : std::string("is missing")) +
                           "; expected \"random\" or \"latin_hypercube\"");
    spec.sample_method = *ms;
    auto positiveInt = [&](const char* key, std::int64_t min) {
      const toml::node* n = s->get(key);
      if (!n || !n->is_integer() || n->as_integer()->get() < min)
        throw InputError(path, std::string("sample.") + key,
                         (n ? "is not an integer >= " + std::to_string(min) + lineOf(*n) : std::string("is missing")) +
                             "; expected an integer >= " + std::to_string(min));
      return n->as_integer()->get();
    };
    spec.sample_count = static_cast<std::size_t>(positiveInt("count", 1));
    if (spec.sample_count > kMaxSweepRuns)
      throw InputError(path, "sample.count",
                       "is " + std::to_string(spec.sample_count) + lineOf(*s->get("count")) + "; expected at most " +
                           std::to_string(kMaxSweepRuns) + " runs in one sweep (split a larger study into several sweeps)");
    spec.sample_seed = static_cast<std::uint64_t>(positiveInt("seed", 0));
    const toml::node* r = s->get("ranges");
    if (!r || !r->is_table() || r->as_table()->empty())
      throw InputError(path, "sample.ranges", "is missing or empty; expected [sample.ranges] with scene keys and [low, high]");
    readRanges(*r->as_table(), "", path, spec.sample);
  }
  if (spec.grid.empty() && spec.sample.empty())
    throw InputError(path, "", "has no [grid] and no [sample]; expected at least one of them (the parameters to sweep)");
  if (const toml::node* f = root.get("set")) {
    if (!f->is_table())
      throw InputError(path, "set", "is not a table" + lineOf(*f) + "; expected [set] with scene keys and one value each");
    readFixed(*f->as_table(), "", path, spec.fixed);
    for (const auto& [k, v] : spec.fixed)
      for (const auto* params : {&spec.grid, &spec.sample})
        for (const SweepParameter& p : *params)
          if (std::find(p.keys.begin(), p.keys.end(), k) != p.keys.end())
            throw InputError(path, "set." + k, "is also swept (by " + p.name + "); expected a key either set or swept");
  }

  std::map<std::string, std::string> owner;  // scene key -> parameter
  for (const auto* list : {&spec.grid, &spec.sample})
    for (const SweepParameter& p : *list)
      for (const std::string& k : p.keys)
        if (!owner.emplace(k, p.name).second)
          throw InputError(
              path, k, "is swept twice (by " + owner[k] + " and by " + p.name + "); expected each scene key in one parameter");
  return spec;
}

std::vector<std::string> parameterNames(const SweepSpec& spec) {
  std::vector<std::string> n;
  for (const auto& p : spec.grid) n.push_back(p.name);
  for (const auto& p : spec.sample) n.push_back(p.name);
  return n;
}

SweepPlan::SweepPlan(const SweepSpec& spec) : spec_(&spec), sample_points_(samplePoints(spec)) {
  // Counted before anything is made, so an oversized grid is refused at once.
  std::string sizes;
  for (const SweepParameter& p : spec.grid) {
    sizes += (sizes.empty() ? "" : " x ") + std::to_string(p.values.size());
    if (grid_size_ > kMaxSweepRuns / p.values.size())
      grid_size_ = kMaxSweepRuns + 1;
    else
      grid_size_ *= p.values.size();
  }
  sample_size_ = spec.sample.empty() ? 1 : spec.sample_count;
  if (!spec.sample.empty()) sizes += (sizes.empty() ? "" : " x ") + std::to_string(spec.sample_count) + " sampled points";
  const bool over = grid_size_ > kMaxSweepRuns || sample_size_ > kMaxSweepRuns / grid_size_;
  if (over) {
    // The true count, as a double (it may not fit an integer).
    double n = spec.sample.empty() ? 1.0 : static_cast<double>(spec.sample_count);
    for (const SweepParameter& p : spec.grid) n *= static_cast<double>(p.values.size());
    char count[32];
    std::snprintf(count, sizeof count, "%.4g", n);
    throw InputError(spec.path, spec.grid.empty() ? "sample" : "grid",
                     "gives " + std::string(count) + " runs (" + sizes + "); expected at most " + std::to_string(kMaxSweepRuns) +
                         " runs in one sweep: split the study into several sweeps (fix a parameter with [set]) or sample it "
                         "([sample] with method = \"latin_hypercube\")");
  }
  size_ = grid_size_ * sample_size_;
}

SweepRun SweepPlan::run(std::size_t index) const {
  const SweepSpec& spec = *spec_;
  SweepRun r;
  r.index = index;
  // index = grid combination * sample size + point; the grid's last parameter turns fastest.
  const std::size_t point = index % sample_size_;
  std::size_t combination = index / sample_size_;
  std::vector<std::size_t> at(spec.grid.size());
  for (std::size_t i = spec.grid.size(); i-- > 0;) {
    at[i] = combination % spec.grid[i].values.size();
    combination /= spec.grid[i].values.size();
  }
  for (std::size_t i = 0; i < spec.grid.size(); ++i) {
    const std::string& v = spec.grid[i].values[at[i]];
    r.parameter_values.push_back(v);
    for (const auto& k : spec.grid[i].keys) r.sets.emplace_back(k, v);
  }
  for (std::size_t i = 0; i < spec.sample.size(); ++i) {
    const std::string v = tomlNumber(sample_points_[point * spec.sample.size() + i]);
    r.parameter_values.push_back(v);
    for (const auto& k : spec.sample[i].keys) r.sets.emplace_back(k, v);
  }
  r.sets.insert(r.sets.end(), spec.fixed.begin(), spec.fixed.end());
  std::sort(r.sets.begin(), r.sets.end());
  return r;
}

std::vector<SweepRun> expandRuns(const SweepSpec& spec) {
  const SweepPlan plan(spec);
  std::vector<SweepRun> runs;
  runs.reserve(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) runs.push_back(plan.run(i));
  return runs;
}

std::vector<std::size_t> allIndices(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

namespace {

const char* simulatorsName(SweepSimulators s) {
  return s == SweepSimulators::reference ? "reference" : s == SweepSimulators::theory ? "theory" : "both";
}

// SHA-256 of each file, kept while the file is unchanged (the same size and modification time):
// a sweep's runs read the same robot and meshes.
class FileDigests {
 public:
  std::string of(const std::string& path) {
    const std::string stamp = mesh::fileStamp(path);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = digests_.find(path);
      if (it != digests_.end() && !stamp.empty() && it->second.first == stamp) return it->second.second;
    }
    const std::string d = io::digestFile(path).sha256;
    std::lock_guard<std::mutex> lock(mutex_);
    digests_[path] = {stamp, d};
    return d;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::pair<std::string, std::string>> digests_;  // path -> stamp, SHA-256
};

// The files' digests as a JSON object, each named relative to the scene file's folder.
std::string filesJson(const SweepSpec& spec, const std::vector<std::string>& scene_files, FileDigests& digests) {
  const fs::path scene_dir = fs::absolute(spec.scene_path).lexically_normal().parent_path();
  nlohmann::json files = nlohmann::json::object();
  for (const std::string& f : scene_files) {
    const std::string name = fs::absolute(f).lexically_normal().lexically_relative(scene_dir).string();
    files[name] = digests.of(f);
  }
  return files.dump();
}

RunIdentity identityOf(const SweepSpec& spec, const SweepRun& run, const std::string& scene_sha256,
                       const std::string& files_json) {
  nlohmann::json sets = nlohmann::json::array();
  for (const auto& [k, v] : run.sets) sets.push_back(k + "=" + v);
  const nlohmann::json record = {
      {"castor_version", provenance().castor_version},
      {"simulators", simulatorsName(spec.simulators)},
      {"keep", spec.keep_all ? "all" : "summary"},
      {"sets", sets},
      {"scene_sha256", scene_sha256},
      {"files", nlohmann::json::parse(files_json)},
  };
  RunIdentity id;
  id.record = record.dump(2);  // keys sorted: one text for one identity
  id.id = io::sha256Hex(id.record).substr(0, 32);
  return id;
}

}  // namespace

RunIdentity runIdentity(const SweepSpec& spec, const SweepRun& run, const std::vector<std::string>& scene_files,
                        const std::string& scene_json) {
  FileDigests digests;
  return identityOf(spec, run, io::sha256Hex(scene_json), filesJson(spec, scene_files, digests));
}

void validateRuns(const SweepPlan& plan, const std::vector<std::size_t>& indices, const ValidateOptions& opt,
                  const std::function<void(const SweepRun&, const RunIdentity&)>& each) {
  const SweepSpec& spec = plan.spec();
  const std::vector<std::string> names = parameterNames(spec);
  auto parameters = [&](const SweepRun& r) {
    std::string params;
    for (std::size_t k = 0; k < names.size(); ++k) params += (k ? ", " : "") + names[k] + " = " + r.parameter_values[k];
    return params;
  };
  FileDigests digests;
  scene::LoadCache own;
  scene::LoadCache& cache = opt.cache ? *opt.cache : own;
  std::unordered_map<std::string, std::size_t> seen;  // id -> run number (1-based), over the whole sweep
  const bool tty = isatty(2) != 0;
  std::size_t last_decile = 0;
  // In chunks: each chunk's runs are loaded side by side, then handed on in order.
  constexpr std::size_t kChunk = 512;
  for (std::size_t begin = 0; begin < indices.size(); begin += kChunk) {
    const std::size_t n = std::min(kChunk, indices.size() - begin);
    std::vector<SweepRun> chunk(n);
    std::vector<RunIdentity> identities(n);
    std::vector<std::exception_ptr> errors(n);
    std::atomic<std::size_t> first_failed{n};
    auto failed = [&](std::size_t i, std::exception_ptr e) {
      errors[i] = std::move(e);
      std::size_t f = first_failed.load();
      while (i < f && !first_failed.compare_exchange_weak(f, i)) {
      }
    };
    auto check = [&](std::size_t i) {
      if (i > first_failed.load()) return;  // an earlier run already failed
      SweepRun& r = chunk[i];
      try {
        r = plan.run(indices[begin + i]);
        std::vector<scene::Override> overrides;
        for (const auto& [k, v] : r.sets) overrides.push_back({k, v});
        const scene::Scene sc = scene::loadScene(spec.scene_path, overrides, cache);
        reference::checkStepStability(sc);
        checkTheoryStep(sc, spec.simulators == SweepSimulators::both);
        checkRunLength(sc, spec.simulators == SweepSimulators::theory, opt.allow_long);
        identities[i] = identityOf(spec, r, io::sha256Hex(sc.as_run_json), filesJson(spec, sc.input_files, digests));
        r.id = identities[i].id;
      } catch (const InputError& e) {
        failed(i, std::make_exception_ptr(
                      InputError(spec.path, "run " + std::to_string(r.index + 1) + " (" + parameters(r) + ")", e.what())));
      } catch (...) {
        failed(i, std::current_exception());
      }
    };
    // The sweep's first run goes alone, so that the robot and its meshes are read once.
    std::size_t from = 0;
    if (begin == 0 && n > 0) check(from++);
    const std::size_t workers = std::min<std::size_t>(std::max(1u, opt.threads), n - from);
    std::atomic<std::size_t> next{from};
    auto work = [&] {
      for (std::size_t i = next++; i < n; i = next++) check(i);
    };
    if (workers <= 1) {
      work();
    } else {
      std::vector<std::thread> pool;
      for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
      for (std::thread& t : pool) t.join();
    }
    if (first_failed.load() < n) std::rethrow_exception(errors[first_failed.load()]);
    for (std::size_t i = 0; i < n; ++i) {
      const SweepRun& r = chunk[i];
      const auto [it, added] = seen.emplace(r.id, r.index + 1);
      if (!added)
        throw InputError(spec.path, "run " + std::to_string(r.index + 1),
                         "(" + parameters(r) + ") gives the same scene as run " + std::to_string(it->second) +
                             "; expected distinct combinations");
      each(r, identities[i]);
    }
    if (opt.progress) {
      const std::size_t done = begin + n, decile = done * 10 / indices.size();
      if (tty || decile != last_decile || done == indices.size())
        std::fprintf(stderr, "%scastor sweep: validated %zu of %zu runs%s", tty ? "\r" : "", done, indices.size(),
                     tty && done < indices.size() ? "" : "\n");
      last_decile = decile;
    }
  }
}

SweepRun SweepRunList::at(std::size_t k) const {
  SweepRun r = plan->run(indices[k]);
  r.id = ids[k];
  return r;
}

std::string SweepRunList::identityRecord(std::size_t k) const {
  return identityOf(plan->spec(), plan->run(indices[k]), scene_sha256[k], file_groups[file_group[k]]).record;
}

SweepRunList validatedRuns(const SweepPlan& plan, const std::vector<std::size_t>& indices, const ValidateOptions& options,
                           const std::function<void(const SweepRun&)>& each) {
  SweepRunList list;
  list.plan = &plan;
  list.indices = indices;
  list.ids.reserve(indices.size());
  list.scene_sha256.reserve(indices.size());
  list.file_group.reserve(indices.size());
  std::unordered_map<std::string, std::uint32_t> groups;
  validateRuns(plan, indices, options, [&](const SweepRun& r, const RunIdentity& id) {
    const nlohmann::json record = nlohmann::json::parse(id.record);
    const std::string files = record["files"].dump();
    const auto [g, added] = groups.emplace(files, static_cast<std::uint32_t>(list.file_groups.size()));
    if (added) list.file_groups.push_back(files);
    list.ids.push_back(r.id);
    list.scene_sha256.push_back(record["scene_sha256"].get<std::string>());
    list.file_group.push_back(g->second);
    if (each) each(r);
  });
  return list;
}

void validateRuns(const SweepSpec& spec, std::vector<SweepRun>& runs, unsigned threads) {
  const SweepPlan plan(spec);
  std::vector<std::size_t> indices;
  for (const SweepRun& r : runs) indices.push_back(r.index);
  ValidateOptions o;
  o.threads = threads;
  std::size_t k = 0;
  validateRuns(plan, indices, o, [&](const SweepRun& r, const RunIdentity&) { runs[k++].id = r.id; });
}

std::vector<SweepRun> shardOf(const std::vector<SweepRun>& runs, std::size_t index, std::size_t count) {
  std::vector<SweepRun> out;
  for (std::size_t i = index; i < runs.size(); i += count) out.push_back(runs[i]);
  return out;
}

std::vector<std::size_t> shardIndices(std::size_t n, std::size_t index, std::size_t count) {
  std::vector<std::size_t> out;
  for (std::size_t i = index; i < n; i += count) out.push_back(i);
  return out;
}

std::pair<std::size_t, std::size_t> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  std::size_t i = 0, n = 0;
  bool ok = slash != std::string::npos;
  if (ok) {
    const char* b = text.data();
    const auto r1 = std::from_chars(b, b + slash, i);
    const auto r2 = std::from_chars(b + slash + 1, b + text.size(), n);
    ok = r1.ec == std::errc() && r1.ptr == b + slash && r2.ec == std::errc() && r2.ptr == b + text.size() && n > 0 && i < n;
  }
  if (!ok)
    throw InputError("", "--shard " + text,
                     "expected I/N with 0 <= I < N (Slurm's $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)");
  return {i, n};
}

}  // namespace castor::app
