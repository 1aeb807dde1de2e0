#pragma once
// castor's foot law on a prescribed web motion, the motion a CFD web case imposes: the body held
// still in B with the water streaming past it at -U x_B (the robot swimming forward at U), the
// web carried along the gait (web_trajectory.hpp). The load is what the reference simulator's water
// applies to the foot at that motion (docs/physics.md §4.4, §4.6):
//   - quasi-steady lift and drag on the foot's blade elements (hydro/foot_force.hpp), each at its
//     own velocity relative to the water, with the scene's coefficient law, if [hydro] feet;
//   - the webs' added mass (hydro/web_added_mass.hpp), m_a = (8/3) rho (A/pi)^1.5 of the web area
//     on the schedule: the whole law F = -dP/dt and the moment -v_r x P, or its acceleration part
//     alone if [hydro] foot_added_mass_law says so, if [hydro] foot_added_mass.
// Forces in body axes, moments about the hip (the leg's first joint), as the CFD's forces on the
// web are read.

#include <cstddef>

#include "castor/cfd/web_trajectory.hpp"
#include "castor/core/types.hpp"
#include "castor/hydro/foot_coefficients.hpp"
#include "castor/scene/scene.hpp"

namespace castor::cfd {

struct WebLawLoad {
  double t_s = 0.0;
  Vec3 force_B_N = Vec3::Zero();               // the sum of the two below
  Vec3 moment_hip_B_Nm = Vec3::Zero();         // of the sum, about the hip
  Vec3 lift_drag_B_N = Vec3::Zero();           // quasi-steady lift and drag
  Vec3 added_mass_B_N = Vec3::Zero();          // the added-mass law's force
  Vec3 added_mass_moment_B_Nm = Vec3::Zero();  // its moment about the web centre
};

/// Which web area the law takes: the gait's schedule (what the simulators apply), or the extended
/// area throughout (what a CFD case of the rigid, extended web moves).
enum class WebArea { schedule, extended };

/// The load on `foot` (an index into scene.feet) at the motion `w`, the water streaming past the
/// body at -inflow_mps x_B.
WebLawLoad castorWebLoad(const scene::Scene& sc, std::size_t foot, const WebPose& w, double inflow_mps,
                         WebArea area = WebArea::schedule);

/// The parts of the law, given explicitly: the lift and drag with `law` (none if null) and the
/// added mass factor x the disk's (none if 0), the whole law or its acceleration part alone; the
/// extended web, or the area on the gait's schedule. What castorWebLoad applies with the scene's choices, and a fit's basis
/// (cfd/web_fit.hpp) with its own.
struct WebLawTerms {
  const hydro::CoefficientLaw* lift_drag = nullptr;
  double added_mass_factor = 0.0;
  bool whole_added_mass_law = true;
  WebArea area = WebArea::extended;
};
WebLawLoad webLoadWith(const scene::FootSpec& foot, double density_kgm3, const WebPose& w, double inflow_mps,
                       const WebLawTerms& terms);

}  // namespace castor::cfd
