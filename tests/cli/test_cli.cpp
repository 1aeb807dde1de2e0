// Tests tools/castor_main.cpp: the command line's outputs and exit statuses (0 done, 2 bad
// input, 3 diverged). The full bad-input corpus is in tests/reliability.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

// `env`: assignments put before the command ("NAME=value ...").
Result castor(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string(CASTOR_BINARY) + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

const std::string kScene = std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml";

// Per process, so that two test runs on one machine (two build trees) never share a folder.
std::string tmp(const std::string& name) {
  return (fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
}

}  // namespace

TEST(Cli, RunWritesDataAndSummary) {
  const std::string out = tmp("castor_cli_run");
  fs::remove_all(out);
  const Result r = castor("run " + kScene + " --out " + out + " --set simulation.duration=2 --set analysis.settle_time=1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out + "/reference.csv"));
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
}

TEST(Cli, FiguresAreWrittenIntoTheRunAndRecordedInItsSummary) {
  const std::string out = tmp("castor_cli_figures");
  fs::remove_all(out);
  // With a controller, so that its commands are drawn too.
  const Result r = castor("run " + kScene + " --out " + out +
                          " --figures --set simulation.duration=2 --set analysis.settle_time=1 --set control.type=heading_hold");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"posture.png", "posture_error.png", "joint_torques.png", "sensors.png", "commands.png"}) {
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
    EXPECT_GT(fs::exists(out + "/" + f) ? fs::file_size(out + "/" + f) : 0u, 10000u) << f;  // a drawn figure
  }
  // Published with the run, so the folder checks as one run with its figures (and its two CSVs).
  const Result check = castor("check " + out);
  EXPECT_EQ(check.status, 0) << check.output;
  EXPECT_NE(check.output.find("7 files match"), std::string::npos) << check.output;
  // The theory alone draws no reference: refused before anything runs.
  const Result theory_only = castor("run " + kScene + " --out " + out + "_t --figures --no-reference");
  EXPECT_EQ(theory_only.status, 2) << theory_only.output;
  EXPECT_NE(theory_only.output.find("--figures"), std::string::npos) << theory_only.output;
  fs::remove_all(out);
}

TEST(Cli, BadInputExitsWithStatusTwoAndOneMessage) {
  struct Case {
    std::string args, expect;
  };
  const std::string out = " --out " + tmp("castor_cli_bad");
  const std::vector<Case> cases = {
      {"run " + tmp("no_such_scene.toml") + out, "the scene file does not exist"},
      {"run " + kScene + out + " --set robot.urdf=\"missing.urdf\"", "does not exist"},
      {"run " + kScene + out + " --set gait.frequncy=1", "did you mean 'gait.frequency'"},
      {"run " + kScene + out + " --set simulation.dt=true", "simulation.dt"},
      {"run " + kScene + out + " --set simulation.dt=0", "simulation.dt"},
      {"run " + kScene + out + " --set simulation.dt=-0.001", "simulation.dt"},
      {"run " + kScene + out + " --set simulation.dt=100", "expected a number in [1e-06, 0.1] s"},
      {"run " + kScene + out + " --set fluid.density=0", "fluid.density"},
      {"run " + kScene + out + " --set feet.left_foot.area_extended=0", "feet.left_foot.area_extended"},
      {"run " + kScene + out + " --set novalue", "KEY=VALUE"},
  };
  for (const Case& c : cases) {
    const Result r = castor(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.args << "\n" << r.output;
  }
}

TEST(Cli, TomlSyntaxErrorNamesTheFileAndLine) {
  const std::string bad = tmp("castor_cli_syntax.toml");
  std::ofstream(bad) << "[simulation]\nduration = 4\ndt = = 0.001\n";
  const Result r = castor("run " + bad + " --out " + tmp("castor_cli_syntax"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(bad + ": line 3"), std::string::npos) << r.output;
}

TEST(Cli, ADivergingRunExitsWithStatusThreeAndKeepsItsData) {
  const std::string out = tmp("castor_cli_div");
  fs::remove_all(out);
  const Result r =
      castor("run " + kScene + " --out " + out +
             " --set simulation.duration=5 --set analysis.settle_time=1 --set body.tow_force=[300,0,0] --set limits.max_speed=1");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("diverged at t = "), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out + "/reference.csv"));
}

#if CASTOR_TEST_RENDER
TEST(Cli, VideoDoesNotChangeTheDataAndIsWritten) {
  // Determinism with and without video: rendering reads the finished files only.
  const std::string plain = tmp("castor_cli_novideo"), with = tmp("castor_cli_video");
  const std::string sets =
      " --set simulation.duration=2 --set analysis.settle_time=1 --set render.width=160 --set render.height=120"
      " --set render.fps=10 --set render.stills=[1.5]";
  fs::remove_all(plain);
  fs::remove_all(with);
  ASSERT_EQ(castor("run " + kScene + " --out " + plain + sets).status, 0);
  const Result r = castor("run " + kScene + " --out " + with + sets + " --video --camera side");
  ASSERT_EQ(r.status, 0) << r.output;
  auto read = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  for (const char* f : {"/reference.csv", "/theory.csv"}) EXPECT_TRUE(read(plain + f) == read(with + f)) << f;
  EXPECT_GT(fs::file_size(with + "/video.mp4"), 1000u);
  EXPECT_TRUE(fs::exists(with + "/video_t1.50s.png"));
  EXPECT_EQ(castor("run " + kScene + " --out " + with + " --camera side").status, 2);
}

// The renderer is a module loaded on the first render: a castor that does not render starts
// without OpenGL, LLVM and FFmpeg. glibc's LD_DEBUG=files lists every library a process loads.
// The sanitize preset preloads Mesa's driver, and with it LLVM, into every test process
// (CMakePresets.json, for LeakSanitizer): what castor itself loads is seen without that preload.
TEST(Cli, TheRendererIsLoadedOnlyToRender) {
  const Result plain = castor("--version", "LD_PRELOAD= LD_DEBUG=files");
  ASSERT_EQ(plain.status, 0) << plain.output;
  ASSERT_NE(plain.output.find("libstdc++"), std::string::npos) << "LD_DEBUG listed nothing:\n" << plain.output;
  for (const char* lib : {"libcastor_render", "libOSMesa", "libEGL", "libLLVM", "libavcodec", "libfreetype"})
    EXPECT_EQ(plain.output.find(lib), std::string::npos) << lib << " loaded by castor --version";

  const std::string run = tmp("castor_cli_render_module");
  fs::remove_all(run);
  ASSERT_EQ(castor("run " + kScene + " --out " + run + " --set simulation.duration=1 --set analysis.settle_time=0.5").status, 0);
  const Result drawn = castor("render " + run + " --width 64 --height 48 --fps 5 --still 0.5", "LD_DEBUG=files");
  EXPECT_EQ(drawn.status, 0) << drawn.output;
  EXPECT_NE(drawn.output.find("libcastor_render.so"), std::string::npos) << drawn.output;
  EXPECT_TRUE(fs::exists(run + "/video_t0.50s.png"));

  // A module that is missing or is not castor's: exit 1, naming the path and what went wrong.
  const Result missing = castor("render " + run + " --fps 5", "CASTOR_RENDER_MODULE=/nonexistent/libcastor_render.so");
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/libcastor_render.so: no such file"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("CASTOR_RENDER_MODULE"), std::string::npos) << missing.output;
  const Result foreign = castor("render " + run + " --fps 5", std::string("CASTOR_RENDER_MODULE=") + CASTOR_BINARY);
  EXPECT_EQ(foreign.status, 1) << foreign.output;
  EXPECT_NE(foreign.output.find(std::string(CASTOR_BINARY) + ": "), std::string::npos) << foreign.output;
  // Bad input found inside the module is still bad input (exit 2), with its message.
  const Result late = castor("render " + run + " --still 99");
  EXPECT_EQ(late.status, 2) << late.output;
  EXPECT_NE(late.output.find("t = 99 s is outside the run"), std::string::npos) << late.output;
  fs::remove_all(run);
}
#endif

TEST(Cli, TrimPrintsTheKeysAndWritesAScene) {
  const std::string out = tmp("castor_cli_trim") + ".toml";
  // paper_body.toml: the alternate gait that a ballast inside the hull levels (alternate.toml's
  // level lies 1 mm past the hull's nose).
  const Result r =
      castor("trim " + std::string(CASTOR_SOURCE_DIR) + "/scenes/paper_body.toml --set simulation.duration=14 --write " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("residual in the reference: mean vertical speed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[ballast]\nmass = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wrote " + out), std::string::npos) << r.output;
  const Result run = castor("run " + out + " --no-theory --out " + tmp("castor_cli_trim_run"));
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("mean vertical speed"), std::string::npos) << run.output;
  fs::remove(out);
  fs::remove_all(tmp("castor_cli_trim_run"));
}

TEST(Cli, TrimThatCannotLevelExitsWithStatusThreeAndSaysWhy) {
  const Result r = castor("trim " + kScene + " --set simulation.duration=12 --set fluid.density=1400");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("no ballast levels"), std::string::npos) << r.output;
  const Result w = castor("trim " + kScene + " --write /nonexistent_folder_castor/x.toml");
  EXPECT_EQ(w.status, 2) << w.output;
  EXPECT_NE(w.output.find("--write: its folder /nonexistent_folder_castor does not exist"), std::string::npos) << w.output;
}

TEST(Cli, VersionNamesCastorItsCommitBulletAndTheBuild) {
  const Result r = castor("--version");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("castor 0."), std::string::npos) << r.output;
  // A checkout gives a 40-hex commit (perhaps "-dirty"); elsewhere "unknown".
  const auto at = r.output.find("commit ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string commit = r.output.substr(at + 7, r.output.find('\n', at) - at - 7);
  // 40 hex digits, with "-dirty" after them when the tree had uncommitted changes.
  const std::size_t hex_end = commit.find_first_not_of("0123456789abcdef");
  const bool clean = hex_end == std::string::npos && commit.size() == 40;
  const bool dirty = hex_end == 40 && commit.substr(40) == "-dirty";
  EXPECT_TRUE(commit == "unknown" || clean || dirty) << commit;
  EXPECT_NE(r.output.find("Bullet 3."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("precision)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("compiler "), std::string::npos) << r.output;
}

TEST(Cli, BareCastorPrintsTheHelpWithExitStatusesAndExamples) {
  const Result bare = castor("");
  EXPECT_EQ(bare.status, 0) << bare.output;
  const Result help = castor("--help");
  EXPECT_EQ(help.status, 0) << help.output;
  EXPECT_EQ(bare.output, help.output);
  for (const char* s : {"run", "ablation", "Exit status: 0 done", "2 bad input", "3 the run diverged", "130 interrupted",
                        "castor run scenes/alternate.toml", "castor ablation scenes/alternate.toml"})
    EXPECT_NE(help.output.find(s), std::string::npos) << s << "\n" << help.output;
}

TEST(Cli, SummaryCarriesProvenance) {
  const std::string out = tmp("castor_cli_provenance");
  fs::remove_all(out);
  const Result r =
      castor("run " + kScene + " --out " + out + " --no-theory --set simulation.duration=0.5 --set analysis.settle_time=0.1");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out + "/summary.json");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Result version = castor("--version");
  const std::string commit =
      version.output.substr(version.output.find("commit ") + 7,
                            version.output.find('\n', version.output.find("commit ")) - version.output.find("commit ") - 7);
  const std::vector<std::string> expected = {
      "\"provenance\"",           "\"castor_version\": \"0.",         "\"git_commit\": \"" + commit + "\"",
      "\"bullet_version\": \"3.", "\"bullet_precision\": \"double\"", "\"compiler\": \"",
      "\"build_type\": \""};
  for (const std::string& s : expected) EXPECT_NE(summary.find(s), std::string::npos) << s;
  fs::remove_all(out);
}

// castor sweep --engine dask runs castor's sweep_dask.py, found beside castor's data (installed:
// share/castor/; the build tree: the source tree's tools/; tests/sweep/dask_test.sh and
// tools/test_packages.sh run it for real), or where CASTOR_SWEEP_DASK_HELPER says. Neither there:
// exit 2 before anything is submitted, naming where it looked.
TEST(Cli, DaskEngineWithoutItsHelperSaysWhereItLookedAndExitsTwo) {
  const std::string dir = tmp("castor_cli_dask_helper");
  fs::remove_all(dir);
  fs::create_directories(dir + "/data/scenes");  // a data folder without the helper
  std::ofstream(dir + "/sweep.toml") << "scene = \"" << kScene << "\"\n[grid]\n\"gait.frequency\" = [0.9, 1.1]\n";
  const std::string sweep = "sweep " + dir + "/sweep.toml --out " + dir + "/out --engine dask --scheduler tcp://127.0.0.1:1";

  const Result missing = castor(sweep, "CASTOR_SWEEP_DASK_HELPER=" + dir + "/no_such_helper.py");
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("CASTOR_SWEEP_DASK_HELPER"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find(dir + "/no_such_helper.py"), std::string::npos) << missing.output;

  const Result not_beside_data = castor(sweep, "env -u CASTOR_SWEEP_DASK_HELPER CASTOR_DATA_DIR=" + dir + "/data");
  EXPECT_EQ(not_beside_data.status, 2) << not_beside_data.output;
  EXPECT_NE(not_beside_data.output.find(dir + "/data/sweep_dask.py or " + dir + "/data/tools/sweep_dask.py"), std::string::npos)
      << not_beside_data.output;
  EXPECT_FALSE(fs::exists(dir + "/out/runs")) << "nothing is run without the helper";
  fs::remove_all(dir);
}
