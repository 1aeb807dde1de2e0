#pragma once
// Time-step stability of the parts of a reference step that castor applies explicitly, from the
// state at the start of the step (semi-implicit Euler, as Bullet's btMultiBody steps): the joint
// drive's PD, the hull damping and CFD drag, and the anisotropic part of the added mass, which
// uses the last step's acceleration. checkStepStability refuses a scene that fails any of them;
// whoever builds the reference from a loaded scene (castor run, trim, sweep, validate, the
// Python module, addToWorld) calls it before anything is simulated. The *Ratio functions are the
// criteria, each a closed form.
//
// Each *Ratio is below 1 exactly when the linearised step is stable (Jury's criterion for the
// step's 2x2 recurrence), so 1 / ratio is the margin.

#include <limits>
#include <string>

#include "castor/hydro/body_cfd_fit.hpp"
#include "castor/hydro/hull_damping.hpp"
#include "castor/scene/scene.hpp"

namespace castor::reference {

/// x'' = -lambda (w^2 x + 2 zeta w x') stepped by semi-implicit Euler with step h (w h = omega_h):
/// stable iff lambda (w h)^2 + 4 lambda zeta (w h) < 4. Returns lambda (w h)(w h + 4 zeta) / 4.
double pdStepRatio(double lambda, double omega_h, double zeta);

/// v' = -(c v + M_lag a_prev) / m stepped by semi-implicit Euler with step h, a_prev the last
/// step's acceleration (explicit damping c and a lagged added mass M_lag on a mass m): stable iff
/// M_lag < m and c h + 2 M_lag < 2 m. Returns max(M_lag / m, (c h + 2 M_lag) / (2 m)).
double dampingStepRatio(double c, double h, double lagged_mass, double mass);

/// The longest step with dampingStepRatio below 1: (2 m - 2 M_lag) / c; zero when M_lag >= m (no
/// step is stable), infinity when c = 0.
double dampingStepLimit_s(double c, double lagged_mass, double mass);

/// The slope d|F|/d|u| of the CFD fit's surge drag at speed u >= 0, never below zero:
/// max(0, c1, c1 + 2 c2 u), N s/m (it is largest at the fastest speed for c2 >= 0).
double cfdSurgeSlope(const hydro::CfdFit& cfd, double speed_mps);

/// The hull's explicit damping on axis 0-5 (surge, sway, heave, roll, pitch, yaw) linearised at
/// `speed` (m/s, or rad/s for the rotations): d_lin + 2 d_quad speed, plus on surge
/// cfdSurgeSlope. N s/m or N m s.
double hullDampingSlope(const hydro::HullDamping& damping, const hydro::CfdFit& cfd, int axis, double speed);

/// How much stiffer the joint drive's PD acts than its gains assume: the largest lambda of
/// G x = lambda H x over the gait's postures (16 per cycle), where H is the joint-space inertia
/// the drive moves (on a floating base, with the base free to react: H = M_qq - M_qb M_bb^-1 M_bq)
/// and G the inertia its gains are scaled by (with feed-forward, the full M_qq the computed-torque
/// law multiplies by; without it, the diagonal of M_qq at the gait's offsets). 1 for a fixed base
/// with feed-forward; 0 for a robot without joints. Uses the robot with the folded added mass
/// and the webs' counter-inertia, as the reference simulator does.
double driveGainRatio(const scene::Scene& scene);

/// The counter-inertia that stabilises the webs' lagged added mass in the reference
/// (reference/web_counter_inertia.hpp) for this scene's feet, robot and gait; zero when
/// hydro.foot_added_mass is off. Body link axes, about its centre of mass, kg m^2.
Vec3 webCounterInertia_L(const scene::Scene& scene);

/// Throws an InputError if the scene's time step is too large for the joint drive (with a
/// factor-two margin on driveGainRatio, which is computed at sampled postures) or for any axis of
/// the hull's damping and lagged added mass at the speeds up to [limits]. The message names the
/// scene key to change where the loader would (the file or --set override, and its line) and the
/// largest stable value.
void checkStepStability(const scene::Scene& scene);

/// The longest internal step the scene's reference is stable for: the smallest of the joint
/// drive's limit (with checkStepStability's margin) and each hull axis's, with what sets it.
/// checkStepStability passes a scene whose simulation.dt is within it; castor::addToWorld refuses
/// every longer step the user's world takes (however stepSimulation is called).
struct StepLimit {
  double max_step_s = std::numeric_limits<double>::infinity();  // infinity: no explicit load limits it
  std::string binding;                                          // what sets it ("the joint drive (...)")
};
StepLimit stepLimit(const scene::Scene& scene);

}  // namespace castor::reference
