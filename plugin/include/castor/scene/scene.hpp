#pragma once
// A scene: everything one run needs, read from a TOML file (scenes/*.toml) plus --set overrides
// and validated before anything is simulated (scene_loader.hpp). Units: SI, angles in radians
// here (the file gives degrees where the key name ends in _deg).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "castor/core/euler.hpp"
#include "castor/core/types.hpp"
#include "castor/gait/gait.hpp"
#include "castor/hydro/body_cfd_fit.hpp"
#include "castor/hydro/current.hpp"
#include "castor/hydro/foot_coefficients.hpp"
#include "castor/hydro/hull_damping.hpp"
#include "castor/hydro/link_geometry.hpp"
#include "castor/robot/robot_model.hpp"
#include "castor/control/control_spec.hpp"
#include "castor/sensors/sensor_specs.hpp"

namespace castor::scene {

/// [simulation] gravity's default: g along world -z, m/s^2.
constexpr double kDefaultGravity_mps2 = 9.81;

/// [feet.<urdf link>]: a webbed foot.
struct FootSpec {
  int link = -1;  // robot model link index
  int leg = 0;    // index into Scene::leg_names: whose web schedule it follows
  double area_extended_m2 = 0.0;
  double area_contracted_m2 = 0.0;
  hydro::FootGeometry geometry;  // in the URDF link frame (origin at the link frame)
  hydro::CoefficientLaw coefficients;
};

/// [limb_drag.<urdf link>]: a limb segment's cross-flow drag (hydro/limb_drag.hpp's law).
struct LimbDragSpec {
  int link = -1;               // robot model link index
  hydro::LimbSegment segment;  // in the URDF link frame (origin at the link frame)
};

/// [body]: the hull, the robot model's root link.
struct BodySpec {
  Vec3 tow_force_B = Vec3::Zero();  // N, body frame, at the centre of mass
  hydro::CfdFit cfd;
  Vec3 centre_of_pressure_L = Vec3::Zero();  // body link frame, where the CFD force acts
  hydro::HullDamping damping;
  Vec6 added_mass = Vec6::Zero();  // [kg kg kg kg m^2 kg m^2 kg m^2]
  /// The file of castor cfd's coefficients that gave the keys the scene left out ("" for none).
  std::string coefficients_file;
};

/// [links.<urdf link>]: displaced volume and centre of buoyancy.
struct LinkBuoyancy {
  int link = -1;
  double volume_m3 = 0.0;
  Vec3 centre_L = Vec3::Zero();  // centre of buoyancy, link frame
  std::string source;            // "scene" or the mesh file it came from
};

/// [ballast]: a point mass carried by the body (physics.md 4.7). mass > 0: a weight (lead) of
/// that mass at `position_B`, with no inertia of its own about its centre. mass < 0: a float of
/// net buoyancy |mass| (closed-cell foam on the hull): it displaces |mass| / rho of water centred
/// at `position_B` and its own mass is neglected (foam is ~5 % of water's density), so it adds
/// buoyancy there and changes neither the body's mass nor its inertia.
struct Ballast {
  double mass_kg = 0.0;
  Vec3 position_B = Vec3::Zero();  // body link frame, m
};

struct DriveSpec {
  bool enabled = true;         // false: joints are free (passive), e.g. for conservation checks
  double bandwidth_hz = 40.0;  // closed-loop natural frequency of each joint's PD
  double damping_ratio = 1.0;
  bool feedforward = true;  // inverse-dynamics feed-forward torque
};

/// [theory]: options of the analytic posture model (physics.md 5). Defaults are the
/// theory at full fidelity; the paper's simplifications are switched on one at a time.
struct TheorySpec {
  enum class MassMatrix { urdf, paper_full, paper_diagonal };  // M_RB: from the URDF, (3-31), (3-32)
  enum class Kinematics { euler_rates, small_angle };          // eta' = J(eta) nu, or (3-41)
  MassMatrix mass_matrix = MassMatrix::urdf;
  Kinematics kinematics = Kinematics::euler_rates;
  bool body_motion_feedback = true;   // leg kinematics see the body's motion (the paper's 3-1...3-3 do not)
  bool hydrostatics = true;           // weight and buoyancy (the paper assumes a neutral body)
  bool point_masses = false;          // limb inertias dropped, as the paper's (2-1...2-3)
  bool foot_force_at_centre = false;  // one blade element whatever the scene's feet say (the paper)
  // Forces the paper leaves out (physics.md 4.6); false leaves one out of the theory even where
  // the scene's [hydro] has it (the ablation measures what each moves).
  bool limb_drag = true;
  bool foot_added_mass = true;
  bool munk_moment = true;
  // The theory's RK4 step when it runs alone (docs/physics.md §5), s: the largest step not above
  // this that divides the gait period; 0: simulation.dt. Beside the reference it steps with it.
  double max_dt_s = 0.0;
};

/// [render]: how `castor run --video` renders the run (the command line can override the camera).
struct RenderSpec {
  std::string camera = "follow";  // follow, side, top or fixed
  int width = 960, height = 540;  // pixels, even
  int fps = 30;
  std::vector<double> still_times_s;  // PNG stills at these times
  std::string gl = "auto";            // OpenGL context: egl, osmesa or auto (the first that works)
};

struct LimitsSpec {
  double max_speed_mps = 20.0;  // any link faster than this: the run has diverged
  double max_angular_speed_radps = 200.0;
  double max_tracking_error_rad = 0.5;
};

/// Where a key's value was written, as the loader's errors name it: the file (the scene, a base
/// scene, or "--set key=value") and the dotted key with its line.
struct KeyOrigin {
  std::string file;
  std::string where;
};

struct Scene {
  std::string path;         // the scene file
  std::string as_run_json;  // the scene table after overrides, as JSON text
  /// Every key the loader read, dotted, and where it was written: a check made after loading
  /// (reference/step_stability.hpp) names a key as the loader would. Empty for a scene built in code.
  std::map<std::string, KeyOrigin> key_origins;
  /// Every file the scene was made from, each once, in the order read: the scene file, the base
  /// scenes it extends, the URDF, the robot's meshes and the feet's coefficient tables (a sweep's
  /// run ids hash their contents). Empty for a scene built in code.
  std::vector<std::string> input_files;
  /// The keys a table of the scene left out and the defaults they took (dotted key, value as
  /// TOML), in the order read: docs/scene_keys.md gives every default. A scene written for an
  /// earlier castor takes the defaults of the keys added since (scene_loader.hpp defaultsNote).
  std::vector<std::pair<std::string, std::string>> defaults_taken;
  /// Deprecated keys the scene gave, which are read and range-checked so that it loads but change
  /// nothing (scene_loader.hpp ignoredKeysNote; docs/scene_keys.md marks them).
  std::vector<std::string> ignored_keys;

  // [simulation]
  double duration_s = 0.0;
  double dt_s = 0.0;
  Vec3 gravity_W = Vec3(0, 0, -kDefaultGravity_mps2);
  // [analysis]
  double settle_time_s = 10.0;
  /// [analysis] paper_scene: the scene is one of the paper's (sec. 4), so its ADAMS-vs-MATLAB
  /// errors are printed beside this run's; other robots and gaits get none.
  bool paper_scene = false;
  // [output]
  double sample_rate_hz = 100.0;

  // [robot]
  robot::RobotModel robot;
  bool fixed_base = false;
  Vec3 initial_position_W = Vec3::Zero();
  EulerZYX initial_attitude;
  Vec3 initial_velocity_W = Vec3::Zero();          // of the body frame origin, m/s
  Vec3 initial_angular_velocity_B = Vec3::Zero();  // the body's, body axes, rad/s (robot.initial_angular_velocity)

  // [fluid]
  double density_kgm3 = 1000.0;
  /// [fluid] kinematic_viscosity, m^2/s (default 1.0e-6, fresh water at 20 C). Neither simulator
  /// reads it (their coefficients are given); castor cfd makes its cases' Reynolds numbers with it.
  double kinematic_viscosity_m2ps = 1.0e-6;
  hydro::Current current;

  // [hydro]
  bool feet_forces = true;
  bool body_forces = true;  // CFD fit and hull damping
  bool buoyancy = true;
  bool added_mass = true;
  bool limb_drag = true;        // cross-flow drag of the [limb_drag.*] segments
  bool foot_added_mass = true;  // the webs' added mass normal to the web
  // The webs' added-mass law (hydro/web_added_mass.hpp): true, the whole law -d/dt(M_A v_r) and
  // the web's moment; false, only its acceleration part -M_A a_r (castor's earlier law, which
  // makes a mean thrust that the whole law cancels: kept for the ablation and validation).
  bool foot_added_mass_whole_law = true;
  bool munk_moment = true;  // the hull's added-mass Coriolis wrench (Munk moment)

  // [gait]
  gait::GaitParams gait;
  /// The legs, leg k named leg_names[k]: [gait.legs.NAME] in file order, else "left" and "right".
  std::vector<std::string> leg_names{"left", "right"};
  std::vector<gait::JointMotion> joint_motions;  // robot joint order

  BodySpec body;
  std::vector<FootSpec> feet;
  std::vector<LimbDragSpec> limb_drag_segments;  // empty when hydro.limb_drag = false
  std::vector<LinkBuoyancy> link_buoyancy;       // one per robot link, in link order
  // [ballast], already applied to robot.links[0] and link_buoyancy[0] (scene/ballast.hpp); the
  // body as the URDF and [links.body] give it is kept so another ballast can replace it.
  Ballast ballast;
  robot::Inertial body_without_ballast;
  LinkBuoyancy body_buoyancy_without_ballast;
  DriveSpec drive;
  LimitsSpec limits;
  TheorySpec theory;
  RenderSpec render;
  // [sensors.imu], [sensors.depth] (physics.md 4.8): absent tables leave the sensor off.
  sensors::SensorSetSpec sensors;
  // [control] (docs/physics.md §4.9): absent, or type = "none", the gait runs open loop.
  control::ControlSpec control;

  gait::Gait makeGait() const { return gait::Gait(gait, joint_motions); }
  std::size_t numSteps() const;
  /// Where `dotted_key` was written; for a key the loader did not read, the scene file and the key.
  KeyOrigin origin(const std::string& dotted_key) const;
  /// Steps between output samples.
  std::size_t sampleEvery() const;
};

}  // namespace castor::scene
