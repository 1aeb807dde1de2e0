#pragma once
// Private to the scene loader: typed, range-checked reads from one TOML table that remember which
// keys were read, so that finish() can reject every key nobody asked for.

#include <toml++/toml.h>

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/scene/scene.hpp"

namespace castor::scene::detail {

/// For each node of a copy of a kept tree (LoadCache), the node it was copied from, which has the
/// file and line it was parsed from: toml++'s copies drop them, and the messages, key origins and
/// file order of keys need them.
using CopiedSources = std::unordered_map<const toml::node*, const toml::node*>;

/// Where values come from: the scene file, and the keys that --set replaced.
struct Source {
  std::string file;
  const CopiedSources* copied = nullptr;  // a node not in it carries its own source
  const toml::source_region& of(const toml::node& n) const;
  std::set<std::string> overridden;                        // dotted keys
  std::string overrideText(const std::string& key) const;  // "--set key=value" or ""
  std::vector<std::pair<std::string, std::string>> overrides;
  /// Filled as keys are read (Scene::key_origins).
  std::map<std::string, KeyOrigin> origins;
  /// The defaults taken, dotted key and value (Scene::defaults_taken), in the order read.
  std::vector<std::pair<std::string, std::string>> defaults;
};

/// The values a number may take; with a unit and the physical reason for its ends, for messages
/// (scene_bounds.hpp holds the bounds of the scene's quantities).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;
  const char* unit = "";  // "s", "m/s", ...
  const char* why = "";   // why these ends: "a step under 1 us resolves nothing the model has"
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range any() { return {}; }
  static Range closed(double a, double b) { return {a, b, true, true}; }
  static Range open(double a, double b) { return {a, b, false, false}; }
  /// (a, b] or [a, b] with its unit and reason.
  static Range upTo(double a, double b, const char* unit, const char* why, bool a_inclusive = false) {
    return {a, b, a_inclusive, true, unit, why};
  }
  static Range within(double a, double b, const char* unit, const char* why) { return {a, b, true, true, unit, why}; }
  bool contains(double v) const;
  std::string describe() const;
};

class Section {
 public:
  Section(const toml::table* table, std::string prefix, Source* source, const toml::node* node = nullptr);

  const std::string& prefix() const { return prefix_; }
  std::string key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }
  bool has(const std::string& k) const;

  double number(const std::string& k, Range r = Range::any());
  double number(const std::string& k, double fallback, Range r);
  int integer(const std::string& k, long lo, long hi);
  int integer(const std::string& k, int fallback, long lo, long hi);
  bool boolean(const std::string& k);
  bool boolean(const std::string& k, bool fallback);
  std::string string(const std::string& k, const std::vector<std::string>& allowed = {});
  std::string string(const std::string& k, const std::string& fallback, const std::vector<std::string>& allowed);
  Vec3 vec3(const std::string& k, Range r = Range::any());
  Vec3 vec3(const std::string& k, const Vec3& fallback, Range r);
  std::array<double, 3> array3(const std::string& k, Range r = Range::any());
  /// An array of numbers of any length; with optional, a missing key gives an empty list.
  std::vector<double> numberList(const std::string& k, Range r, bool optional = false);
  Vec6 vec6(const std::string& k, Range r = Range::any());
  Vec6 vec6(const std::string& k, const Vec6& fallback, Range r);
  /// A number that may be left out, meaning "not used" rather than a default (theory.max_dt).
  std::optional<double> optionalNumber(const std::string& k, Range r);
  /// Records that k was missing and took `value` (for a default decided by the caller).
  void noteDefault(const std::string& k, const std::string& value);
  /// True if the value at k is a string (for keys that take either a word or a number/table).
  bool isString(const std::string& k) const;
  bool isTable(const std::string& k) const;

  Section table(const std::string& k);
  std::optional<Section> optionalTable(const std::string& k);
  /// The table at k, or, where it is missing, an empty one (no keys) with k's name for messages.
  Section tableOrEmpty(const std::string& k);
  /// Names of the keys of this table, in file order (for tables keyed by link or joint name).
  std::vector<std::string> keys() const;

  /// Rejects every key that was not read, suggesting the nearest one that was.
  void finish() const;

  /// The file the value at k was read from (its scene or a base scene); "" for an override.
  std::string definedIn(const std::string& k) const;

  [[noreturn]] void fail(const std::string& k, const std::string& what) const;
  /// "missing; expected ...", naming an unknown key of this table that looks like a misspelling of k.
  [[noreturn]] void failMissing(const std::string& k, const std::string& expected) const;
  [[noreturn]] void failTable(const std::string& what) const;

 private:
  const toml::node* get(const std::string& k);
  std::string where(const std::string& k, const toml::node* n) const;
  std::string fileFor(const std::string& k) const;
  static std::string typeName(const toml::node& n);
  static std::string show(const toml::node& n);
  double toNumber(const std::string& k, const toml::node& n, Range r) const;

  const toml::table* table_;
  std::string prefix_;
  Source* source_;
  const toml::node* node_;
  mutable std::set<std::string> read_;
};

}  // namespace castor::scene::detail
