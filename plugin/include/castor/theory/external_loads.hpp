#pragma once
// Every load the water and gravity put on the robot, for the theory: the same pure force laws
// the reference's plugin calls (castor/hydro/), composed the same way (physics.md 2), from the
// link motion the theory computes instead of the motion Bullet integrates.
//   limbs  webbed-foot lift and drag (3-20) with the web area of the gait, net weight (weight
//          and buoyancy at the centre of buoyancy, physics.md 5 on 3-4), the limb segments'
//          cross-flow drag (hydro/limb_drag.hpp), and the webs' whole added-mass law
//          (hydro/web_added_mass.hpp): its velocity parts (the web opening and turning, and the
//          web's moment) from the link velocities, and -M_A a_r from the web centre's
//          acceleration in the link kinematics given (with the body's acceleration left out, that
//          is the part footAddedMassMatrix_W does not carry: the posture dynamics treat the rest
//          implicitly, as inertia)
//   body   CFD fit (3-29, 3-30, 3-36) at the centre of pressure and hull damping, tow force,
//          weight and buoyancy, the force of an accelerating current (Froude-Krylov plus
//          added mass), and the added mass's Munk wrench (hydro/munk_moment.hpp). The body's added-mass inertia is not here: the
//          posture dynamics treat it implicitly, as inertia (posture_dynamics.hpp).
// Every wrench is world frame, force at the link's centre of mass and moment about it. The loads
// are the scene's water (castor/hydro/water_loads.hpp, as the reference's water takes it), with
// the theory's own simplifications of scene::TheorySpec applied on top.

#include <vector>

#include "castor/core/types.hpp"
#include "castor/dynamics/newton_euler.hpp"
#include "castor/gait/gait.hpp"
#include "castor/hydro/body_load.hpp"
#include "castor/hydro/limb_drag.hpp"
#include "castor/hydro/link_loads.hpp"
#include "castor/hydro/water_loads.hpp"
#include "castor/scene/scene.hpp"

namespace castor::theory {

class ExternalLoads {
 public:
  /// model: the theory's copy of the robot (same links as scene.robot). Hydrostatics off means
  /// neither weight nor buoyancy anywhere (the paper's neutrally buoyant body).
  ExternalLoads(const scene::Scene& scene, const scene::TheorySpec& spec, const gait::Gait& gait, const robot::RobotModel& model);
  /// The same from the water's loads (scene::waterLoads).
  ExternalLoads(const hydro::WaterLoads& water, const scene::TheorySpec& spec, const gait::Gait& gait,
                const robot::RobotModel& model);

  /// Gravity the Newton-Euler recursion applies to every limb's mass (zero without hydrostatics).
  const Vec3& gravity_W() const { return gravity_W_; }

  /// Loads on every link except the root, from the outward pass's link kinematics; ext_W is
  /// resized to the number of links and ext_W[0] is left zero.
  void limbLoads(double t_s, const std::vector<dynamics::LinkKinematics>& links, std::vector<Wrench>& ext_W) const;
  /// limbLoads in two parts: the feet's and limbs' flow loads and the velocity parts of the webs'
  /// added mass, which depend on the links' velocities (ext_W resized and overwritten), then the
  /// webs' -M_A a_r, which follows their acceleration, and the buoyancy, added to ext_W. A new
  /// acceleration needs only the second.
  void velocityLoads(double t_s, const std::vector<dynamics::LinkKinematics>& links, std::vector<Wrench>& ext_W) const;
  void addAccelerationLoads(double t_s, const std::vector<dynamics::LinkKinematics>& links, std::vector<Wrench>& ext_W) const;

  struct BodyLoad {
    Wrench wrench_W;                // at the body's centre of mass
    bool cfd_extrapolated = false;  // the CFD fit was used past its fitted speed
  };
  /// The webs' added mass as inertia of the body's acceleration A = [a_O; alpha] (world axes, O at
  /// p_O_W): sum over feet of J^T m_a n n^T J with J = [1, -S(p)], p the web centre from O in the
  /// link kinematics given. Zero without foot added mass.
  Mat6 footAddedMassMatrix_W(double t_s, const std::vector<dynamics::LinkKinematics>& links, const Vec3& p_O_W) const;
  /// The web's added mass of foot f at time t_s, kg.

  /// Loads on the body (root link) moving with its centre of mass at p_com_W, velocity v_com_W.
  BodyLoad bodyLoad(double t_s, const Mat3& R_WB, const Vec3& p_com_W, const Vec3& v_com_W, const Vec3& omega_W) const;

 public:
  // The composition above, as data, for the body-frame evaluation (body_frame_dynamics.hpp)
  // that applies the same laws without the Newton-Euler recursion.
  using Foot = hydro::WaterLoads::Foot;  // URDF link frame
  struct Buoyancy {
    int link = -1;
    double displaced_mass_kg = 0.0;  // rho V
    Vec3 force_W = Vec3::Zero();     // rho V (-g)
    Vec3 centre_L = Vec3::Zero();    // link frame
  };
  const std::vector<Foot>& feet() const { return feet_; }
  using Limb = hydro::WaterLoads::Limb;  // URDF link frame
  const std::vector<Limb>& limbs() const { return limbs_; }
  /// Webs with added mass (the [feet.*] webs when hydro.foot_added_mass is on, whatever hydro.feet).
  const std::vector<Foot>& footMasses() const { return foot_masses_; }
  /// The web's added mass of foot f at time t_s, kg.
  double footAddedMass_kg(const Foot& f, double t_s) const;
  /// The web's added mass and its rate (kg/s) at time t_s, from the gait's analytic area rate;
  /// the rate is zero with the acceleration-only law (scene hydro.foot_added_mass_law).
  struct WebMass {
    double mass_kg = 0.0, rate_kgps = 0.0;
  };
  WebMass footAddedMassAndRate(const Foot& f, double t_s) const;
  /// True when the webs' added mass is the whole law (its velocity parts applied).
  bool footAddedMassWholeLaw() const { return foot_added_mass_whole_law_; }
  /// Every link's buoyancy (empty without hydrostatics), the body's included.
  const std::vector<Buoyancy>& buoyancy() const { return buoyancy_; }
  double density_kgm3() const { return density_kgm3_; }
  const hydro::Current& current() const { return current_; }
  /// The hull's loads bodyLoad applies (hydro::hullLoad_B), centre of pressure relative to the
  /// body's centre of mass.
  const hydro::HullLoadParams& hull() const { return hull_; }

 private:
  const gait::Gait& gait_;
  const robot::RobotModel& model_;
  double density_kgm3_;
  hydro::Current current_;
  Vec3 gravity_W_;
  std::vector<Foot> feet_;
  std::vector<Limb> limbs_;
  std::vector<Foot> foot_masses_;
  bool foot_added_mass_whole_law_ = true;
  std::vector<Buoyancy> buoyancy_;
  hydro::HullLoadParams hull_;   // centre of pressure relative to the body's centre of mass
  hydro::LinkLoads limb_loads_;  // feet_ and limbs_, URDF link frames
  std::vector<int> wet_links_;   // limb_loads_.links()
  // limbLoads' web areas, per foot; limbLoads is const but runs at every stage, so it reuses
  // this instead of allocating.
  mutable std::vector<double> foot_area_m2_;
};

}  // namespace castor::theory
