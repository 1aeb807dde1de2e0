#pragma once
// A CFD study file (data/cfd/studies/*.toml) and the cases it expands to. The water (density and
// kinematic viscosity) and the hull (the mesh of the robot's root link) come from a castor scene;
// the study lists groups of cases, each the product of the values its lists give:
//
//   scene = "../../../scenes/beaver.toml"    # relative to the study file
//   [defaults]                               # for every group (each may set its own)
//   levels = [1]                             # grid levels: 0 coarse, 1 middle, 2 fine
//   grid_ratio = 1.4                         # cell size ratio between levels (>= 1.3)
//   surface_cells_per_length = 64            # body length / surface cell, on level 1
//   prism_layers = 3
//   model = "k_omega_sst"                    # or "laminar"
//   max_iterations = 1500                    # steady cases
//   turbulence_intensity = 0.01              # of the oncoming stream
//   eddy_viscosity_ratio = 1.0               # nu_t / nu of the oncoming stream
//
//   [[sphere]]                               # a sphere in a stream
//   diameter = 0.1                           # m
//   reynolds = [1.0e4, 1.0e5]                # the stream's speed is Re nu / d
//   reference = "../reference/sphere_drag.csv"   # reynolds,cd (a published curve), and
//   tolerance = 0.15                             # the relative error the report accepts
//   [[plate]]                                # a square plate normal to a stream
//   side = 0.1                               # m
//   thickness = 0.004                        # m
//   reynolds = [1.0e5]
//   [[hull]]                                 # the hull in a stream
//   speed = [0.05, 0.1, 0.2]                 # m/s
//   incidence_deg = [0.0]                    # velocity (cos a cos b, sin b, sin a cos b), cfd_case.hpp
//   sideslip_deg = [0.0]
//   gci_speed = 0.2                          # with three levels: the speed of the grid study
//   gci_tolerance = 0.05
//   [[hull_oscillation]]                     # the hull oscillated about its centre of mass
//   dof = ["roll", "pitch"]                  # surge, sway, heave, roll, pitch, yaw
//   amplitude_deg = [5.0, 10.0]              # rotations (amplitude_m for translations)
//   frequency_hz = [1.0]
//   speed = [0.0]                            # forward speed, m/s
//   cycles = 4.0                             # simulated, the ramp included
//   ramp_cycles = 1.0
//   steps_per_cycle = 200
//   reference = "../reference/lamb_ellipsoid.csv"  # dof,added: potential-flow values to compare
//   [[plate_oscillation]]                    # a rectangular plate heaved normal to itself, still water
//   width = 0.06                             # m, along y
//   length = 0.08                            # m, along z
//   thickness = 0.002                        # m, along x (its normal, the oscillation's axis)
//   amplitude_m = [0.001, 0.004]
//   frequency_hz = [1.0]                     # and cycles, ramp_cycles, steps_per_cycle as above
//   reference = "../reference/plate_added_mass.csv"  # b_over_a,ca: m_a = ca rho (pi/4) a^2 b
//   [[web]]                                  # one foot's web along the scene's gait, the body held
//   foot = "left_foot"                       # in a stream: the [feet.<link>] whose web it is
//   speed = [0.11]                           # m/s, the robot's forward speed (the stream's)
//   thickness = 0.0025                       # m; the web's extended area and length are the scene's
//   cycles = 3.0                             # of the gait; the first is the start-up
//   start_cycle = 2                          # the gait's cycle the table starts at (default: after the ramp)
//   steps_per_cycle = 200
//   scene = "web_motions/sync.toml"          # optional: another gait of the same robot in the same
//                                            # water (default the study's scene); its stem joins the id
//   role = "fit"                             # or "hold_out": the histories the foot law is fitted to,
//                                            # or those the fitted law is checked on (cfd/web_fit.hpp)
//
// Case ids (the case folders' names) say what varies: sphere-Re10000-g1, plate-Re100000-g1,
// hull-u0.2-a7.5-b0-g1, hull-roll-A10-f1-u0-g1, plate-60x80x2mm-A1mm-f1-g1,
// web-left_foot-u0.11-g1, web-synchronous-left_foot-u0.2-g1. Everything wrong with a study is an InputError
// naming the file and the key, found before anything runs.

#include <string>
#include <vector>

#include "castor/cfd/cfd_case.hpp"
#include "castor/hydro/body_cfd_fit.hpp"
#include "castor/hydro/hull_damping.hpp"

namespace castor::cfd {

enum class GroupKind { sphere, plate, hull, hull_oscillation, plate_oscillation, web };
/// What a web group's histories are for: fitting castor's foot law, or checking the fitted law on
/// motions it never saw (cfd/web_fit.hpp).
enum class WebRole { fit, hold_out };

struct StudyGroup {
  GroupKind kind = GroupKind::sphere;
  std::string table;           // "sphere[0]", for messages and reports
  std::string reference_path;  // resolved; "" without one
  double tolerance = 0.0;      // relative; 0 without a reference
  double gci_speed_mps = 0.0;  // hull groups with three levels
  double gci_tolerance = 0.05;
  WebRole role = WebRole::fit;     // web groups
  std::vector<std::size_t> cases;  // indices into Study::cases
};

struct Study {
  std::string path, name;  // the study file and its stem
  std::string scene_path;
  double density_kgm3 = 0.0, kinematic_viscosity_m2ps = 0.0;
  bool viscosity_defaulted = false;         // the scene has no [fluid] kinematic_viscosity
  std::string hull_mesh, hull_mesh_sha256;  // when a group needs the hull
  // The scene's own hull coefficients, which the report sets beside the CFD's.
  hydro::CfdFit scene_fit;
  hydro::HullDamping scene_damping;
  Vec6 scene_added_mass = Vec6::Zero();
  Vec3 hull_centre_B = Vec3::Zero();  // centre of the hull's bounding box (an ellipsoid's centre)
  Vec3 hull_extent_m = Vec3::Zero();
  std::vector<StudyGroup> groups;
  std::vector<CfdCase> cases;
};

/// Reads the study and its scene and expands the cases. InputError on anything wrong.
Study loadStudy(const std::string& path);

}  // namespace castor::cfd
