#pragma once
// One CFD case: a rigid body in water, held in a uniform stream (steady) or oscillated in one of
// its six degrees of freedom (unsteady), on one level of a systematically refined grid. Plain
// values; study.hpp makes them from a study file and a scene, case_writer.hpp turns one into an
// OpenFOAM case.
//
// Frames and signs. Everything is in the body frame B of docs/physics.md §3 (x forward, y left,
// z up; for the hull its link frame, origin at its centre of mass). `velocity_B` is the body's
// velocity through the water, body axes: the water streams past the body at -velocity_B. For
// the hull, incidence α and sideslip β set its direction: velocity_B = V (cos α cos β, sin β,
// sin α cos β), so a positive incidence is the hull moving up its own +z through the water.
// Forces and moments are the water's on the body, body axes, moments about `moment_point_B`.

#include <optional>
#include <string>
#include <vector>

#include "castor/cfd/rigid_motion.hpp"
#include "castor/core/types.hpp"
#include "castor/mesh/triangle_mesh.hpp"

namespace castor::cfd {

enum class BodyKind { sphere, plate, hull };

/// The flow model: laminar (no turbulence model) or Menter's k-omega SST (RANS, eddy viscosity).
enum class FlowModel { laminar, k_omega_sst };

/// The solid: its surface in body axes and the lengths the results are made dimensionless with.
struct BodyGeometry {
  BodyKind kind = BodyKind::sphere;
  mesh::TriangleMesh surface_B;        // closed, triangles counter-clockwise seen from the water
  Vec3 centre_B = Vec3::Zero();        // centre of its bounding box
  Vec3 extent_m = Vec3::Zero();        // bounding box edge lengths
  double length_m = 0.0;               // the length the grid and the domain scale with (its largest extent)
  double reference_length_m = 0.0;     // Re = V l / nu: sphere diameter, plate side, hull length
  double reference_area_m2 = 0.0;      // C_D = F / (1/2 rho V^2 A): frontal area
  Vec3 moment_point_B = Vec3::Zero();  // forces' moments are taken about this point
  bool sharp_edges = false;            // a plate: its edges are snapped to as features
  std::string source;                  // where the surface came from (a mesh file, or "castor: sphere")
  std::string source_sha256;           // of that file ("" for castor's own shapes)
};

/// A prescribed oscillation of one degree of freedom (body axes: 0..2 surge, sway, heave;
/// 3..5 roll, pitch, yaw about moment_point_B): q(t) = r(t) A sin(2 pi f t), with r a C2 ramp
/// from 0 to 1 over the first `ramp_cycles` cycles, so the motion starts from rest.
struct Oscillation {
  int dof = 0;
  double amplitude = 0.0;  // m (translations) or rad (rotations)
  double frequency_hz = 0.0;
  double cycles = 4.0;       // simulated, ramp included
  double ramp_cycles = 1.0;  // the analysis uses whole cycles after the ramp and one more
  int steps_per_cycle = 200;
};

/// A prescribed rigid motion of the whole mesh from a table (a web carried along the gait,
/// web_trajectory.hpp), repeating with a period: the analysis takes whole cycles after the first.
struct TabulatedMotion {
  std::vector<MotionSample> rows;  // from t = 0, one row past the end (the spline's)
  Vec3 centre_B = Vec3::Zero();    // CofG: the point the table's rotations turn about
  double period_s = 1.0;
  int steps_per_cycle = 200;
  double cycles = 3.0;
  double start_s = 0.0;        // the gait's time at the table's t = 0
  std::string foot;            // the foot link whose web it moves
  std::string scene_path;      // the scene whose gait the table follows
  std::size_t foot_index = 0;  // into the scene's feet
};

/// The grid: level 0 is the coarsest; every cell of level g + 1 is `ratio` times smaller than
/// its counterpart on level g (the background cells are scaled, the refinement levels kept).
struct GridSpec {
  int level = 1;
  double ratio = 1.4;
  double surface_cells_per_length = 64.0;  // body length / surface cell on level 1
  int prism_layers = 3;
};

struct CfdCase {
  std::string id;                                  // the case folder's name: letters, digits, '.', '-', '_', '+'
  int group = -1;                                  // the study's group it came from (study.hpp)
  double incidence_rad = 0.0, sideslip_rad = 0.0;  // of velocity_B, as above
  BodyGeometry body;
  Vec3 velocity_B = Vec3::Zero();  // the body's velocity through the water, m/s
  double density_kgm3 = 1000.0;
  double kinematic_viscosity_m2ps = 1.0e-6;
  FlowModel model = FlowModel::k_omega_sst;
  double turbulence_intensity = 0.01;  // of the oncoming stream (k = 3/2 (I V)^2)
  double eddy_viscosity_ratio = 1.0;   // nu_t / nu of the oncoming stream (sets omega)
  GridSpec grid;
  std::optional<Oscillation> oscillation;    // none (and no tabulated): steady (simpleFoam); else pimpleFoam on a moving mesh
  std::optional<TabulatedMotion> tabulated;  // a web along the gait
  int max_iterations = 1500;                 // steady: SIMPLE iterations at most
  double convergence_window = 0.1;           // steady: the last 10 % of the iterations
  double convergence_tolerance = 1e-3;       // ... over which the force may change by 0.1 % at most

  bool steady() const { return !oscillation && !tabulated; }
  double speed_mps() const { return velocity_B.norm(); }
  double reynolds() const { return speed_mps() * body.reference_length_m / kinematic_viscosity_m2ps; }
};

/// "surge", "sway", "heave", "roll", "pitch", "yaw"; InputError-free lookups for messages.
const char* dofName(int dof);
/// The index of a dof name, -1 if it is none of them.
int dofIndex(const std::string& name);

}  // namespace castor::cfd
