#pragma once
// `castor modes` as a library call (docs/physics.md §4.10): the whole robot's roll, pitch and yaw
// modes from free decays, in both simulators. The gait is stopped with every joint held at its
// mean angle over a steady cycle (the webs extended, as with gait.type = "none"), the robot is
// released from rest with one perturbation (a roll or pitch angle, or a yaw rate), and the
// recorded angle is read as a damped oscillation:
//   extrema of the angle about its final value, spaced by half the damped period T_d;
//   their envelope |x_k| ~ exp(-sigma t_k), fitted by least squares on log |x_k|;
//   omega_n = sqrt(omega_d^2 + sigma^2), zeta = sigma / omega_n, T_n = 2 pi / omega_n.
// Yaw has no restoring moment, so no period: its figure is the e-folding time of the yaw rate.
// The hydrostatic figures come from the robot model at the same joint angles: the metacentric
// height (the whole robot's centre of buoyancy above its centre of mass, body axes) and the
// restoring stiffness rho g V GM it gives. The damping of the decays is every load the scene has
// switched on (hull damping, the CFD fit, the feet's and limbs' drag): amplitude-dependent where
// the damping is quadratic, so the initial amplitude is part of the result.

#include <string>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/scene/scene.hpp"

namespace castor::app {

struct ModeEstimate {
  std::string axis;               // "roll", "pitch" or "yaw"
  bool oscillatory = true;        // false for yaw (no restoring moment)
  double damped_period_s = 0.0;   // T_d, from the extrema's spacing
  double natural_period_s = 0.0;  // T_n = 2 pi / omega_n
  double damping_ratio = 0.0;     // zeta
  double decay_time_s = 0.0;      // 1 / sigma: the envelope's (yaw: the rate's) e-folding time
  double stroke_ratio = 0.0;      // stroke frequency / natural frequency (f T_n); 0 for yaw
  int extrema = 0;                // extrema the fit used (yaw: samples)
};

struct SimulatorModes {
  std::string simulator;  // "reference" or "theory"
  std::vector<ModeEstimate> modes;
};

struct ModesOptions {
  double angle_deg = 5.0;           // initial roll or pitch
  double yaw_rate_radps = 0.5;      // initial yaw rate
  double duration_s = 12.0;         // of each decay
  double min_amplitude_deg = 0.02;  // extrema smaller than this are not read (noise of the final value)
};

struct ModesReport {
  double stroke_frequency_hz = 0.0;
  double mass_kg = 0.0;                      // the robot's, ballast included
  double displaced_mass_kg = 0.0;            // rho V, every link
  Vec3 buoyancy_from_mass_B = Vec3::Zero();  // centre of buoyancy minus centre of mass, body axes, m
  double metacentric_height_m = 0.0;         // its z component (fully submerged: GM = BG)
  std::vector<double> joint_mean_rad;        // the held joint angles, model order
  ModesOptions options;
  std::vector<SimulatorModes> simulators;
};

/// The scene with its gait stopped: each joint at its mean angle over one steady cycle.
scene::Scene stoppedAtMeanAngles(const scene::Scene& scene);

/// Free decays of `scene` (with the gait stopped) in the reference and the theory. Throws
/// InputError for a fixed-base scene; a decay that diverges gives NaN figures for that mode.
ModesReport measureModes(const scene::Scene& scene, const ModesOptions& options = {});

std::string modesMarkdown(const ModesReport& report);
std::string modesJson(const ModesReport& report);

}  // namespace castor::app
