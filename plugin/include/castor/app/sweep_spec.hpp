#pragma once
// A sweep file (sweeps/*.toml) and the runs it expands to. Every run is the scene with a list of
// --set overrides. Its id names what its result depends on (RunIdentity): castor's version, the
// simulators, the keep policy, the scene after extends and overrides and the contents of every
// file it reads, so a run whose scene, files or settings changed is a new run, and adding values
// to a grid never renumbers a finished one. Everything that can be wrong with a sweep file is
// found here, before anything runs: unknown keys, empty lists, bad ranges, more runs than
// kMaxSweepRuns, and (validateRuns) every combination is loaded through the scene loader with its
// overrides, so a key the scene does not have or a value out of its range is an InputError naming
// the sweep file and the key. A sweep's runs are made one at a time (SweepPlan), never all at once.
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
#include <functional>
#include <string>
#include <vector>

#include "castor/scene/load_cache.hpp"

namespace castor::app {

/// The most runs one sweep may have. Validating a run loads its scene (BM_LoadScene_SweepRun in
/// benchmarks/README.md), so a million runs take minutes to plan before the first starts; a larger study is several sweeps (split
/// it with [set]) or a sampled design.
constexpr std::size_t kMaxSweepRuns = 1000000;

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
  std::size_t index = 0;                                  // its place in the sweep's order
  std::string id;                                         // 32 hex digits (RunIdentity); "" until validated
  std::vector<std::pair<std::string, std::string>> sets;  // key, value text; sorted by key
  std::vector<std::string> parameter_values;              // one per parameter (grid, then sample)
  std::string setList() const;                            // "--set k=v --set ..." (shell-quoted)
};

/// The runs of a sweep in order, grid combinations (last parameter fastest) crossed with the
/// sample's points, each made when asked for. InputError naming the sweep file if there are more
/// than kMaxSweepRuns. Keeps a pointer to the spec.
class SweepPlan {
 public:
  explicit SweepPlan(const SweepSpec& spec);
  std::size_t size() const { return size_; }
  /// Run `index` (< size()), without its id.
  SweepRun run(std::size_t index) const;
  const SweepSpec& spec() const { return *spec_; }

 private:
  const SweepSpec* spec_;
  std::size_t size_ = 0, grid_size_ = 1, sample_size_ = 1;
  std::vector<double> sample_points_;  // point i, parameter p at [i * spec.sample.size() + p]
};

/// What a run's result depends on, and its id: castor's version, the simulators, the keep
/// policy, the run's --set list, the scene after extends and overrides (SHA-256 of its JSON), and
/// the SHA-256 of every file the scene reads (scene::Scene::input_files, named relative to the
/// scene file's folder, so the same sweep run from another folder has the same ids). The run folder
/// keeps the record as identity.json, so a resume can say what changed for a run it redoes.
struct RunIdentity {
  std::string id;      // 32 hex digits: the first 128 bits of SHA-256 of `record`
  std::string record;  // JSON text of the parts above
};

/// Reads and checks the sweep file (not the scene: validateRuns does that). InputError on error.
SweepSpec loadSweepSpec(const std::string& path);
/// The same from the file's text (the scene is still looked for, relative to `path`'s folder).
SweepSpec parseSweepSpec(const std::string& text, const std::string& path);

/// Column names of the swept parameters, grid first, then sample.
std::vector<std::string> parameterNames(const SweepSpec& spec);

/// Every run of the plan, without ids (SweepPlan's order). For small sweeps and tests: a sweep
/// command streams its runs instead.
/// Parameters come in key order (TOML tables are unordered; toml++ keeps them sorted).
std::vector<SweepRun> expandRuns(const SweepSpec& spec);

/// The identity of a run whose scene, loaded with the run's sets, is `scene` (see RunIdentity).
/// InputError naming the file if one of the scene's files cannot be read.
RunIdentity runIdentity(const SweepSpec& spec, const SweepRun& run, const std::vector<std::string>& scene_files,
                        const std::string& scene_json);

struct ValidateOptions {
  unsigned threads = 1;     // scenes loaded side by side
  bool allow_long = false;  // runs of more than kMaxRunSteps steps (castor sweep --allow-long)
  bool progress = false;    // a progress line on stderr
  /// The sweep's: what loading the first run parsed and read serves the others, and the runs
  /// forked after (SweepRunOptions::cache). Null: a cache for this validation only.
  scene::LoadCache* cache = nullptr;
};

/// Loads the scene once per run of `indices` (of `plan`, in that order) with its overrides, checks
/// it as castor run would (the reference's step stability, the theory's step, the run's length)
/// and gives the run its id. `each` gets the runs in order, with their ids, as they are validated
/// (in chunks: a long sweep's plan starts printing at once). The first run that fails is an
/// InputError naming the sweep file, the run's parameters and the scene's own message; two runs
/// with the same id (the same scene reached twice) are one too.
void validateRuns(const SweepPlan& plan, const std::vector<std::size_t>& indices, const ValidateOptions& options,
                  const std::function<void(const SweepRun&, const RunIdentity&)>& each);

/// A sweep's runs with their ids: the plan, and for each run taken (all, a shard, --run) its
/// index and its id as validateRuns gave it. Runs are made from the plan when asked for.
struct SweepRunList {
  const SweepPlan* plan = nullptr;
  std::vector<std::size_t> indices;
  std::vector<std::string> ids;
  // The parts of each run's identity record that are not the plan's: the scene's SHA-256 and its
  // files' digests (one JSON object per distinct set of files, shared by the runs that read it).
  std::vector<std::string> scene_sha256;
  std::vector<std::uint32_t> file_group;
  std::vector<std::string> file_groups;
  std::size_t size() const { return indices.size(); }
  SweepRun at(std::size_t k) const;                 // plan->run(indices[k]) with its id
  std::string identityRecord(std::size_t k) const;  // RunIdentity::record of run k
};

/// validateRuns over `indices`, keeping the ids.
SweepRunList validatedRuns(const SweepPlan& plan, const std::vector<std::size_t>& indices, const ValidateOptions& options,
                           const std::function<void(const SweepRun&)>& each = {});

/// The same for a list of runs, whose ids it sets.
void validateRuns(const SweepSpec& spec, std::vector<SweepRun>& runs, unsigned threads = 1);

/// 0, 1, ..., n - 1.
std::vector<std::size_t> allIndices(std::size_t n);

/// Shard `index` of `count` (0 <= index < count): every count-th run from index on, so the shards
/// partition the runs and differ in size by at most one.
std::vector<SweepRun> shardOf(const std::vector<SweepRun>& runs, std::size_t index, std::size_t count);
/// The indices of shard `index` of `count` among n runs.
std::vector<std::size_t> shardIndices(std::size_t n, std::size_t index, std::size_t count);

/// "I/N" with 0 <= I < N; InputError naming --shard otherwise.
std::pair<std::size_t, std::size_t> parseShard(const std::string& text);

/// A double in its shortest round-trip form, as a TOML number ("1.0", "0.0048", "1e-05").
std::string tomlNumber(double v);

}  // namespace castor::app
