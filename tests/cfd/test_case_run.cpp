// Tests plugin/src/cfd/case_run.cpp: a case folder that already holds a finished run of exactly
// this case (another castor cfd on the same folder finished it after this one planned it) is kept
// as it is: the case is not run again and the folder's files are not touched.
#include "castor/cfd/case_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "castor/cfd/body_geometry.hpp"
#include "castor/cfd/foam_runner.hpp"

using namespace castor;
using namespace castor::cfd;
namespace fs = std::filesystem;

namespace {

CfdCase plateCase() {
  CfdCase c;
  c.id = "plate-Re100000-g1";
  c.body = plateBody(0.1, 0.005);
  c.velocity_B = Vec3(1.0, 0.0, 0.0);
  c.density_kgm3 = 998.2;
  c.kinematic_viscosity_m2ps = 1.0034e-6;
  return c;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(CaseRun, AFolderThatHoldsThisCaseFinishedIsKeptAndNotRunAgain) {
  const fs::path dir = fs::temp_directory_path() / ("castor_case_run_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const CfdCase c = plateCase();
  for (const std::string status : {"completed", "diverged"}) {
    SCOPED_TRACE(status);
    const std::string summary = "{\"castor\": \"cfd case\", \"status\": \"" + status + "\", \"case_sha256\": \"" + hashOfCase(c) +
                                "\", \"message\": \"recorded by the test\"}";
    std::ofstream(dir / "summary.json") << summary;
    std::ofstream(dir / "forces.csv") << "iteration,fx_N\n1,-1.25\n";
    ASSERT_TRUE(caseFinished(dir.string(), hashOfCase(c)));
    // Tools that cannot run: were the case run again, its first tool would fail.
    const OpenFoam nowhere{(dir / "no_openfoam_here").string(), (dir / "no_openfoam_here").string()};
    const CaseOutcome r = runCase(c, nowhere, dir.string(), nullptr, "the test");
    EXPECT_EQ(r.status, std::string(status) == "completed" ? CaseStatus::completed : CaseStatus::diverged);
    EXPECT_EQ(readAll(dir / "summary.json"), summary);
    EXPECT_EQ(readAll(dir / "forces.csv"), "iteration,fx_N\n1,-1.25\n");
  }
  // A run of another case (its inputs changed) is not this case's: it would run again.
  CfdCase other = c;
  other.velocity_B.x() = 0.5;
  EXPECT_FALSE(caseFinished(dir.string(), hashOfCase(other)));
  fs::remove_all(dir);
}
