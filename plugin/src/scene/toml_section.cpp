#include "toml_section.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/core/nearest_name.hpp"
#include "castor/core/number_text.hpp"

namespace castor::scene::detail {

namespace {

// A key this close to a known one is taken for a misspelling of it: a third of its letters
// (at least two) for a key, three for one of a few allowed words.
std::size_t maxKeyTypos(const std::string& key) { return std::max<std::size_t>(2, key.size() / 3); }
constexpr std::size_t kMaxWordTypos = 3;

// A number as written: its shortest round-trip form, 1e-19 not 9.9999999999999998e-20, and a
// float that is a whole number keeps its ".0" as TOML writes it.
std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string t(buf, r.ptr);
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
  return t;
}

}  // namespace

namespace {

// `inner` is `outer` or a key inside it ("gait.joints" holds "gait.joints.left_hip.offset_deg").
bool sameOrInside(const std::string& inner, const std::string& outer) {
  return inner.size() >= outer.size() && inner.compare(0, outer.size(), outer) == 0 &&
         (inner.size() == outer.size() || inner[outer.size()] == '.');
}

}  // namespace

namespace {

// What a message quotes of a value the user wrote: at most kMaxQuoted characters of it.
constexpr std::size_t kMaxQuoted = 100;
std::string quoted(const std::string& text) {
  if (text.size() <= kMaxQuoted) return text;
  return text.substr(0, kMaxQuoted) + "... (" + std::to_string(text.size()) + " characters)";
}

}  // namespace

std::string Source::overrideText(const std::string& key) const {
  // Every key a scene reads passes here: no allocation unless an override matches.
  for (const auto& [k, v] : overrides)
    if (sameOrInside(key, k) || sameOrInside(k, key)) return "--set " + k + "=" + quoted(v);
  return "";
}

const toml::source_region& Source::of(const toml::node& n) const {
  if (copied) {
    const auto it = copied->find(&n);
    if (it != copied->end()) return it->second->source();
  }
  return n.source();
}

bool Range::contains(double v) const {
  if (min_inclusive ? v < min : v <= min) return false;
  if (max_inclusive ? v > max : v >= max) return false;
  return true;
}

std::string Range::describe() const {
  std::ostringstream s;
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi)
    s << "a number in " << (min_inclusive ? "[" : "(") << min << ", " << max << (max_inclusive ? "]" : ")");
  else if (lo)
    s << "a number " << (min_inclusive ? ">= " : "> ") << min;
  else if (hi)
    s << "a number " << (max_inclusive ? "<= " : "< ") << max;
  else
    s << "a finite number";
  if (*unit) s << " " << unit;
  if (*why) s << " (" << why << ")";
  return s.str();
}

Section::Section(const toml::table* table, std::string prefix, Source* source, const toml::node* node)
    : table_(table), prefix_(std::move(prefix)), source_(source), node_(node) {}

bool Section::has(const std::string& k) const { return table_ && table_->get(k) != nullptr; }

const toml::node* Section::get(const std::string& k) {
  read_.insert(k);
  const toml::node* n = table_ ? table_->get(k) : nullptr;
  if (!n) return n;
  // Recorded once per key, as fileFor(k) and where(k, n) would give it.
  const auto [at, added] = source_->origins.try_emplace(key(k));
  if (added) {
    const std::string set_text = source_->overrideText(at->first);
    const toml::source_region& from = source_->of(*n);
    at->second.file = !set_text.empty() ? set_text : from.path && !from.path->empty() ? *from.path : source_->file;
    at->second.where = at->first;
    if (from.begin.line > 0 && set_text.empty()) at->second.where += " (line " + std::to_string(from.begin.line) + ")";
  }
  return n;
}

std::string Section::fileFor(const std::string& k) const {
  const std::string o = source_->overrideText(key(k));
  if (!o.empty()) return o;
  // With `extends`, a key may come from the base scene: name the file it is written in.
  const toml::node* n = table_ ? table_->get(k) : nullptr;
  if (n && source_->of(*n).path && !source_->of(*n).path->empty()) return *source_->of(*n).path;
  // A missing key: the file its table is written in.
  if (!n && node_ && source_->of(*node_).path && !source_->of(*node_).path->empty()) return *source_->of(*node_).path;
  return source_->file;
}

std::string Section::definedIn(const std::string& k) const {
  const toml::node* n = table_ ? table_->get(k) : nullptr;
  if (n && source_->of(*n).path && !source_->of(*n).path->empty()) return *source_->of(*n).path;
  return "";
}

void Section::failMissing(const std::string& k, const std::string& expected) const {
  // A misspelt key is both unknown and leaves the right one missing: name the unknown one here,
  // as finish() would have.
  std::string hint;
  if (table_ && k.size() >= 4) {  // short keys (dt, cd, cl) are too close to each other to guess
    std::vector<std::string> unknown;
    for (const auto& [name, v] : *table_)
      if (!read_.count(std::string(name.str()))) unknown.emplace_back(name.str());
    if (const auto other = nearestName(k, unknown, maxKeyTypos(k))) {
      const std::size_t line = source_->of(*table_->get(*other)).begin.line;
      hint = " (found the unknown key '" + key(*other) + "'" + (line > 0 ? " on line " + std::to_string(line) : std::string()) +
             ": misspelt?)";
    }
  }
  fail(k, "missing; expected " + expected + hint);
}

std::string Section::where(const std::string& k, const toml::node* n) const {
  std::string w = key(k);
  if (n && source_->of(*n).begin.line > 0 && source_->overrideText(key(k)).empty())
    w += " (line " + std::to_string(source_->of(*n).begin.line) + ")";
  return w;
}

void Section::fail(const std::string& k, const std::string& what) const {
  const toml::node* n = table_ ? table_->get(k) : nullptr;
  throw InputError(fileFor(k), where(k, n), what);
}

void Section::failTable(const std::string& what) const {
  std::string w = prefix_.empty() ? "top level" : "[" + prefix_ + "]";
  if (node_ && source_->of(*node_).begin.line > 0) w += " (line " + std::to_string(source_->of(*node_).begin.line) + ")";
  const bool has_path = node_ && source_->of(*node_).path && !source_->of(*node_).path->empty();
  throw InputError(has_path ? *source_->of(*node_).path : source_->file, w, what);
}

std::string Section::typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

std::string Section::show(const toml::node& n) {
  std::ostringstream s;
  if (n.is_string())
    s << '"' << quoted(*n.value<std::string>()) << '"';
  else if (n.is_table())
    s << "a table";
  else if (n.is_floating_point())
    s << shortest(*n.value<double>());
  else
    n.visit([&](auto&& v) { s << v; });
  return s.str();
}

double Section::toNumber(const std::string& k, const toml::node& n, Range r) const {
  if (!n.is_number()) fail(k, "found " + typeName(n) + " " + show(n) + ", expected " + r.describe());
  const double v = *n.value<double>();
  if (!std::isfinite(v)) fail(k, "found " + show(n) + ", expected " + r.describe());
  if (!r.contains(v)) fail(k, "found " + show(n) + ", expected " + r.describe());
  return v;
}

double Section::number(const std::string& k, Range r) {
  const toml::node* n = get(k);
  if (!n) failMissing(k, r.describe());
  return toNumber(k, *n, r);
}

double Section::number(const std::string& k, double fallback, Range r) {
  const toml::node* n = get(k);
  if (n) return toNumber(k, *n, r);
  noteDefault(k, numberText(fallback));
  return fallback;
}

std::optional<double> Section::optionalNumber(const std::string& k, Range r) {
  const toml::node* n = get(k);
  if (!n) return std::nullopt;
  return toNumber(k, *n, r);
}

void Section::noteDefault(const std::string& k, const std::string& value) {
  read_.insert(k);
  source_->defaults.emplace_back(key(k), value);
}

int Section::integer(const std::string& k, long lo, long hi) {
  const toml::node* n = get(k);
  const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n) failMissing(k, expected);
  if (!n->is_integer()) fail(k, "found " + typeName(*n) + " " + show(*n) + ", expected " + expected);
  const long v = static_cast<long>(*n->value<int64_t>());
  if (v < lo || v > hi) fail(k, "found " + std::to_string(v) + ", expected " + expected);
  return static_cast<int>(v);
}

int Section::integer(const std::string& k, int fallback, long lo, long hi) {
  if (has(k)) return integer(k, lo, hi);
  noteDefault(k, std::to_string(fallback));
  return fallback;
}

bool Section::boolean(const std::string& k) {
  const toml::node* n = get(k);
  if (!n) failMissing(k, "true or false");
  if (!n->is_boolean()) fail(k, "found " + typeName(*n) + " " + show(*n) + ", expected true or false");
  return *n->value<bool>();
}

bool Section::boolean(const std::string& k, bool fallback) {
  if (has(k)) return boolean(k);
  noteDefault(k, fallback ? "true" : "false");
  return fallback;
}

std::string Section::string(const std::string& k, const std::vector<std::string>& allowed) {
  const toml::node* n = get(k);
  std::string expected = "a string";
  if (!allowed.empty()) {
    expected = "one of";
    for (std::size_t i = 0; i < allowed.size(); ++i) expected += (i ? ", \"" : " \"") + allowed[i] + "\"";
  }
  if (!n) failMissing(k, expected);
  if (!n->is_string()) fail(k, "found " + typeName(*n) + " " + show(*n) + ", expected " + expected);
  const std::string v = *n->value<std::string>();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    const auto best = v.size() <= kMaxQuoted ? nearestName(v, allowed, kMaxWordTypos) : std::nullopt;
    fail(k, "found \"" + quoted(v) + "\", expected " + expected + (best ? " (did you mean \"" + *best + "\"?)" : ""));
  }
  return v;
}

std::string Section::string(const std::string& k, const std::string& fallback, const std::vector<std::string>& allowed) {
  if (has(k)) return string(k, allowed);
  noteDefault(k, "\"" + fallback + "\"");
  return fallback;
}

std::array<double, 3> Section::array3(const std::string& k, Range r) {
  const toml::node* n = get(k);
  const std::string expected = "an array of 3 numbers, each " + r.describe();
  if (!n) failMissing(k, expected);
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3)
    fail(k, "found " + typeName(*n) + (a ? " of " + std::to_string(a->size()) + " items" : "") + ", expected " + expected);
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_number() || !std::isfinite(*e.value<double>()) || !r.contains(*e.value<double>()))
      fail(k, "item " + std::to_string(i + 1) + " is " + show(e) + ", expected " + expected);
    out[i] = *e.value<double>();
  }
  return out;
}

std::vector<double> Section::numberList(const std::string& k, Range r, bool optional) {
  const toml::node* n = get(k);
  const std::string expected = "an array of numbers, each " + r.describe();
  if (!n) {
    if (optional) return {};
    fail(k, "missing; expected " + expected);
  }
  const toml::array* a = n->as_array();
  if (!a) fail(k, "found " + typeName(*n) + ", expected " + expected);
  std::vector<double> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_number() || !std::isfinite(*e.value<double>()) || !r.contains(*e.value<double>()))
      fail(k, "item " + std::to_string(i + 1) + " is " + show(e) + ", expected " + expected);
    out.push_back(*e.value<double>());
  }
  return out;
}

Vec3 Section::vec3(const std::string& k, Range r) {
  const auto a = array3(k, r);
  return Vec3(a[0], a[1], a[2]);
}

Vec3 Section::vec3(const std::string& k, const Vec3& fallback, Range r) {
  if (has(k)) return vec3(k, r);
  noteDefault(k, "[" + numberText(fallback.x()) + ", " + numberText(fallback.y()) + ", " + numberText(fallback.z()) + "]");
  return fallback;
}

Vec6 Section::vec6(const std::string& k, Range r) {
  const toml::node* n = get(k);
  const std::string expected = "an array of 6 numbers, each " + r.describe();
  if (!n) failMissing(k, expected);
  const toml::array* a = n->as_array();
  if (!a || a->size() != 6)
    fail(k, "found " + typeName(*n) + (a ? " of " + std::to_string(a->size()) + " items" : "") + ", expected " + expected);
  Vec6 out;
  for (std::size_t i = 0; i < 6; ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_number() || !std::isfinite(*e.value<double>()) || !r.contains(*e.value<double>()))
      fail(k, "item " + std::to_string(i + 1) + " is " + show(e) + ", expected " + expected);
    out[static_cast<Eigen::Index>(i)] = *e.value<double>();
  }
  return out;
}

Vec6 Section::vec6(const std::string& k, const Vec6& fallback, Range r) {
  if (has(k)) return vec6(k, r);
  std::string text = "[";
  for (Eigen::Index i = 0; i < 6; ++i) text += (i ? ", " : "") + numberText(fallback[i]);
  noteDefault(k, text + "]");
  return fallback;
}

bool Section::isString(const std::string& k) const { return has(k) && table_->get(k)->is_string(); }
bool Section::isTable(const std::string& k) const { return has(k) && table_->get(k)->is_table(); }

Section Section::table(const std::string& k) {
  const toml::node* n = get(k);
  if (!n) failMissing(k, "a table [" + key(k) + "]");
  if (!n->is_table()) fail(k, "found " + typeName(*n) + " " + show(*n) + ", expected a table [" + key(k) + "]");
  return Section(n->as_table(), key(k), source_, n);
}

std::optional<Section> Section::optionalTable(const std::string& k) {
  if (!has(k)) {
    read_.insert(k);
    return std::nullopt;
  }
  return table(k);
}

Section Section::tableOrEmpty(const std::string& k) {
  if (has(k)) return table(k);
  read_.insert(k);
  return Section(nullptr, key(k), source_);
}

std::vector<std::string> Section::keys() const {
  std::vector<std::pair<std::size_t, std::string>> ordered;
  if (table_)
    for (const auto& [k, v] : *table_) ordered.emplace_back(source_->of(v).begin.line, std::string(k.str()));
  std::stable_sort(ordered.begin(), ordered.end());
  std::vector<std::string> out;
  for (auto& [line, k] : ordered) out.push_back(k);
  for (const auto& k : out) read_.insert(k);
  return out;
}

void Section::finish() const {
  if (!table_) return;
  for (const auto& [k, v] : *table_) {
    const std::string name(k.str());
    if (read_.count(name)) continue;
    std::string msg = "unknown key";
    if (const auto best = nearestName(name, std::vector<std::string>(read_.begin(), read_.end()), maxKeyTypos(name)))
      msg += " (did you mean '" + key(*best) + "'?)";
    else if (!read_.empty()) {
      msg += "; known keys here:";
      for (const auto& r : read_) msg += " " + r;
    }
    const std::string o = source_->overrideText(key(name));
    std::string w = key(name);
    if (o.empty() && source_->of(v).begin.line > 0) w += " (line " + std::to_string(source_->of(v).begin.line) + ")";
    throw InputError(fileFor(name), w, msg);
  }
}

}  // namespace castor::scene::detail
