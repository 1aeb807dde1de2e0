#include "hull_scene.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::validation {

namespace fs = std::filesystem;

std::vector<double> Recording::roll() const {
  std::vector<double> out;
  for (const auto& p : s) out.push_back(p.euler.roll_rad);
  return out;
}

std::vector<double> Recording::pitch() const {
  std::vector<double> out;
  for (const auto& p : s) out.push_back(p.euler.pitch_rad);
  return out;
}

Recording record(const scene::Scene& sc) {
  reference::ReferenceSimulation sim(sc);
  Recording rec;
  io::PostureSample prev = sim.posture(nullptr);
  rec.t.push_back(0.0);
  rec.s.push_back(prev);
  const std::size_t n = sc.numSteps();
  for (std::size_t i = 0; i < n; ++i) {
    sim.step();
    prev = sim.posture(&prev);
    rec.t.push_back(sim.time());
    rec.s.push_back(prev);
    if (!sim.divergence().empty()) break;
  }
  return rec;
}

double amplitudeFactor(double a) { return 1.0 + a * a / 16.0 + 11.0 * a * a * a * a / 3072.0; }

std::string tomlVector(const double* v, int n) {
  std::ostringstream s;
  s << std::setprecision(17) << "[";
  for (int i = 0; i < n; ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

namespace {

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string vec3(const Vec3& v) { return tomlVector(v.data(), 3); }
std::string vec6(const Vec6& v) { return tomlVector(v.data(), 6); }
std::string arr3(const std::array<double, 3>& v) { return tomlVector(v.data(), 3); }

}  // namespace

scene::Scene hullScene(const HullSpec& h, const std::string& dir) {
  fs::create_directories(dir);
  std::ostringstream urdf;
  urdf << std::setprecision(17);
  urdf << "<?xml version=\"1.0\"?>\n<robot name=\"hull\">\n  <link name=\"hull\">\n    <inertial>\n"
       << "      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <mass value=\"" << h.mass_kg << "\"/>\n"
       << "      <inertia ixx=\"" << h.inertia_kgm2.x() << "\" iyy=\"" << h.inertia_kgm2.y() << "\" izz=\"" << h.inertia_kgm2.z()
       << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>\n    </inertial>\n"
       << "    <visual><geometry><box size=\"0.28 0.2 0.126\"/></geometry></visual>\n  </link>\n</robot>\n";
  writeFile(fs::path(dir) / "hull.urdf", urdf.str());

  std::ostringstream t;
  t << std::setprecision(17) << std::boolalpha;
  t << "# Written by castor validate: a hull without limbs (hull.urdf).\n"
    << "[simulation]\nduration = " << h.duration_s << "\ndt = " << h.dt_s << "\ngravity = " << vec3(h.gravity_W) << "\n"
    << "[analysis]\nsettle_time = 0.0\n"
    << "[output]\nsample_rate = " << 1.0 / h.dt_s << "\n"
    << "[robot]\nurdf = \"hull.urdf\"\nfixed_base = false\ninitial_position = [0.0, 0.0, 0.0]\n"
    << "initial_rpy_deg = " << vec3(h.initial_rpy_deg) << "\ninitial_velocity = " << vec3(h.initial_velocity_W) << "\n"
    << "[fluid]\ndensity = " << h.density_kgm3 << "\ncurrent = " << vec3(h.current_W) << "\n";
  if (!h.gust_amplitude_W.isZero(0.0))
    t << "[fluid.current_gust]\namplitude = " << vec3(h.gust_amplitude_W) << "\nfrequency = " << h.gust_frequency_hz << "\n";
  t << "[hydro]\nfeet = false\nbody = " << h.body_forces << "\nbuoyancy = " << h.buoyancy << "\nadded_mass = " << h.added_mass
    << "\nlimb_drag = false\nfoot_added_mass = false\nmunk_moment = false\n"
    << "[body]\ntow_force = " << vec3(h.tow_force_B) << "\ncfd_fit_x = " << arr3(h.cfd_x) << "\ncfd_fit_y = " << arr3(h.cfd_y)
    << "\ncfd_fit_z = " << arr3(h.cfd_z) << "\ncfd_max_speed = 10.0\ncentre_of_pressure = [0.0, 0.0, 0.0]\n"
    << "damping_linear = " << vec6(h.damping_linear) << "\ndamping_quadratic = " << vec6(h.damping_quadratic)
    << "\nadded_mass = " << vec6(h.added) << "\n"
    << "[feet]\n"
    << "[links.hull]\nvolume = " << h.volume_m3 << "\ncentre_of_buoyancy = " << vec3(h.centre_of_buoyancy_B) << "\n"
    << "[gait]\ntype = \"none\"\nfrequency = 1.0\npower_stroke_fraction = 0.5\nramp_cycles = 0.0\n[gait.joints]\n";
  const fs::path scene_path = fs::path(dir) / "hull.toml";
  writeFile(scene_path, t.str());
  scene::Scene sc = scene::loadScene(scene_path.string());
  reference::checkStepStability(sc);
  return sc;
}

}  // namespace castor::validation
