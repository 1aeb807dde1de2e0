// Validation against published measurements (docs/physics.md §8): the webbed foot's
// normal-force coefficient against flat-plate data of the web's aspect ratio, read from
// data/validation/flat_plate_normal_force.csv (the citation is in the file). The castor side is a
// fixed-base mount with one plate on a held hinge, in a uniform current, run by the reference
// simulator with castor's steady-plate law (data/foot_coefficients/web_plate_scaled.csv, the
// thin-plate shape scaled to this data point); its normal force is read from the plugin's report.
// It checks the steady law and the plugin's table path; the shipped feet take the law fitted to
// the CFD of the moving web (web_cfd.csv), an unsteady stroke's, which web_history_cfd checks.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "cases.hpp"
#include "castor/core/errors.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::validation {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct PlatePoint {
  double alpha_deg, aspect_ratio, c_n, tolerance;
};

std::vector<PlatePoint> readPlateData(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the flat-plate data file");
  std::vector<PlatePoint> out;
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "alpha_deg,aspect_ratio,c_n,tolerance")
        throw InputError(path, "line " + std::to_string(n), "expected the header alpha_deg,aspect_ratio,c_n,tolerance");
      header = true;
      continue;
    }
    PlatePoint p{};
    char c1 = 0, c2 = 0, c3 = 0;
    std::istringstream s(line);
    if (!(s >> p.alpha_deg >> c1 >> p.aspect_ratio >> c2 >> p.c_n >> c3 >> p.tolerance) || c1 != ',' || c2 != ',' || c3 != ',')
      throw InputError(path, "line " + std::to_string(n), "expected four numbers separated by commas");
    out.push_back(p);
  }
  if (out.empty()) throw InputError(path, "", "has no data rows");
  return out;
}

// castor's steady-plate law, as a scene in scenes/ would write it.
const char* const kSteadyPlateLaw = " { model = \"table\", file = \"../data/foot_coefficients/web_plate_scaled.csv\" }";

double plateNormalCoefficient(const CaseContext& ctx, double alpha_deg, std::string law) {
  namespace fs = std::filesystem;
  fs::create_directories(ctx.work_dir);
  // A relative table path resolves against scenes/, as in a shipped scene: make it absolute here.
  if (const auto f = law.find("file"); f != std::string::npos) {
    const auto open = law.find('"', f), close = law.find('"', open + 1);
    if (open != std::string::npos && close != std::string::npos) {
      const std::string file = law.substr(open + 1, close - open - 1);
      if (!fs::path(file).is_absolute())
        law = law.substr(0, open + 1) + fs::absolute(fs::path(ctx.source_dir) / "scenes" / file).lexically_normal().string() +
              law.substr(close);
    }
  }
  std::ofstream(fs::path(ctx.work_dir) / "plate.urdf")
      << "<?xml version=\"1.0\"?>\n<robot name=\"plate\">\n"
      << "  <link name=\"mount\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" "
         "ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
      << "  <link name=\"plate\"><inertial><origin xyz=\"0 0 -0.04\"/><mass value=\"0.06\"/><inertia ixx=\"3e-5\" "
         "iyy=\"3e-5\" izz=\"2e-5\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
      << "  <joint name=\"hinge\" type=\"revolute\"><parent link=\"mount\"/><child link=\"plate\"/>"
         "<axis xyz=\"0 0 1\"/><limit lower=\"-1.6\" upper=\"1.6\" effort=\"0\" velocity=\"0\"/></joint>\n</robot>\n";
  // The hinge turns the web's normal (link x) in the horizontal plane: at offset theta the flow
  // along world x meets it at alpha = 90 deg - theta.
  const double U = 0.5, rho = 1000.0, A = 0.0048;
  std::ostringstream t;
  t << std::setprecision(17) << "[simulation]\nduration = 0.5\ndt = 0.001\ngravity = [0.0, 0.0, 0.0]\n"
    << "[analysis]\nsettle_time = 0.0\n[robot]\nurdf = \"plate.urdf\"\nfixed_base = true\n"
    << "[fluid]\ndensity = " << rho << "\ncurrent = [" << U << ", 0.0, 0.0]\n"
    << "[hydro]\nfeet = true\nbody = false\nbuoyancy = false\nadded_mass = false\nlimb_drag = false\nfoot_added_mass = "
       "false\nmunk_moment = false\n"
    << "[body]\ntow_force = [0.0, 0.0, 0.0]\ncfd_fit_x = [0.0, 0.0, 0.0]\ncfd_fit_y = [0.0, 0.0, 0.0]\n"
       "cfd_fit_z = [0.0, 0.0, 0.0]\ncfd_max_speed = 1.0\ncentre_of_pressure = [0.0, 0.0, 0.0]\n"
       "damping_linear = [0, 0, 0, 0, 0, 0]\ndamping_quadratic = [0, 0, 0, 0, 0, 0]\nadded_mass = [0, 0, 0, 0, 0, 0]\n"
    << "[feet.plate]\nleg = \"left\"\narea_extended = " << A << "\narea_contracted = " << A
    << "\ncentre = [0.0, 0.0, -0.04]\naxis = [0.0, 0.0, -1.0]\nnormal = [1.0, 0.0, 0.0]\nlength = 0.08\n"
       "blade_elements = 1\ncoefficients = "
    << law << "\n"
    << "[gait]\ntype = \"none\"\nfrequency = 1.0\npower_stroke_fraction = 0.5\nramp_cycles = 0.0\n"
    << "[gait.joints.hinge]\noffset_deg = " << 90.0 - alpha_deg << "\n";
  const fs::path scene_path = fs::path(ctx.work_dir) / "plate.toml";
  std::ofstream(scene_path) << t.str();
  const scene::Scene sc = scene::loadScene(scene_path.string());
  reference::checkStepStability(sc);
  reference::ReferenceSimulation sim(sc);
  for (std::size_t i = 0; i < sc.numSteps(); ++i) sim.step();
  const FootReport& f = sim.feet().at(0);
  const double theta = (90.0 - alpha_deg) * kPi / 180.0;
  const Vec3 n_W(std::cos(theta), std::sin(theta), 0.0);
  return std::abs((f.drag_N + f.lift_N).dot(n_W)) / (0.5 * rho * A * U * U);
}

std::vector<Row> footNormalForce(const CaseContext& ctx) {
  const std::string data = ctx.source_dir + "/data/validation/flat_plate_normal_force.csv";
  std::string law = kSteadyPlateLaw;
  if (ctx.corrupt) law = "\"flat_plate\"";
  std::vector<Row> rows;
  for (const PlatePoint& p : readPlateData(data)) {
    std::ostringstream q, src;
    q << "web C_N at alpha = " << p.alpha_deg << " deg";
    src << "published flat-plate C_N (aspect ratio " << p.aspect_ratio << ") in data/validation/flat_plate_normal_force.csv "
        << "(Hoerner 1965, Fluid-Dynamic Drag, ch. 3); castor's law:" << law;
    rows.push_back({"", q.str(), plateNormalCoefficient(ctx, p.alpha_deg, law), p.c_n, p.tolerance, src.str()});
  }
  return rows;
}

}  // namespace

std::vector<Case> publishedCases() {
  return {{"foot_normal_force", "castor's steady-plate foot law's normal-force coefficient vs published flat-plate data", true,
           footNormalForce}};
}

}  // namespace castor::validation
