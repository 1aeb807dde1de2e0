// Tests for castor/scene/load_cache.hpp: a load through a LoadCache gives the scene a plain load
// gives, whatever the loads before it did, whichever thread it runs on, and reads a file again
// once it changes.

#include "castor/scene/load_cache.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "castor/core/errors.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::scene {
namespace {

namespace fs = std::filesystem;
const std::string kAlternate = std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml";

std::vector<Override> sets(const std::vector<std::string>& texts) {
  std::vector<Override> o;
  for (const std::string& t : texts) o.push_back(parseOverride(t));
  return o;
}

// Everything a load decides that the file and the overrides give, compared field by field where
// as_run_json (the merged tree) does not already say it.
void expectSameScene(const Scene& cached, const Scene& plain, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(cached.as_run_json, plain.as_run_json);
  EXPECT_EQ(cached.input_files, plain.input_files);
  EXPECT_EQ(cached.defaults_taken, plain.defaults_taken);
  ASSERT_EQ(cached.key_origins.size(), plain.key_origins.size());
  for (const auto& [key, origin] : plain.key_origins) {
    const auto it = cached.key_origins.find(key);
    ASSERT_NE(it, cached.key_origins.end()) << key;
    EXPECT_EQ(it->second.file, origin.file) << key;
    EXPECT_EQ(it->second.where, origin.where) << key;
  }
  EXPECT_EQ(cached.duration_s, plain.duration_s);
  EXPECT_EQ(cached.dt_s, plain.dt_s);
  EXPECT_EQ(cached.gait.frequency_hz, plain.gait.frequency_hz);
  EXPECT_EQ(cached.render.still_times_s, plain.render.still_times_s);
  ASSERT_EQ(cached.robot.links.size(), plain.robot.links.size());
  for (std::size_t l = 0; l < plain.robot.links.size(); ++l) {
    EXPECT_EQ(cached.robot.links[l].name, plain.robot.links[l].name);
    EXPECT_EQ(cached.robot.links[l].inertial.mass_kg, plain.robot.links[l].inertial.mass_kg);
  }
  EXPECT_EQ(cached.robot.warnings, plain.robot.warnings);
  ASSERT_EQ(cached.link_buoyancy.size(), plain.link_buoyancy.size());
  for (std::size_t l = 0; l < plain.link_buoyancy.size(); ++l) {
    EXPECT_EQ(cached.link_buoyancy[l].volume_m3, plain.link_buoyancy[l].volume_m3) << l;
    EXPECT_EQ(cached.link_buoyancy[l].centre_L, plain.link_buoyancy[l].centre_L) << l;
  }
  ASSERT_EQ(cached.feet.size(), plain.feet.size());  // in file order: the copies keep their lines
  for (std::size_t f = 0; f < plain.feet.size(); ++f) EXPECT_EQ(cached.feet[f].link, plain.feet[f].link) << f;
}

std::string errorOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Overrides that replace a value (twice), add a key to a table, add a table the scene lacks,
// replace an array and a whole table; each load is compared with a plain one, in this order, so
// that an override one load applied and the next did not would show.
const std::vector<std::vector<std::string>> kSequence = {
    {},
    {"gait.frequency=0.875", "gait.frequency=0.9125", "render.stills=[1.5]", "simulation.duration=12.5", "control.type=\"none\""},
    {},
    {"gait.frequency=1.3", "hydro.feet=false"},
    {"simulation.duration=7", "ballast={mass = 0.05, position = [0.0, 0.0, 0.0]}", "analysis={settle_time = 2.0}"},
    {"render.stills=[2.0, 3.0]"},
    {},
};

TEST(LoadCache, LoadsInSequenceEachGiveThePlainLoadsScene) {
  LoadCache cache;
  for (std::size_t k = 0; k < kSequence.size(); ++k) {
    const std::vector<Override> o = sets(kSequence[k]);
    const Scene cached = loadScene(kAlternate, o, cache);
    expectSameScene(cached, loadScene(kAlternate, o), "load " + std::to_string(k));
    if (k == 1) {
      EXPECT_DOUBLE_EQ(cached.gait.frequency_hz, 0.9125);
      EXPECT_EQ(cached.origin("gait.frequency").file, "--set gait.frequency=0.875");  // the first that names it
      EXPECT_NE(cached.as_run_json.find("\"control\""), std::string::npos);
    }
  }
  // An override that changed the first cached load is gone from the last.
  const Scene last = loadScene(kAlternate, {}, cache);
  EXPECT_EQ(last.as_run_json.find("\"control\""), std::string::npos);
  EXPECT_NE(last.duration_s, 12.5);
  EXPECT_NE(last.origin("fluid.density").file.find("beaver.toml"), std::string::npos) << last.origin("fluid.density").file;
  EXPECT_NE(last.origin("fluid.density").where.find("(line "), std::string::npos) << last.origin("fluid.density").where;
}

TEST(LoadCache, ALoadThatFailsGivesThePlainMessageAndLeavesTheNextLoadAsTheFileSays) {
  LoadCache cache;
  const Scene before = loadScene(kAlternate, {}, cache);
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"simulation.duration=30", "gait.frequency.x=1"},  // fails after an override was applied
           {"simulation.duration=30", "newtable.key=1"},      // after a table was created
           {"gait.frequency=-1"}}) {
    const std::vector<Override> o = sets(bad);
    const std::string cached = errorOf([&] { loadScene(kAlternate, o, cache); });
    EXPECT_FALSE(cached.empty()) << bad.back();
    EXPECT_EQ(cached, errorOf([&] { loadScene(kAlternate, o); }));
  }
  expectSameScene(loadScene(kAlternate, {}, cache), before, "after the failed loads");
}

TEST(LoadCache, AnErrorInTheFileNamesTheSameLineThroughTheCache) {
  // The copy a cached load works on keeps each key's file and line: the second cached load, from
  // the kept tree, names them as a plain load does.
  const std::string text = "extends = \"alternate.toml\"\n[gait]\nfrequency = 1.1\nfrequnecy_hz = 2\n";
  const std::string dir = std::string(CASTOR_SOURCE_DIR) + "/scenes";
  LoadCache cache;
  const std::string plain = errorOf([&] { parseScene(text, dir + "/typo.toml", dir); });
  EXPECT_NE(plain.find("(line 4)"), std::string::npos) << plain;
  for (int k = 0; k < 2; ++k) EXPECT_EQ(errorOf([&] { parseScene(text, dir + "/typo.toml", dir, {}, cache); }), plain);
}

TEST(LoadCache, LoadsOnSeveralThreadsGiveThePlainLoadsScenes) {
  std::vector<Scene> plain;
  for (const auto& s : kSequence) plain.push_back(loadScene(kAlternate, sets(s)));
  LoadCache cache;
  constexpr int kThreads = 4, kRounds = 3;
  std::vector<std::vector<Scene>> got(kThreads);
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t)
    pool.emplace_back([&, t] {
      for (int r = 0; r < kRounds; ++r)
        for (std::size_t k = 0; k < kSequence.size(); ++k)  // each thread starts elsewhere in the list
          got[t].push_back(loadScene(kAlternate, sets(kSequence[(k + t) % kSequence.size()]), cache));
    });
  for (std::thread& th : pool) th.join();
  for (int t = 0; t < kThreads; ++t)
    for (std::size_t i = 0; i < got[t].size(); ++i) {
      const std::size_t k = (i % kSequence.size() + t) % kSequence.size();
      expectSameScene(got[t][i], plain[k], "thread " + std::to_string(t) + ", load " + std::to_string(i));
    }
}

// A scene extending a copy of the shipped beaver.toml, in a folder of its own.
class EditedFiles : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "castor_load_cache_" + std::to_string(::getpid());
    fs::create_directories(dir_);
    std::ifstream beaver(std::string(CASTOR_SOURCE_DIR) + "/scenes/beaver.toml");
    std::stringstream base;
    base << beaver.rdbuf();
    base_ = base.str();
    // The copy's relative paths (meshes, tables) made absolute against the shipped scene's folder.
    const std::string root = "\"" + std::string(CASTOR_SOURCE_DIR) + "/";
    for (std::size_t at = base_.find("\"../"); at != std::string::npos; at = base_.find("\"../", at)) base_.replace(at, 4, root);
    writeBase(base_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void writeBase(const std::string& text) const { std::ofstream(dir_ + "/base.toml") << text; }
  // The base with its gait frequency set to `value` (the first "frequency = " is the gait's).
  std::string baseWithFrequency(const std::string& value) const {
    std::string text = base_;
    const std::size_t at = text.find("frequency = ");
    EXPECT_NE(at, std::string::npos);
    text.insert(at, "frequency = " + value + "\n#");
    return text;
  }
  const std::string child_ = "extends = \"base.toml\"\n[gait]\ntype = \"alternate\"\n";
  std::string dir_, base_;
};

TEST_F(EditedFiles, ABaseSceneEditedOnDiskIsReadAgain) {
  LoadCache cache;
  const Scene first = parseScene(child_, dir_ + "/child.toml", dir_, {}, cache);
  EXPECT_NE(first.gait.frequency_hz, 0.77);
  writeBase(baseWithFrequency("0.77"));  // a longer file, so its stamp changes whatever the clock
  const Scene second = parseScene(child_, dir_ + "/child.toml", dir_, {}, cache);
  EXPECT_DOUBLE_EQ(second.gait.frequency_hz, 0.77);
  expectSameScene(second, parseScene(child_, dir_ + "/child.toml", dir_), "after the edit");
}

TEST_F(EditedFiles, TheScenesOwnTextEditedIsReadAgain) {
  LoadCache cache;
  const Scene first = parseScene(child_, dir_ + "/child.toml", dir_, {}, cache);
  const std::string edited = child_ + "frequency = 0.66\n";
  const Scene second = parseScene(edited, dir_ + "/child.toml", dir_, {}, cache);
  EXPECT_NE(first.gait.frequency_hz, 0.66);
  EXPECT_DOUBLE_EQ(second.gait.frequency_hz, 0.66);
}

TEST_F(EditedFiles, ABaseWithItsStampUnchangedIsTakenFromTheCache) {
  // What the cache keys a base scene by is its size and modification time: an edit that keeps
  // both (same length, the old time put back) is not seen through the cache, and is without it.
  LoadCache cache;
  writeBase(baseWithFrequency("0.71"));
  const fs::file_time_type stamp = fs::last_write_time(dir_ + "/base.toml");
  EXPECT_DOUBLE_EQ(parseScene(child_, dir_ + "/child.toml", dir_, {}, cache).gait.frequency_hz, 0.71);
  writeBase(baseWithFrequency("0.72"));
  fs::last_write_time(dir_ + "/base.toml", stamp);
  EXPECT_DOUBLE_EQ(parseScene(child_, dir_ + "/child.toml", dir_, {}, cache).gait.frequency_hz, 0.71);
  EXPECT_DOUBLE_EQ(parseScene(child_, dir_ + "/child.toml", dir_).gait.frequency_hz, 0.72);
  EXPECT_DOUBLE_EQ(parseScene(child_, dir_ + "/child.toml", dir_, {}, *std::make_unique<LoadCache>()).gait.frequency_hz, 0.72);
}

}  // namespace
}  // namespace castor::scene
