// Tests the theory's part of plugin/src/app/run.cpp and the ablation (plugin/src/app/ablation.cpp)
// through the command line: `castor run` writes theory.csv with the reference's posture columns
// first and the comparison in summary.json, prints the table beside the paper's figures, and
// `--no-theory` leaves all of that out.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace castor {
namespace {

namespace fs = std::filesystem;

struct Output {
  int status = -1;
  std::string text;
};

Output shell(const std::string& cmd) {
  Output out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.text.append(buf, n);
  const int st = pclose(p);
  out.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("castor_theory_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string firstLine(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

const std::string kShort = " --set simulation.duration=3.0 --set analysis.settle_time=1.0";

TEST(RunComparison, WritesTheoryCsvSummaryAndTable) {
  const fs::path out = freshDir("run");
  const Output r =
      shell(std::string(CASTOR_BINARY) + " run " + CASTOR_SOURCE_DIR + "/scenes/alternate.toml --out " + out.string() + kShort);
  ASSERT_EQ(r.status, 0) << r.text;
  EXPECT_NE(r.text.find("Verification"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("yaw 4.46"), std::string::npos) << r.text;  // the paper's alternate yaw, pointed to the ablation

  const std::string header = firstLine(out / "theory.csv");
  EXPECT_EQ(header.rfind("t,x,y,z,roll,pitch,yaw,u,v,w,p,q,r,", 0), 0u) << header;
  for (const char* col :
       {"tau_left_hip_Nm", "tau_right_ankle_Nm", "hip_wrench_on_body_left_hip_Fx_B_N", "hip_wrench_on_body_total_Mz_B_Nm"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  EXPECT_EQ(firstLine(out / "reference.csv").rfind("t,x,y,z,roll,pitch,yaw,u,v,w,p,q,r,", 0), 0u);

  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  for (const char* a : {"roll", "pitch", "yaw"}) {
    EXPECT_TRUE(s["theory"]["amplitude_deg"][a].is_number()) << a;
    EXPECT_GE(s["comparison"]["max_abs_error_deg"][a].get<double>(), s["comparison"]["rms_error_deg"][a].get<double>()) << a;
    EXPECT_GE(s["comparison"]["whole_run"]["max_abs_error_deg"][a].get<double>(),
              s["comparison"]["max_abs_error_deg"][a].get<double>())
        << a;
  }
  EXPECT_EQ(s["comparison"]["settle_s"].get<double>(), 1.0);
  EXPECT_TRUE(s["comparison"]["joint_torque_error_Nm"]["max_abs"]["left_hip"].is_number());
  EXPECT_EQ(s["theory"]["status"], "completed");
  // The paper's figures for its own scene, from data/paper/published_results.json.
  EXPECT_EQ(s["comparison"]["paper_max_error_deg"]["yaw"].get<double>(), 4.46);
  // Full fidelity over a short run: the two simulators agree far inside the paper's errors.
  EXPECT_LT(s["comparison"]["whole_run"]["max_abs_error_deg"]["yaw"].get<double>(), 0.5);
  fs::remove_all(out);
}

TEST(RunComparison, AnotherSceneOnThePapersGaitGetsNoneOfThePapersFigures) {
  const fs::path out = freshDir("notpaper");
  const Output r = shell(std::string(CASTOR_BINARY) + " run " + CASTOR_SOURCE_DIR + "/scenes/alternate.toml --out " +
                         out.string() + kShort + " --set analysis.paper_scene=false");
  ASSERT_EQ(r.status, 0) << r.text;
  EXPECT_NE(r.text.find("Verification"), std::string::npos) << r.text;
  EXPECT_EQ(r.text.find("ADAMS"), std::string::npos) << r.text;
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_TRUE(s["comparison"].contains("max_abs_error_deg"));
  EXPECT_FALSE(s["comparison"].contains("paper_max_error_deg"));
  fs::remove_all(out);
}

TEST(RunComparison, NoTheorySkipsIt) {
  const fs::path out = freshDir("notheory");
  const Output r = shell(std::string(CASTOR_BINARY) + " run " + CASTOR_SOURCE_DIR + "/scenes/alternate.toml --no-theory --out " +
                         out.string() + kShort);
  ASSERT_EQ(r.status, 0) << r.text;
  EXPECT_FALSE(fs::exists(out / "theory.csv"));
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_FALSE(s.contains("theory"));
  EXPECT_FALSE(s.contains("comparison"));
  EXPECT_TRUE(s["reference"]["amplitude_deg"]["yaw"].is_number());
  fs::remove_all(out);
}

TEST(RunComparison, AblationPrintsARowPerVariant) {
  const fs::path out = freshDir("ablation");
  fs::create_directories(out);
  const Output r = shell(std::string(CASTOR_BINARY) + " ablation " + CASTOR_SOURCE_DIR + "/scenes/synchronous.toml --out " +
                         (out / "ablation.md").string() + " --set simulation.duration=1.0 --set analysis.settle_time=0.5");
  ASSERT_EQ(r.status, 0) << r.text;
  std::ifstream in(out / "ablation.md");
  std::stringstream md;
  md << in.rdbuf();
  for (const char* row :
       {"| full fidelity |", "| point-mass limbs (2-1...2-3) |", "| constant diagonal M_RB (3-32) |",
        "| legs on a still base (3-1...3-3) |", "| small-angle integration (3-41) |",
        "| one foot point at the web centre (3-20) |", "| paper's 5 simplifications, hydrostatics kept |",
        "| *paper, ADAMS vs MATLAB (compare with the row above)* |", "| paper's model term for term (3-36...3-41) |"})
    EXPECT_NE(md.str().find(row), std::string::npos) << row;
  fs::remove_all(out);
}

TEST(RunComparison, AblationListsEachDivergedVariantOnALineOfItsOwn) {
  // With the paper's body fit (scenes/paper_body.toml), whose lift the hull's own CFD does not
  // have, the paper's model term for term pitches the synchronous robot over; its speed passes
  // 20 m/s at about 13 s. Each diverged variant's message is a whole line of the report.
  const fs::path out = freshDir("ablation_diverged");
  fs::create_directories(out);
  const Output r = shell(std::string(CASTOR_BINARY) + " ablation " + CASTOR_SOURCE_DIR + "/scenes/paper_body.toml --out " +
                         (out / "ablation.md").string() +
                         " --set gait.type=synchronous --set simulation.duration=16 --set analysis.settle_time=2");
  ASSERT_EQ(r.status, 0) << r.text;
  std::ifstream in(out / "ablation.md");
  std::stringstream md;
  md << in.rdbuf();
  const std::string text = md.str();
  const std::string line = "\n- synchronous, paper's model term for term (3-36...3-41): diverged at t = ";
  const std::size_t at = text.find(line);
  ASSERT_NE(at, std::string::npos) << text;
  const std::size_t end = text.find('\n', at + 1);
  ASSERT_NE(end, std::string::npos) << "the divergence line is not ended";
  EXPECT_NE(text.substr(at, end - at).find("m/s"), std::string::npos) << text.substr(at);
  EXPECT_EQ(text.back(), '\n');
  fs::remove_all(out);
}

}  // namespace
}  // namespace castor
