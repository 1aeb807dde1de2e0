#pragma once
// A sweep file (sweeps/*.toml) and the runs it expands to. Every run is the scene with a list of
// --set overrides; its id is a hash of that list sorted by key, so adding values to a grid never
// renumbers a finished run. Everything that can be wrong with a sweep file is found here, before
// anything runs: unknown keys, empty lists, bad ranges, and (validateRuns) every combination is
// loaded through the scene loader with its overrides, so a key the scene does not have or a value
// out of its range is an InputError naming the sweep file and the key.
//
//   scene = "../scenes/alternate.toml"      # relative to the sweep file
//   simulators = "both"                     # "reference", "theory" or "both" (default)
//   keep = "summary"                        # drop the run's CSVs once its summary is read; "all" keeps them
//   [grid]                                  # every combination of these
//   "gait.frequency" = [0.6, 0.8, 1.0]      # a scene key, as --set names it, and its values
//   web_area = { keys = ["feet.left_foot.area_extended", "feet.right_foot.area_extended"],
//                values = [0.0032, 0.0048] }  # one parameter setting several keys together
//   [sample]                                # and/or a seeded design over ranges, crossed with the grid
//   method = "latin_hypercube"              # or "random"
//   count = 100
//   seed = 1
//   [sample.ranges]
//   "gait.joints.left_hip.offset_deg" = [0.0, 30.0]                    # [low, high]
//   hip = { keys = ["gait.joints.left_hip.amplitude_deg", "..."], range = [20.0, 40.0] }
//   [set]                                   # keys every run sets to one value, not swept
//   "theory.max_dt" = 0.005                 # e.g. the theory's longer step when it runs alone

#include <cstdint>
#include <string>
#include <vector>

namespace castor::app {

enum class SweepSimulators { reference, theory, both };

/// One swept parameter: its column name in results.csv and the scene keys it sets.
struct SweepParameter {
  std::string name;
  std::vector<std::string> keys;
  std::vector<std::string> values;  // grid: TOML value texts, as --set takes them
  double low = 0.0, high = 0.0;     // sample: the range
};

struct SweepSpec {
  std::string path;        // the sweep file
  std::string scene_path;  // resolved against the sweep file's folder
  SweepSimulators simulators = SweepSimulators::both;
  bool keep_all = false;
  std::vector<SweepParameter> grid;
  std::string sample_method;  // "" (no [sample]), "random" or "latin_hypercube"
  std::size_t sample_count = 0;
  std::uint64_t sample_seed = 0;
  std::vector<SweepParameter> sample;
  /// [set]: scene keys every run sets to the same value (part of each run's sets and id).
  std::vector<std::pair<std::string, std::string>> fixed;
};

struct SweepRun {
  std::string id;                                         // 12 hex digits
  std::vector<std::pair<std::string, std::string>> sets;  // key, value text; sorted by key
  std::vector<std::string> parameter_values;              // one per parameter (grid, then sample)
  std::string setList() const;                            // "--set k=v --set ..." (shell-quoted)
};

/// Reads and checks the sweep file (not the scene: validateRuns does that). InputError on error.
SweepSpec loadSweepSpec(const std::string& path);

/// Column names of the swept parameters, grid first, then sample.
std::vector<std::string> parameterNames(const SweepSpec& spec);

/// The runs, grid combinations (last parameter fastest) crossed with the sample's points.
/// Parameters come in key order (TOML tables are unordered; toml++ keeps them sorted).
std::vector<SweepRun> expandRuns(const SweepSpec& spec);

/// The run's id: 12 hex digits of the FNV-1a 64-bit hash of "key=value\n" over the sorted sets.
std::string runId(const std::vector<std::pair<std::string, std::string>>& sorted_sets);

/// Loads the scene once per run with its overrides; the first that fails is an InputError naming
/// the sweep file, the run's parameters and the scene's own message. Also refuses two runs with
/// the same id (the same combination listed twice). `threads` load scenes side by side.
void validateRuns(const SweepSpec& spec, const std::vector<SweepRun>& runs, unsigned threads = 1);

/// Shard `index` of `count` (0 <= index < count): every count-th run from index on, so the shards
/// partition the runs and differ in size by at most one.
std::vector<SweepRun> shardOf(const std::vector<SweepRun>& runs, std::size_t index, std::size_t count);

/// "I/N" with 0 <= I < N; InputError naming --shard otherwise.
std::pair<std::size_t, std::size_t> parseShard(const std::string& text);

/// A double in its shortest round-trip form, as a TOML number ("1.0", "0.0048", "1e-05").
std::string tomlNumber(double v);

}  // namespace castor::app
