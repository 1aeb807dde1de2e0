// Tests for plugin/src/app/sweep_spec.cpp: reading sweep files, expanding them into runs, run ids,
// the sampled designs, shards, and every kind of bad sweep file.
#include "castor/app/sweep_spec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "castor/core/errors.hpp"
#include "castor/io/sha256.hpp"
#include "child_process.hpp"
#include "sweep_fixture.hpp"

namespace castor::app {
namespace {

using test::SweepFixture;
using SweepSpecTest = SweepFixture;

TEST_F(SweepSpecTest, GridExpandsToEveryCombinationLastParameterFastest) {
  const auto p = write(
      "s.toml",
      "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [0.8, 1.2]\n"
      "web = { keys = [\"feet.left_foot.area_extended\", \"feet.right_foot.area_extended\"], values = [0.004, 0.005, 0.006] }\n");
  const SweepSpec spec = loadSweepSpec(p);
  EXPECT_EQ(spec.scene_path, path("short.toml"));
  EXPECT_EQ(spec.simulators, SweepSimulators::both);
  EXPECT_FALSE(spec.keep_all);
  const auto runs = expandRuns(spec);
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(parameterNames(spec), (std::vector<std::string>{"gait.frequency", "web"}));
  EXPECT_EQ(runs[0].parameter_values, (std::vector<std::string>{"0.8", "0.004"}));
  EXPECT_EQ(runs[1].parameter_values, (std::vector<std::string>{"0.8", "0.005"}));
  EXPECT_EQ(runs[5].parameter_values, (std::vector<std::string>{"1.2", "0.006"}));
  // The linked parameter sets both keys; sets are sorted by key.
  const std::vector<std::pair<std::string, std::string>> want = {
      {"feet.left_foot.area_extended", "0.005"}, {"feet.right_foot.area_extended", "0.005"}, {"gait.frequency", "0.8"}};
  EXPECT_EQ(runs[1].sets, want);
  auto identified = runs;
  EXPECT_NO_THROW(validateRuns(spec, identified));
}

TEST_F(SweepSpecTest, NestedTablesAreDottedKeysAndValuesKeepTheirTomlType) {
  const auto p = write("s.toml",
                       "scene = \"short.toml\"\nsimulators = \"theory\"\nkeep = \"all\"\n[grid.gait]\nfrequency = [1, 1.5e-1]\n"
                       "[grid.fluid]\ncurrent = [[0.1, 0, 0]]\n");
  const SweepSpec spec = loadSweepSpec(p);
  EXPECT_EQ(spec.simulators, SweepSimulators::theory);
  EXPECT_TRUE(spec.keep_all);
  const auto runs = expandRuns(spec);
  ASSERT_EQ(runs.size(), 2u);
  // Parameters in key order (a TOML table's keys are unordered; castor's are sorted).
  EXPECT_EQ(runs[0].parameter_values, (std::vector<std::string>{"[0.1,0,0]", "1"}));
  EXPECT_EQ(runs[1].parameter_values[1], "0.15");
}

TEST_F(SweepSpecTest, SetKeysAreInEveryRunAndItsIdButAreNoParameter) {
  const auto plain =
      expandRuns(loadSweepSpec(write("p.toml", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [0.8, 1.2]\n")));
  const SweepSpec spec =
      loadSweepSpec(write("f.toml",
                          "scene = \"short.toml\"\nsimulators = \"theory\"\n[grid]\n\"gait.frequency\" = "
                          "[0.8, 1.2]\n[set]\n\"theory.max_dt\" = 0.005\n[set.gait]\npower_stroke_fraction = 0.4\n"));
  auto runs = expandRuns(spec);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(parameterNames(spec), (std::vector<std::string>{"gait.frequency"}));
  const std::vector<std::pair<std::string, std::string>> want = {
      {"gait.frequency", "1.2"}, {"gait.power_stroke_fraction", "0.4"}, {"theory.max_dt", "0.005"}};
  EXPECT_EQ(runs[1].sets, want);
  EXPECT_NO_THROW(validateRuns(spec, runs));
  auto plain_runs = plain;
  validateRuns(loadSweepSpec(path("p.toml")), plain_runs);
  EXPECT_NE(runs[1].id, plain_runs[1].id);  // a different run, so a different folder
}

TEST_F(SweepSpecTest, ValidationOnSeveralThreadsReportsTheFirstBadRunInRunOrder) {
  // Frequencies of 0 and below are refused by the scene; runs 4 and 7 (of 9) have one.
  const SweepSpec spec =
      loadSweepSpec(write("t.toml",
                          "scene = \"short.toml\"\nsimulators = \"theory\"\n[grid]\n\"gait.frequency\" = [0.8, 0.9, 1.0, 0.0, "
                          "1.1, 1.2, -1.0, 1.3, 1.4]\n"));
  auto runs = expandRuns(spec);
  ASSERT_EQ(runs.size(), 9u);
  for (unsigned threads : {1u, 2u, 4u}) {
    try {
      validateRuns(spec, runs, threads);
      FAIL() << "no error with " << threads << " threads";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("run 4 (gait.frequency = 0"), std::string::npos) << threads << " threads: " << m;
    }
  }
  auto good = std::vector<SweepRun>(runs.begin(), runs.begin() + 3);
  EXPECT_NO_THROW(validateRuns(spec, good, 4));
}

TEST_F(SweepSpecTest, IdsDependOnTheRunAloneSoAddingValuesKeepsFinishedIds) {
  auto small = expandRuns(loadSweepSpec(write("a.toml",
                                              "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [0.8, 1.2]\n"
                                              "\"gait.power_stroke_fraction\" = [0.4]\n")));
  auto big = expandRuns(loadSweepSpec(write("b.toml",
                                            "scene = \"short.toml\"\n[grid]\n\"gait.power_stroke_fraction\" = [0.5, 0.4]\n"
                                            "\"gait.frequency\" = [1.0, 1.2, 0.8]\n")));
  validateRuns(loadSweepSpec(path("a.toml")), small);
  validateRuns(loadSweepSpec(path("b.toml")), big);
  std::set<std::string> big_ids;
  for (const auto& r : big) big_ids.insert(r.id);
  EXPECT_EQ(big_ids.size(), big.size());
  for (const auto& r : small) {
    EXPECT_EQ(r.id.size(), 32u);  // 128 bits
    EXPECT_EQ(r.id.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_TRUE(big_ids.count(r.id)) << r.setList();
  }
}

// Two values that collided in the 48-bit ids of an earlier castor are two runs.
TEST_F(SweepSpecTest, CloseValuesAreDistinctRuns) {
  const SweepSpec spec = loadSweepSpec(write(
      "c.toml",
      "scene = \"short.toml\"\nsimulators = \"theory\"\n[grid]\n\"gait.frequency\" = [1.22320096081273, 1.46793675675141]\n"));
  auto runs = expandRuns(spec);
  ASSERT_NO_THROW(validateRuns(spec, runs));
  EXPECT_NE(runs[0].id, runs[1].id);
}

// The id is SHA-256 of the identity record (sorted keys), cut to 128 bits; the record names the
// version, simulators, keep policy, sets, the scene JSON's digest and each file's digest.
TEST_F(SweepSpecTest, TheIdIsTheDigestOfWhatTheResultDependsOn) {
  const SweepSpec spec =
      loadSweepSpec(write("d.toml", "scene = \"short.toml\"\nsimulators = \"theory\"\n[grid]\n\"gait.frequency\" = [1.0]\n"));
  SweepRun run = expandRuns(spec)[0];
  const RunIdentity a = runIdentity(spec, run, {path("short.toml")}, "{\"x\": 1}");
  EXPECT_EQ(a.id, io::sha256Hex(a.record).substr(0, 32));
  EXPECT_NE(a.record.find("\"short.toml\""), std::string::npos) << a.record;  // named relative to the scene's folder
  EXPECT_NE(a.record.find(io::sha256Hex("{\"x\": 1}")), std::string::npos);
  EXPECT_NE(a.record.find("\"gait.frequency=1.0\""), std::string::npos);
  EXPECT_NE(runIdentity(spec, run, {path("short.toml")}, "{\"x\": 2}").id, a.id);  // another scene
  SweepSpec both = spec;
  both.simulators = SweepSimulators::both;
  EXPECT_NE(runIdentity(both, run, {path("short.toml")}, "{\"x\": 1}").id, a.id);
  SweepSpec all = spec;
  all.keep_all = true;
  EXPECT_NE(runIdentity(all, run, {path("short.toml")}, "{\"x\": 1}").id, a.id);
  write("short.toml", "# edited\n" + test::readFile(path("short.toml")));
  EXPECT_NE(runIdentity(spec, run, {path("short.toml")}, "{\"x\": 1}").id, a.id);  // a file read changed
}

TEST_F(SweepSpecTest, TheRunCountIsRefusedPastTheLimitBeforeAnythingIsMade) {
  std::string grid = "scene = \"short.toml\"\n[grid]\n";
  for (int p = 0; p < 7; ++p) {  // 10^7 combinations
    grid += "\"gait.joints.left_hip.p" + std::to_string(p) + "\" = [";
    for (int v = 0; v < 10; ++v) grid += (v ? ", " : "") + std::to_string(v) + ".0";
    grid += "]\n";
  }
  const SweepSpec spec = loadSweepSpec(write("big.toml", grid));
  try {
    SweepPlan plan(spec);
    FAIL() << plan.size();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gives 1e+07 runs (10 x 10 x 10 x 10 x 10 x 10 x 10); expected at most 1000000"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(loadSweepSpec(write("count.toml",
                                   "scene = \"short.toml\"\n[sample]\nmethod = \"random\"\ncount = 9223372036854775807\n"
                                   "seed = 1\n[sample.ranges]\n\"gait.frequency\" = [0.5, 1.5]\n")),
               InputError);
}

TEST_F(SweepSpecTest, LatinHypercubePutsOnePointInEveryStratumOfEveryRange) {
  const auto p = write(
      "s.toml",
      "scene = \"short.toml\"\n[sample]\nmethod = \"latin_hypercube\"\ncount = 16\nseed = 7\n[sample.ranges]\n"
      "\"gait.frequency\" = [0.6, 1.4]\n"
      "hip = { keys = [\"gait.joints.left_hip.offset_deg\", \"gait.joints.right_hip.offset_deg\"], range = [5.0, 25.0] }\n");
  const SweepSpec spec = loadSweepSpec(p);
  const auto runs = expandRuns(spec);
  ASSERT_EQ(runs.size(), 16u);
  const double lo[2] = {0.6, 5.0}, hi[2] = {1.4, 25.0};
  for (int k = 0; k < 2; ++k) {
    std::vector<int> count(16, 0);
    for (const auto& r : runs) {
      const double v = std::stod(r.parameter_values[static_cast<std::size_t>(k)]);
      ASSERT_GE(v, lo[k]);
      ASSERT_LT(v, hi[k]);
      ++count[static_cast<std::size_t>((v - lo[k]) / (hi[k] - lo[k]) * 16)];
    }
    EXPECT_EQ(std::count(count.begin(), count.end(), 1), 16) << "parameter " << k;
  }
  // Both hips get the same value; the same seed gives the same design, another seed another.
  for (const auto& r : runs) {
    const auto find = [&](const std::string& k) {
      return std::find_if(r.sets.begin(), r.sets.end(), [&](const auto& s) { return s.first == k; })->second;
    };
    EXPECT_EQ(find("gait.joints.left_hip.offset_deg"), find("gait.joints.right_hip.offset_deg"));
  }
  EXPECT_EQ(expandRuns(spec)[3].sets, runs[3].sets);
  SweepSpec other = spec;
  other.sample_seed = 8;
  EXPECT_NE(expandRuns(other)[3].sets, runs[3].sets);
}

TEST_F(SweepSpecTest, RandomSampleIsCrossedWithTheGridAndStaysInRange) {
  const auto p = write("s.toml",
                       "scene = \"short.toml\"\n[grid]\n\"gait.type\" = [\"alternate\", \"synchronous\"]\n"
                       "[sample]\nmethod = \"random\"\ncount = 50\nseed = 1\n[sample.ranges]\n\"gait.frequency\" = [0.5, 1.5]\n");
  const auto runs = expandRuns(loadSweepSpec(p));
  ASSERT_EQ(runs.size(), 100u);
  double mean = 0.0;
  for (std::size_t i = 0; i < 50; ++i) {
    EXPECT_EQ(runs[i].parameter_values[0], "\"alternate\"");
    EXPECT_EQ(runs[i].parameter_values[1], runs[i + 50].parameter_values[1]);  // the same points for each grid value
    const double f = std::stod(runs[i].parameter_values[1]);
    EXPECT_TRUE(f >= 0.5 && f < 1.5);
    mean += f / 50.0;
  }
  EXPECT_NEAR(mean, 1.0, 0.15);  // 4 standard errors of a uniform's mean over 50 points
}

TEST_F(SweepSpecTest, ShardsPartitionTheRunsExactly) {
  const auto runs =
      expandRuns(loadSweepSpec(write("s.toml",
                                     "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2]\n"
                                     "\"gait.power_stroke_fraction\" = [0.4, 0.45, 0.5]\n")));
  for (std::size_t n = 1; n <= 25; ++n) {
    std::multiset<std::string> all;
    std::size_t lo = runs.size(), hi = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto s = shardOf(runs, i, n);
      lo = std::min(lo, s.size()), hi = std::max(hi, s.size());
      for (const auto& r : s) all.insert(std::to_string(r.index));
    }
    EXPECT_EQ(all.size(), runs.size()) << n;
    for (const auto& r : runs) EXPECT_EQ(all.count(std::to_string(r.index)), 1u) << n;
    EXPECT_LE(hi - lo, 1u) << n;
  }
  EXPECT_EQ(parseShard("3/8"), std::make_pair(std::size_t{3}, std::size_t{8}));
  for (const char* bad : {"8/8", "1", "a/2", "1/0", "-1/3", "1/2x", "/2"}) EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST_F(SweepSpecTest, NumbersAreWrittenExactlyAsTomlFloats) {
  EXPECT_EQ(tomlNumber(1.0), "1.0");
  EXPECT_EQ(tomlNumber(0.1), "0.1");
  EXPECT_EQ(tomlNumber(1e-5), "1e-05");
  EXPECT_EQ(std::stod(tomlNumber(0.1 + 0.2)), 0.1 + 0.2);
}

// Every bad sweep file: the message names the file and the key, found before anything runs.
struct BadSpec {
  const char* name;
  const char* text;
  const char* key;   // must appear in the message
  const char* what;  // and this
};

class BadSweepFile : public SweepFixture, public ::testing::WithParamInterface<BadSpec> {};

TEST_P(BadSweepFile, IsAnInputErrorNamingTheFileAndKey) {
  const BadSpec& c = GetParam();
  const auto p = write("bad.toml", c.text);
  try {
    const SweepSpec spec = loadSweepSpec(p);
    auto runs = expandRuns(spec);
    validateRuns(spec, runs);
    FAIL() << "no error for " << c.name;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p), std::string::npos) << m;
    EXPECT_NE(m.find(c.key), std::string::npos) << m;
    EXPECT_NE(m.find(c.what), std::string::npos) << m;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadSweepFile,
    ::testing::Values(
        BadSpec{"unknown_top_key", "scene = \"short.toml\"\nsimulator = \"both\"\n[grid]\n\"gait.frequency\" = [1.0]\n",
                "simulator", "not a sweep key"},
        BadSpec{"no_scene", "[grid]\n\"gait.frequency\" = [1.0]\n", "scene", "is missing"},
        BadSpec{"scene_missing", "scene = \"nope.toml\"\n[grid]\n\"gait.frequency\" = [1.0]\n", "scene", "does not exist"},
        BadSpec{"toml_syntax", "scene = \"short.toml\"\n[grid\n", "line 2", "TOML syntax error"},
        BadSpec{"nothing_to_sweep", "scene = \"short.toml\"\n", "no [grid]", "expected at least one"},
        BadSpec{"empty_list", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = []\n", "grid.gait.frequency", "empty list"},
        BadSpec{"empty_grid", "scene = \"short.toml\"\n[grid]\n", "grid", "is empty"},
        BadSpec{"not_a_list", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = 1.0\n", "grid.gait.frequency", "not a list"},
        BadSpec{"duplicate_value", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0, 1.0]\n", "grid.gait.frequency",
                "twice"},
        BadSpec{"nan_value", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [nan]\n", "grid.gait.frequency", "not finite"},
        BadSpec{"table_value", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [{a = 1}]\n", "grid.gait.frequency",
                "is a table"},
        BadSpec{"key_not_in_scene", "scene = \"short.toml\"\n[grid]\n\"gait.frequncy\" = [1.0]\n", "gait.frequncy",
                "did you mean"},
        BadSpec{"value_out_of_range", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0, -1.0]\n",
                "gait.frequency = -1.0", "gait.frequency"},
        BadSpec{"wrong_type", "scene = \"short.toml\"\n[grid]\n\"gait.type\" = [\"trot\"]\n", "gait.type", "trot"},
        BadSpec{"bad_dotted_key", "scene = \"short.toml\"\n[grid]\n\"gait..frequency\" = [1.0]\n", "gait..frequency",
                "not a scene key"},
        BadSpec{"linked_no_keys", "scene = \"short.toml\"\n[grid]\nweb = { keys = [], values = [1.0] }\n", "grid.web.keys",
                "non-empty list"},
        BadSpec{"linked_no_values", "scene = \"short.toml\"\n[grid]\nweb = { keys = [\"gait.frequency\"] }\n", "grid.web.values",
                "missing"},
        BadSpec{"linked_unknown",
                "scene = \"short.toml\"\n[grid]\nweb = { keys = [\"gait.frequency\"], values = [1.0], vals = 2 }\n",
                "grid.web.vals", "not a sweep key"},
        BadSpec{
            "swept_twice",
            "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0]\nf = { keys = [\"gait.frequency\"], values = [2.0] }\n",
            "gait.frequency", "swept twice"},
        BadSpec{"set_not_a_table", "scene = \"short.toml\"\nset = 1\n[grid]\n\"gait.frequency\" = [1.0]\n", "set", "not a table"},
        BadSpec{"set_and_swept", "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0]\n[set]\n\"gait.frequency\" = 2.0\n",
                "set.gait.frequency", "also swept"},
        BadSpec{"set_unknown_key",
                "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0]\n[set]\n\"theory.max_td\" = 0.005\n", "theory.max_td",
                "did you mean"},
        BadSpec{"max_dt_beside_the_reference",
                "scene = \"short.toml\"\n[grid]\n\"gait.frequency\" = [1.0]\n[set]\n\"theory.max_dt\" = 0.005\n", "theory.max_dt",
                "runs beside the reference"},
        BadSpec{"bad_simulators", "scene = \"short.toml\"\nsimulators = \"bullet\"\n[grid]\n\"gait.frequency\" = [1.0]\n",
                "simulators", "\"bullet\""},
        BadSpec{"bad_keep", "scene = \"short.toml\"\nkeep = 3\n[grid]\n\"gait.frequency\" = [1.0]\n", "keep", "not a string"},
        BadSpec{"sample_no_method",
                "scene = \"short.toml\"\n[sample]\ncount = 3\nseed = 1\n[sample.ranges]\n\"gait.frequency\" = [0.5, 1.0]\n",
                "sample.method", "is missing"},
        BadSpec{"sample_bad_method",
                "scene = \"short.toml\"\n[sample]\nmethod = \"sobol\"\ncount = 3\nseed = 1\n[sample.ranges]\n\"gait.frequency\" "
                "= [0.5, 1.0]\n",
                "sample.method", "latin_hypercube"},
        BadSpec{"sample_no_seed",
                "scene = \"short.toml\"\n[sample]\nmethod = \"random\"\ncount = 3\n[sample.ranges]\n\"gait.frequency\" = [0.5, "
                "1.0]\n",
                "sample.seed", "is missing"},
        BadSpec{"sample_zero_count",
                "scene = \"short.toml\"\n[sample]\nmethod = \"random\"\ncount = 0\nseed = 1\n[sample.ranges]\n\"gait.frequency\" "
                "= [0.5, 1.0]\n",
                "sample.count", ">= 1"},
        BadSpec{"sample_no_ranges", "scene = \"short.toml\"\n[sample]\nmethod = \"random\"\ncount = 3\nseed = 1\n",
                "sample.ranges", "missing or empty"},
        BadSpec{"sample_unknown",
                "scene = \"short.toml\"\n[sample]\nmethod = \"random\"\ncount = 3\nseed = 1\npoints = "
                "2\n[sample.ranges]\n\"gait.frequency\" = [0.5, 1.0]\n",
                "sample.points", "not a sweep key"},
        BadSpec{"range_reversed",
                "scene = \"short.toml\"\n[sample]\nmethod = \"random\"\ncount = 3\nseed = 1\n[sample.ranges]\n\"gait.frequency\" "
                "= [1.0, 0.5]\n",
                "sample.ranges.gait.frequency", "low < high"},
        BadSpec{"range_size",
                "scene = \"short.toml\"\n[sample]\nmethod = \"random\"\ncount = 3\nseed = 1\n[sample.ranges]\n\"gait.frequency\" "
                "= [0.5]\n",
                "sample.ranges.gait.frequency", "1 entries"},
        BadSpec{"range_text",
                "scene = \"short.toml\"\n[sample]\nmethod = \"random\"\ncount = 3\nseed = 1\n[sample.ranges]\n\"gait.frequency\" "
                "= [\"a\", 1.0]\n",
                "sample.ranges.gait.frequency", "not a finite number"},
        BadSpec{"range_outside_scene",
                "scene = \"short.toml\"\n[sample]\nmethod = \"random\"\ncount = 3\nseed = "
                "1\n[sample.ranges]\n\"gait.power_stroke_fraction\" = [0.5, 2.0]\n",
                "gait.power_stroke_fraction", "run "},
        BadSpec{"key_only_with_other_type", "scene = \"short.toml\"\n[grid]\n\"gait.phase_offset_deg\" = [30.0]\n",
                "gait.phase_offset_deg", "only used with"}),
    [](const ::testing::TestParamInfo<BadSpec>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace castor::app
