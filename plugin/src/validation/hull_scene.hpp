#pragma once
// A hull without limbs for the validation cases: a one-link URDF and a scene written into the
// case's folder (so a failing case can be rerun with `castor run`), loaded through the ordinary
// scene loader. Everything the closed forms need is in HullSpec, so the case's reference value is
// computed from the same numbers the scene file states.

#include <array>
#include <string>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/scene/scene.hpp"

namespace castor::validation {

struct HullSpec {
  double mass_kg = 3.28;  // the robot's body (physics.md 4.3)
  // Principal inertia of a uniform 280 x 200 x 126 mm box of that mass, m (b^2 + c^2) / 12 etc.
  Vec3 inertia_kgm2 = Vec3(3.28 / 12 * (0.2 * 0.2 + 0.126 * 0.126), 3.28 / 12 * (0.28 * 0.28 + 0.126 * 0.126),
                           3.28 / 12 * (0.28 * 0.28 + 0.2 * 0.2));
  double density_kgm3 = 1000.0;
  Vec3 gravity_W = Vec3(0, 0, -9.81);
  bool buoyancy = true;
  double volume_m3 = 3.28e-3;                    // neutral by default
  Vec3 centre_of_buoyancy_B = Vec3(0, 0, 0.03);  // body frame, from the centre of mass
  bool body_forces = false;                      // CFD fit and hull damping
  std::array<double, 3> cfd_x{0, 0, 0}, cfd_y{0, 0, 0}, cfd_z{0, 0, 0};
  Vec6 damping_linear = Vec6::Zero();
  Vec6 damping_quadratic = Vec6::Zero();
  bool added_mass = false;
  Vec6 added = Vec6::Zero();
  Vec3 tow_force_B = Vec3::Zero();
  Vec3 initial_rpy_deg = Vec3::Zero();
  Vec3 initial_velocity_W = Vec3::Zero();
  Vec3 current_W = Vec3::Zero();
  Vec3 gust_amplitude_W = Vec3::Zero();  // sinusoidal part of the current
  double gust_frequency_hz = 1.0;
  double duration_s = 10.0;
  double dt_s = 1e-3;
};

/// Writes dir/hull.urdf and dir/hull.toml and loads the scene.
scene::Scene hullScene(const HullSpec& spec, const std::string& dir);

/// A reference run's posture at every step.
struct Recording {
  std::vector<double> t;
  std::vector<io::PostureSample> s;
  std::vector<double> roll() const;
  std::vector<double> pitch() const;
};

/// Runs the scene's reference for its duration, sampling the posture every step; the recording
/// ends early if the run diverges (the case's figure then shows it).
Recording record(const scene::Scene& sc);

/// Period of an undamped pendulum-like oscillator of amplitude a (rad), relative to the
/// small-angle period: the elliptic-integral series 1 + a^2/16 + 11 a^4/3072.
double amplitudeFactor(double a);

/// TOML vector text "[a, b, c]" at full precision.
std::string tomlVector(const double* v, int n);

}  // namespace castor::validation
