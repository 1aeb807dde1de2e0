#include "castor/reference/water.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <LinearMath/btAlignedObjectArray.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include "bullet_convert.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/hydro/added_mass.hpp"
#include "castor/hydro/body_load.hpp"
#include "castor/hydro/buoyancy.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/limb_drag.hpp"
#include "castor/hydro/link_loads.hpp"
#include "castor/hydro/water_loads.hpp"
#include "castor/hydro/web_added_mass.hpp"
#include "castor/reference/bullet_robot.hpp"
#include "castor/reference/lagged_web_added_mass.hpp"
#include "castor/reference/tick_hooks.hpp"
#include "castor/scene/water_loads.hpp"

namespace castor {

namespace {

// Values checked against others are shown to ten digits, where a near miss still shows.
constexpr int kDigits = 10;
const char* const kAxis[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError("", "castor::addWater: " + where, what);
}

double bulletMass(const btMultiBody& mb, int link) { return link < 0 ? mb.getBaseMass() : mb.getLinkMass(link); }
Vec3 bulletInertia(const btMultiBody& mb, int link) {
  return reference::bt::toEigen(link < 0 ? mb.getBaseInertia() : mb.getLinkInertia(link));
}
// Bullet reads a link's mass and principal inertia afresh at every step.
void setBulletInertia(btMultiBody& mb, int link, double mass_kg, const Vec3& inertia_kgm2) {
  if (link < 0) {
    mb.setBaseMass(mass_kg);
    mb.setBaseInertia(reference::bt::toBt(inertia_kgm2));
  } else {
    mb.getLink(link).m_mass = mass_kg;
    mb.getLink(link).m_inertiaLocal = reference::bt::toBt(inertia_kgm2);
  }
}

std::string specName(const WaterSpecs& specs, std::size_t k) {
  const LinkWater& l = specs.links[k];
  return "specs.links[" + std::to_string(k) + "]" + (l.name.empty() ? "" : " ('" + l.name + "')");
}

// Every field of every spec against the multibody: the one validator of the Bullet water.
void checkSpecs(const btMultiBodyDynamicsWorld& world, const btMultiBody& mb, const WaterSpecs& specs) {
  bool in_world = false;
  for (int i = 0; i < world.getNumMultibodies(); ++i) in_world = in_world || world.getMultiBody(i) == &mb;
  if (!in_world) fail("multibody", "is not in this world (add it with world.addMultiBody first)");
  if (!(std::isfinite(specs.density_kgm3) && specs.density_kgm3 > 0.0))
    fail("specs.density_kgm3", "is " + numberText(specs.density_kgm3, kDigits) + "; expected a positive density in kg/m^3");
  if (!(specs.max_speed_mps >= 0.0) || !(specs.max_angular_speed_radps >= 0.0))
    fail("specs.max_speed_mps", "and max_angular_speed_radps must be speeds >= 0");
  const int n = mb.getNumLinks();
  std::set<int> seen;
  for (std::size_t k = 0; k < specs.links.size(); ++k) {
    const LinkWater& l = specs.links[k];
    const std::string at = specName(specs, k);
    if (l.link < -1 || l.link >= n)
      fail(at + ".link", "is " + std::to_string(l.link) + "; the multibody has links -1 (base) to " + std::to_string(n - 1));
    if (!seen.insert(l.link).second)
      fail(at + ".link", "link " + std::to_string(l.link) + " has a spec already; give one spec per link");
    const double m = bulletMass(mb, l.link);
    if (!std::isnan(l.mass_kg) && std::abs(l.mass_kg - m) > 1e-9 * std::max(1.0, std::abs(m)))
      fail(at + ".mass_kg", "is " + numberText(l.mass_kg, kDigits) + " kg but the multibody's link " + std::to_string(l.link) +
                                " has " + numberText(m, kDigits) + " kg: is the spec meant for another link?");
    if (!(std::isfinite(l.volume_m3) && l.volume_m3 >= 0.0))
      fail(at + ".volume_m3", "is " + numberText(l.volume_m3, kDigits) + "; expected a volume >= 0 in m^3");
    if (!l.centre_of_buoyancy.allFinite()) fail(at + ".centre_of_buoyancy", "is not finite");
    if (l.foot) {
      const FootWater& f = *l.foot;
      if (!f.area_schedule_m2 && !(std::isfinite(f.area_m2) && f.area_m2 > 0.0))
        fail(at + ".foot.area_m2",
             "is " + numberText(f.area_m2, kDigits) + "; expected a positive area in m^2 (or an area_schedule_m2)");
      if (std::abs(f.geometry.normal_L.norm() - 1.0) > 1e-6)
        fail(at + ".foot.geometry.normal_L",
             "has length " + numberText(f.geometry.normal_L.norm(), kDigits) + "; expected a unit vector");
      if (f.geometry.blade_elements < 1)
        fail(at + ".foot.geometry.blade_elements", "is " + std::to_string(f.geometry.blade_elements) + "; expected >= 1");
      if (f.geometry.blade_elements > 1 && (std::abs(f.geometry.axis_L.norm() - 1.0) > 1e-6 || !(f.geometry.length_m > 0.0)))
        fail(at + ".foot.geometry", "with several blade elements needs a unit axis_L and a positive length_m");
      if (!f.geometry.centre_L.allFinite()) fail(at + ".foot.geometry.centre_L", "is not finite");
    }
    for (std::size_t j = 0; j < l.limbs.size(); ++j) {
      const hydro::LimbSegment& g = l.limbs[j];
      const std::string seg = at + ".limbs[" + std::to_string(j) + "]";
      if (!g.start_L.allFinite()) fail(seg + ".start_L", "is not finite");
      if (!(std::abs(g.axis_L.norm() - 1.0) <= 1e-6))
        fail(seg + ".axis_L", "has length " + numberText(g.axis_L.norm(), kDigits) + "; expected a unit vector");
      if (!(std::isfinite(g.length_m) && g.length_m > 0.0))
        fail(seg + ".length_m", "is " + numberText(g.length_m, kDigits) + "; expected a positive length in m");
      if (!(std::isfinite(g.diameter_m) && g.diameter_m > 0.0))
        fail(seg + ".diameter_m", "is " + numberText(g.diameter_m, kDigits) + "; expected a positive diameter in m");
      if (!(std::isfinite(g.drag_coefficient) && g.drag_coefficient >= 0.0))
        fail(seg + ".drag_coefficient", "is " + numberText(g.drag_coefficient, kDigits) + "; expected >= 0");
    }
    if (l.hull) {
      const HullWater& h = *l.hull;
      if (!((h.damping.linear.array() >= 0.0).all() && (h.damping.quadratic.array() >= 0.0).all()))
        fail(at + ".hull.damping", "has a negative coefficient; damping must take energy out");
      if (!(h.cfd.max_speed_mps > 0.0))
        fail(at + ".hull.cfd.max_speed_mps", "is " + numberText(h.cfd.max_speed_mps, kDigits) + "; expected > 0");
      if (!h.centre_of_pressure.allFinite() || !h.tow_force_N.allFinite()) fail(at + ".hull", "has a non-finite vector");
      if (!(h.added_mass.array() >= 0.0).all() || !h.added_mass.allFinite())
        fail(at + ".hull.added_mass", "has a negative or non-finite term; expected [kg kg kg kg m^2 kg m^2 kg m^2] >= 0");
      if (!h.R_LH.allFinite() || (h.R_LH.transpose() * h.R_LH - Mat3::Identity()).norm() > 1e-9 || h.R_LH.determinant() < 0.0)
        fail(at + ".hull.R_LH", "is not a rotation (orthonormal, determinant +1)");
    }
  }
}

// A hull's added mass as castor applies it, on a link of mass m (without the folded part) and
// principal inertia I: the folded part and the lagged remainder (hydro/added_mass.hpp).
struct HullInertia {
  hydro::AddedMassSplit split;
  double mass_kg = 0.0;              // the link's with the folded part
  Vec3 inertia_kgm2 = Vec3::Zero();  // likewise
};
HullInertia hullInertia(const HullWater& h, double m, const Vec3& I) {
  HullInertia out;
  out.split = hydro::splitAddedMass(h.added_mass);
  out.mass_kg = m + out.split.folded_mass_kg;
  out.inertia_kgm2 = I + out.split.folded_inertia_kgm2;
  return out;
}

// Whether a hull's fit and damping give any force at all (skipped when they cannot, which also
// keeps a hull without a fit from reporting one extrapolated).
bool hasFitOrDamping(const HullWater& h) {
  const auto zero = [](const std::array<double, 3>& c) { return c[0] == 0.0 && c[1] == 0.0 && c[2] == 0.0; };
  return !(zero(h.cfd.x) && zero(h.cfd.y) && zero(h.cfd.z) && h.damping.linear.isZero(0.0) && h.damping.quadratic.isZero(0.0));
}

}  // namespace

double FootReport::alpha_rad() const { return std::asin(sin_alpha); }

namespace {

// The scene's water (scene::waterLoads) in Bullet's frames: one LinkWater per link that carries
// a load (every link with every_link, in model order), its link index bullet_index(model link),
// its geometry moved by T_PL(model link) (the URDF link frame in the link's Bullet frame), the
// hull's axes the root's URDF axes. The feet's web areas follow `gait`, which the specs share.
// The webs' added mass is not among them (it is castor's own robot's, LaggedWebAddedMass).
WaterSpecs waterSpecsFromLoads(const hydro::WaterLoads& loads, const robot::RobotModel& model,
                               const std::function<robot::Pose(int)>& T_PL, const std::function<int(int)>& bullet_index,
                               const std::shared_ptr<const gait::Gait>& gait, bool every_link) {
  // Every link index names a link of the model (the rest is checked on the specs).
  const std::size_t n = model.links.size();
  const auto checkLink = [n](int link, const std::string& where) {
    if (link < 0 || static_cast<std::size_t>(link) >= n)
      throw InputError("", "castor::Water: loads." + where,
                       "is " + std::to_string(link) + "; the robot's model links are 0 (the body) to " + std::to_string(n - 1));
  };
  for (std::size_t k = 0; k < loads.feet.size(); ++k) checkLink(loads.feet[k].link, "feet[" + std::to_string(k) + "].link");
  for (std::size_t k = 0; k < loads.webs.size(); ++k) checkLink(loads.webs[k].link, "webs[" + std::to_string(k) + "].link");
  for (std::size_t k = 0; k < loads.limbs.size(); ++k) checkLink(loads.limbs[k].link, "limbs[" + std::to_string(k) + "].link");
  for (std::size_t k = 0; k < loads.buoyancy.size(); ++k)
    checkLink(loads.buoyancy[k].link, "buoyancy[" + std::to_string(k) + "].link");
  if (!(std::isfinite(loads.density_kgm3) && loads.density_kgm3 > 0.0))
    throw InputError("", "castor::Water: loads.density_kgm3",
                     "is " + numberText(loads.density_kgm3, kDigits) + "; expected a positive density in kg/m^3");
  WaterSpecs specs;
  specs.density_kgm3 = loads.density_kgm3;
  specs.current = loads.current;
  std::map<int, std::size_t> spec_of;
  const auto specFor = [&](int model_link) -> LinkWater& {
    auto it = spec_of.find(model_link);
    if (it != spec_of.end()) return specs.links[it->second];
    LinkWater l;
    l.link = bullet_index(model_link);
    l.name = model.links[static_cast<std::size_t>(model_link)].name;
    specs.links.push_back(l);
    spec_of[model_link] = specs.links.size() - 1;
    return specs.links.back();
  };
  if (every_link)
    for (std::size_t i = 0; i < model.links.size(); ++i) specFor(static_cast<int>(i));
  // The specs' geometry is in each link's principal frame P: hydro's fields keep the suffix _L of
  // the frame the laws run in, which on the Bullet side is P.
  for (const hydro::WaterLoads::Foot& f : loads.feet) {
    const robot::Pose T = T_PL(f.link);
    FootWater foot;
    foot.geometry = f.geometry_L;
    foot.geometry.centre_L = T * f.geometry_L.centre_L;
    foot.geometry.axis_L = T.linear() * f.geometry_L.axis_L;
    foot.geometry.normal_L = T.linear() * f.geometry_L.normal_L;
    foot.law = f.law;
    const hydro::WebSchedule web = f.web;
    foot.area_schedule_m2 = [gait, web](double t) { return web.area_m2(*gait, t); };
    specFor(f.link).foot = foot;
  }
  for (const hydro::WaterLoads::Limb& l : loads.limbs) {
    const robot::Pose T = T_PL(l.link);
    hydro::LimbSegment g = l.segment_L;
    g.start_L = T * l.segment_L.start_L;
    g.axis_L = T.linear() * l.segment_L.axis_L;
    specFor(l.link).limbs.push_back(g);
  }
  const hydro::WaterLoads::Hull& hl = loads.hull;
  if (hl.cfd_and_damping || !hl.tow_force_B.isZero(0.0) || !hl.added_mass.isZero(0.0) || every_link) {
    HullWater h;
    if (hl.cfd_and_damping) {
      h.cfd = hl.cfd;
      h.damping = hl.damping;
    }
    // The hull's axes are the root's URDF axes (body axes B): R_LH = R_PL.
    h.centre_of_pressure = hl.centre_of_pressure_L - model.links[0].inertial.com_L;
    h.tow_force_N = hl.tow_force_B;
    h.added_mass = hl.added_mass;
    h.munk_moment = hl.munk_moment;
    h.R_LH = T_PL(0).linear();
    specFor(0).hull = h;
  }
  for (const hydro::WaterLoads::Buoyancy& b : loads.buoyancy) {
    LinkWater& l = specFor(b.link);
    l.volume_m3 = b.volume_m3;
    l.centre_of_buoyancy = T_PL(b.link) * b.centre_L;
  }
  return specs;
}

}  // namespace

WaterSpecs waterSpecsFromScene(const scene::Scene& sc, const btMultiBody& mb, const std::map<std::string, int>& bullet_index) {
  if (sc.foot_added_mass && !sc.feet.empty())
    throw InputError(sc.path, "hydro.foot_added_mass",
                     "castor::addWater applies no added mass to the webs of a multibody it did not build (its lagged "
                     "form needs a counter-inertia folded into the body, docs/physics.md §4.6); set "
                     "hydro.foot_added_mass = false, or use castor::addToWorld");
  std::map<std::string, int> index = bullet_index;
  if (index.empty()) {
    if (mb.getBaseName()) index[mb.getBaseName()] = -1;
    for (int i = 0; i < mb.getNumLinks(); ++i)
      if (mb.getLink(i).m_linkName) index[mb.getLink(i).m_linkName] = i;
  }
  const hydro::WaterLoads loads = scene::waterLoads(sc);
  // Every link that carries a load is found by name and must have its URDF axes as principal
  // axes: its Bullet frame is then the URDF frame moved to the centre of mass.
  const auto key = [&](int link) -> std::string {
    const std::string& name = sc.robot.links[static_cast<std::size_t>(link)].name;
    for (const auto& f : loads.feet)
      if (f.link == link) return "feet." + name;
    for (const auto& l : loads.limbs)
      if (l.link == link) return "limb_drag." + name;
    return link == 0 ? "body" : "links." + name;
  };
  const auto bulletIndexOf = [&](int link) {
    const robot::Link& l = sc.robot.links[static_cast<std::size_t>(link)];
    const auto found = index.find(l.name);
    if (found == index.end())
      throw InputError(sc.path, key(link),
                       "link '" + l.name + "' is not a link of the multibody (" +
                           (bullet_index.empty() ? "by its link names" : "by the names in bullet_index") + ")");
    const Mat3& I = l.inertial.inertia_com_L;
    if ((I - Mat3(I.diagonal().asDiagonal())).norm() > 1e-12 * std::max(1e-300, I.norm()))
      throw InputError(sc.path, key(link),
                       "link '" + l.name +
                           "' has an inertia that is not diagonal in its URDF frame, so its Bullet "
                           "axes are not the URDF's; give its spec in code, in the multibody's link frame");
    return found->second;
  };
  const auto T_PL = [&](int link) {
    robot::Pose T = robot::Pose::Identity();
    T.translation() = -sc.robot.links[static_cast<std::size_t>(link)].inertial.com_L;
    return T;
  };
  WaterSpecs specs =
      waterSpecsFromLoads(loads, sc.robot, T_PL, bulletIndexOf, std::make_shared<const gait::Gait>(sc.makeGait()), false);
  for (LinkWater& l : specs.links) {
    for (std::size_t i = 0; i < sc.robot.links.size(); ++i)
      if (sc.robot.links[i].name == l.name) l.mass_kg = sc.robot.links[i].inertial.mass_kg;
    if (l.hull) l.hull->R_LH = Mat3::Identity();  // the URDF axes, checked principal above
  }
  specs.max_speed_mps = sc.limits.max_speed_mps;
  specs.max_angular_speed_radps = sc.limits.max_angular_speed_radps;
  return specs;
}

reference::StepLimit waterStepLimit(const btMultiBody& mb, const WaterSpecs& specs) {
  reference::StepLimit limit;
  const double current = specs.current.mean_W.norm() + specs.current.amplitude_W.norm() + specs.current.pulse_W.norm();
  for (std::size_t k = 0; k < specs.links.size(); ++k) {
    const LinkWater& l = specs.links[k];
    if (!l.hull || l.link < -1 || l.link >= mb.getNumLinks()) continue;
    // The least inertia the hull's loads act on: the link's own (Bullet's frame is principal),
    // with the folded added mass.
    const HullInertia in = hullInertia(*l.hull, bulletMass(mb, l.link), bulletInertia(mb, l.link));
    for (int i = 0; i < 6; ++i) {
      const bool rot = i >= 3;
      const double speed = rot ? specs.max_angular_speed_radps : specs.max_speed_mps + current;
      const double c = reference::hullDampingSlope(l.hull->damping, l.hull->cfd, i, speed);
      const double m = rot ? in.inertia_kgm2[i - 3] : in.mass_kg;
      const double lag = rot ? 0.0 : in.split.residual_mass_kg[i];
      const double h = reference::dampingStepLimit_s(c, lag, m);
      if (h < limit.max_step_s) {
        limit.max_step_s = h;
        limit.binding = std::string("the ") + kAxis[i] + " damping" + (lag > 0.0 ? " and lagged added mass" : "") +
                        " of the hull of " + specName(specs, k) + " (" + numberText(c, 3) +
                        (rot ? " N m s at specs.max_angular_speed_radps = " + numberText(specs.max_angular_speed_radps) + " rad/s"
                             : " N s/m at specs.max_speed_mps = " + numberText(specs.max_speed_mps) + " m/s") +
                        (lag > 0.0 ? ", " + numberText(lag, 3) + " kg lagged" : std::string()) + ", on the link's " +
                        numberText(m, 3) + (rot ? " kg m^2" : " kg") + ", applied explicitly)";
      }
    }
  }
  return limit;
}

struct Water::Laws {
  hydro::LinkLoads link_loads;  // the feet and limb segments, indexed by spec
  std::vector<hydro::FootLoad> foot_loads;
  struct Hull {
    std::size_t spec = 0;
    hydro::HullLoadParams params;
    hydro::AddedMassSplit added_mass;
    bool added_mass_active = false;              // a folded or residual part, or an accelerating current
    Vec3 folded_weight_cancel_W = Vec3::Zero();  // -(folded added mass) g: that mass has no weight
    bool axes_are_link_axes = true;              // R_LH is the identity (the product is skipped)
    Vec3 previous_v_W = Vec3::Zero();            // the link's centre of mass's velocity at the last call
  };
  std::vector<Hull> hulls;
};

struct Water::Scratch {
  btAlignedObjectArray<btVector3> omega, vel;  // per link + 1, each in its own link frame
};

Water::Water(btMultiBodyDynamicsWorld& world, btMultiBody& multibody, WaterSpecs specs)
    : world_(world),
      mb_(multibody),
      specs_(std::move(specs)),
      laws_(std::make_unique<Laws>()),
      scratch_(std::make_unique<Scratch>()) {
  checkSpecs(world_, mb_, specs_);
  // The hulls' added mass: what cannot be made stable is refused before the multibody changes.
  for (std::size_t k = 0; k < specs_.links.size(); ++k) {
    const LinkWater& l = specs_.links[k];
    if (!l.hull || l.hull->added_mass.isZero(0.0)) continue;
    const HullInertia in = hullInertia(*l.hull, bulletMass(mb_, l.link), bulletInertia(mb_, l.link));
    for (int i = 0; i < 3; ++i)
      if (!(in.split.residual_mass_kg[i] < in.mass_kg))
        fail(specName(specs_, k) + ".hull.added_mass",
             std::string(kAxis[i]) + ": the part above the folded isotropic added mass, " +
                 numberText(in.split.residual_mass_kg[i], 3) +
                 " kg, is applied from the last step's acceleration and is not below the link's " + numberText(in.mass_kg, 3) +
                 " kg with the folded part: each step would amplify the last, at any step; fold it into the multibody "
                 "(build the link with it) and give the rest here");
    if (!in.split.folded_inertia_kgm2.isZero(0.0) && !l.hull->R_LH.isIdentity(0.0))
      fail(specName(specs_, k) + ".hull.added_mass",
           "has a rotational part, which is folded into the link's principal inertia and so needs the hull's axes to be "
           "the link's (hull.R_LH the identity)");
  }
  const reference::StepLimit limit = waterStepLimit(mb_, specs_);
  const std::string advice =
      "Step the world with stepSimulation(dt, max_substeps, fixed_step) and fixed_step <= " + numberText(limit.max_step_s, 3) +
      " s, or lower specs.max_speed_mps";
  if (!(limit.max_step_s > 0.0)) fail("specs", limit.binding + " is stable for no step");
  const double h = reference::TickHooks::lastFixedStep_s(world_);
  if (h > limit.max_step_s * (1.0 + 1e-9))
    fail("world", "was last stepped with a fixed step of " + numberText(h, 10) + " s, longer than the " +
                      numberText(limit.max_step_s, 3) + " s that " + limit.binding + " is stable for. " + advice);
  // Fold the hulls' added mass into the multibody (undone in the destructor).
  for (const LinkWater& l : specs_.links) {
    if (!l.hull || l.hull->added_mass.isZero(0.0)) continue;
    const hydro::AddedMassSplit split = hydro::splitAddedMass(l.hull->added_mass);
    folded_.push_back({l.link, bulletMass(mb_, l.link), bulletInertia(mb_, l.link)});
    setBulletInertia(mb_, l.link, bulletMass(mb_, l.link) + split.folded_mass_kg,
                     bulletInertia(mb_, l.link) + split.folded_inertia_kgm2);
  }
  build();
  hooks_ = std::make_unique<reference::TickHooks>(world_);
  hooks_->keepForcesPerStep(mb_);  // the water's loads act for the internal step they were computed for
  if (std::isfinite(limit.max_step_s)) hooks_->limitStep(limit.max_step_s, "castor::addWater", limit.binding, advice);
  hooks_->add([this](double t, double dt) { apply(t, dt); });
}

Water::Water(btMultiBodyDynamicsWorld& world, reference::BulletRobot& robot, const hydro::WaterLoads& loads,
             const gait::Gait& gait, const Vec3& web_counter_inertia_kgm2)
    : world_(world),
      mb_(*robot.multiBody()),
      robot_(&robot),
      laws_(std::make_unique<Laws>()),
      scratch_(std::make_unique<Scratch>()) {
  const std::shared_ptr<const gait::Gait> schedule = std::make_shared<const gait::Gait>(gait);
  specs_ = waterSpecsFromLoads(
      loads, robot.model(), [&robot](int link) { return robot.T_LP(link).inverse(); }, &reference::BulletRobot::bulletIndex,
      schedule, /*every_link=*/true);
  checkSpecs(world_, mb_, specs_);
  // The robot must carry the folded added mass the water assumes: the water cancels that mass's
  // weight, so a robot built without it would rise.
  const hydro::AddedMassSplit split = hydro::splitAddedMass(loads.hull.added_mass);
  const Mat3 I_fold = Mat3(split.folded_inertia_kgm2.asDiagonal()) + Mat3(web_counter_inertia_kgm2.asDiagonal());
  if (std::abs(split.folded_mass_kg - robot.foldedBodyMass_kg()) > 1e-12 * std::max(1.0, split.folded_mass_kg) ||
      (I_fold - robot.foldedBodyInertia_L()).norm() > 1e-12 * std::max(1.0, I_fold.norm()))
    throw InputError("", "castor::Water: the robot's folded added mass",
                     "the water folds " + numberText(split.folded_mass_kg, kDigits) +
                         " kg of added mass into the body, but the BulletRobot was built with " +
                         numberText(robot.foldedBodyMass_kg(), kDigits) +
                         " kg (and the folded inertia, with the webs' counter-inertia, must match too); build it with "
                         "BulletRobot(model, fixed_base, T_W_root, folded mass, folded inertia), or use castor::addToWorld, "
                         "which does");
  std::vector<std::size_t> foot_order;  // the scene's feet in its order, for the reports
  for (const hydro::WaterLoads::Foot& f : loads.feet) foot_order.push_back(static_cast<std::size_t>(f.link));
  foot_spec_ = foot_order;
  build();
  webs_ = std::make_unique<reference::LaggedWebAddedMass>(robot, loads.webs, gait, loads.density_kgm3, loads.current,
                                                          web_counter_inertia_kgm2, loads.web_added_mass_whole_law);
}

const std::vector<hydro::WebAddedMassLoad>& Water::webAddedMass_W() const {
  static const std::vector<hydro::WebAddedMassLoad> none;
  return webs_ ? webs_->loads_W() : none;
}

void Water::build() {
  // The feet and limbs (hydro::LinkLoads' "link" is the spec's index), the feet in the order of
  // foot_spec_ if the constructor set it (the scene's), else in the specs' order.
  if (foot_spec_.empty())
    for (std::size_t k = 0; k < specs_.links.size(); ++k)
      if (specs_.links[k].foot) foot_spec_.push_back(k);
  std::vector<hydro::LinkLoads::Foot> feet;
  for (std::size_t k : foot_spec_)
    feet.push_back({static_cast<int>(k), specs_.links[k].foot->geometry, specs_.links[k].foot->law});
  std::vector<hydro::LinkLoads::Limb> limbs;
  for (std::size_t k = 0; k < specs_.links.size(); ++k)
    for (const hydro::LimbSegment& g : specs_.links[k].limbs) limbs.push_back({static_cast<int>(k), g});
  laws_->link_loads = hydro::LinkLoads(std::move(feet), std::move(limbs), specs_.density_kgm3);
  foot_area_m2_.resize(foot_spec_.size());
  laws_->foot_loads.resize(foot_spec_.size());
  foot_report_.resize(foot_spec_.size());
  steady_current_ = specs_.current.isSteady();
  // Buoyancy, with the world's gravity now (Bullet's, which it opposes).
  const Vec3 g_W = reference::bt::toEigen(world_.getGravity());
  vertical_buoyancy_ = g_W.x() == 0.0 && g_W.y() == 0.0;
  for (std::size_t k = 0; k < specs_.links.size(); ++k) {
    const LinkWater& l = specs_.links[k];
    if (l.volume_m3 > 0.0)
      buoyancy_.push_back({k, l.centre_of_buoyancy, hydro::buoyancyForce_W(specs_.density_kgm3, l.volume_m3, g_W)});
    if (!l.hull) continue;
    const HullWater& h = *l.hull;
    Laws::Hull hull;
    hull.spec = k;
    hull.params.cfd_and_damping = hasFitOrDamping(h);
    hull.params.body.cfd = h.cfd;
    hull.params.body.damping = h.damping;
    hull.params.body.r_cop_B = h.centre_of_pressure;
    hull.params.munk_moment = h.munk_moment;
    hull.params.added_mass_trans_kg = h.added_mass.head<3>();
    hull.params.tow_force_B = h.tow_force_N;
    hull.params.accelerating_current = !steady_current_;
    hull.params.rho_kgm3 = specs_.density_kgm3;
    hull.params.volume_m3 = l.volume_m3;
    hull.added_mass = hydro::splitAddedMass(h.added_mass);
    hull.added_mass_active =
        hull.added_mass.folded_mass_kg > 0.0 || !hull.added_mass.residual_mass_kg.isZero(0.0) || !steady_current_;
    hull.folded_weight_cancel_W = -hull.added_mass.folded_mass_kg * g_W;
    hull.axes_are_link_axes = h.R_LH == Mat3::Identity();
    laws_->hulls.push_back(hull);
  }
  states_.resize(specs_.links.size());
  wrench_W_.resize(specs_.links.size());
  scratch_->omega.resize(mb_.getNumLinks() + 1);
  scratch_->vel.resize(mb_.getNumLinks() + 1);
}

Water::~Water() {
  hooks_.reset();
  for (const Folded& f : folded_) setBulletInertia(mb_, f.link, f.mass_kg, f.inertia_kgm2);
}

double Water::time() const { return hooks_ ? hooks_->time() : 0.0; }

void Water::compute(double t_s, double dt_s) {
  // Each spec's link frame now: castor's robot shares one pass over its links with the joint
  // drive (BulletRobot::currentLinkStates); a multibody of yours is read link by link.
  if (robot_) {
    const std::vector<reference::LinkState>& ls = robot_->currentLinkStates();
    for (std::size_t k = 0; k < states_.size(); ++k) {
      const reference::LinkState& s = ls[k];
      states_[k] = {s.p_WPo, s.R_WP, s.v_W, s.omega_W};
    }
  } else {
    mb_.compTreeLinkVelocities(&scratch_->omega[0], &scratch_->vel[0]);
    for (std::size_t k = 0; k < specs_.links.size(); ++k) {
      const int i = specs_.links[k].link;
      RigidState& s = states_[k];
      s.p_WLo = reference::bt::toEigen(mb_.localPosToWorld(i, btVector3(0, 0, 0)));
      for (int c = 0; c < 3; ++c) {
        btVector3 e(0, 0, 0);
        e[c] = 1.0;
        s.R_WL.col(c) = reference::bt::toEigen(mb_.localDirToWorld(i, e));
      }
      s.v_W = s.R_WL * reference::bt::toEigen(scratch_->vel[i + 1]);
      s.omega_W = s.R_WL * reference::bt::toEigen(scratch_->omega[i + 1]);
    }
  }
  for (Wrench& w : wrench_W_) w = Wrench{};
  const Vec3 v_c_W = steady_current_ ? specs_.current.mean_W : specs_.current.velocity_W(t_s);
  // The body's acceleration over the last step: its velocities' change since the last call, over
  // that step's length (steps may differ in length when the user's world takes variable steps).
  const bool lagged = has_previous_ && previous_dt_s_ > 0.0;

  // Webbed feet (3-20) and the limb segments' cross-flow drag (docs/physics.md §4.6), each link in
  // its own frame (hydro::LinkLoads).
  if (!laws_->link_loads.empty()) {
    for (std::size_t f = 0; f < foot_spec_.size(); ++f) {
      const FootWater& foot = *specs_.links[foot_spec_[f]].foot;
      foot_area_m2_[f] = foot.area_schedule_m2 ? foot.area_schedule_m2(t_s) : foot.area_m2;
    }
    laws_->link_loads.addWrenches_W([this](std::size_t k) -> const RigidState& { return states_[k]; }, v_c_W, foot_area_m2_,
                                    wrench_W_, &laws_->foot_loads);
    for (std::size_t f = 0; f < foot_spec_.size(); ++f) {
      const hydro::FootLoad& l = laws_->foot_loads[f];
      foot_report_[f] = {l.drag_N, l.lift_N, l.sin_alpha_centre, foot_area_m2_[f]};
    }
  }

  // castor's own robot: the webs' added mass, from the body's acceleration over the last step.
  if (webs_ && !webs_->empty()) {
    const RigidState& b = states_[0];
    Vec3 a_com_W = Vec3::Zero(), alpha_W = Vec3::Zero();
    if (lagged) {
      a_com_W = (b.v_W - previous_root_v_W_) * (1.0 / previous_dt_s_);
      alpha_W = (b.omega_W - previous_root_omega_W_) * (1.0 / previous_dt_s_);
    }
    webs_->addLoads(t_s, robot_->currentLinkStates(), a_com_W, alpha_W, wrench_W_);
  }

  // Hulls: CFD fit, hull damping, Munk wrench, tow force, an accelerating current's push
  // (hydro::hullLoad_B), added mass.
  for (Laws::Hull& hull : laws_->hulls) {
    const RigidState& s = states_[hull.spec];
    const HullWater& h = *specs_.links[hull.spec].hull;
    // Multiplying by an identity changes nothing, so it is skipped when the axes coincide.
    Mat3 R_WB_rotated;  // only when the hull's axes are not the link's
    const Mat3& R_WB = hull.axes_are_link_axes ? s.R_WL : (R_WB_rotated = s.R_WL * h.R_LH);
    const Vec3 a_c_B = steady_current_ ? Vec3::Zero() : Vec3(R_WB.transpose() * specs_.current.acceleration_W(t_s));
    const hydro::BodyHydroLoad hull_load =
        hydro::hullLoad_B(hull.params, R_WB.transpose() * (s.v_W - v_c_W), R_WB.transpose() * s.omega_W, a_c_B);
    cfd_extrapolated_ = cfd_extrapolated_ || hull_load.extrapolated;
    Wrench body_B = hull_load.wrench_B;
    Wrench& w = wrench_W_[hull.spec];
    // Added mass: the folded part is in Bullet's inertia; its weight is cancelled here, and the
    // anisotropic remainder uses the last step's acceleration (an accelerating current's push,
    // (rho V + M_A) a_c, is in hull_load).
    if (hull.added_mass_active) {
      const Vec3 a_W = lagged ? Vec3((s.v_W - hull.previous_v_W) * (1.0 / previous_dt_s_)) : Vec3::Zero();
      body_B.force_N += hydro::residualAddedMassForce_B(hull.added_mass, R_WB.transpose() * a_W);
      w.force_N += hull.folded_weight_cancel_W;
    }
    hull.previous_v_W = s.v_W;
    w.force_N += R_WB * body_B.force_N;
    w.moment_Nm += R_WB * body_B.moment_Nm;
  }
  if (!states_.empty()) {
    previous_root_v_W_ = states_[0].v_W;
    previous_root_omega_W_ = states_[0].omega_W;
  }
  previous_dt_s_ = dt_s;
  has_previous_ = true;

  // Buoyancy at each link's centre of buoyancy.
  for (const BuoyancyTerm& b : buoyancy_) {
    const RigidState& s = states_[b.spec];
    Wrench& w = wrench_W_[b.spec];
    w.force_N += b.F_W;
    if (vertical_buoyancy_) {
      // F = (0, 0, F_z): r x F = (r_y F_z, -r_x F_z, 0), so only two rows of R r are needed
      // (the full cross product with F_x = F_y = 0).
      const double F_z = b.F_W.z();
      w.moment_Nm.x() += s.R_WL.row(1).dot(b.r_P) * F_z;
      w.moment_Nm.y() -= s.R_WL.row(0).dot(b.r_P) * F_z;
    } else {
      w.moment_Nm += (s.R_WL * b.r_P).cross(b.F_W);
    }
  }
}

void Water::apply(double t_s, double dt_s) {
  compute(t_s, dt_s);
  if (robot_) {
    robot_->addLinkWrenches(wrench_W_);
    return;
  }
  for (std::size_t k = 0; k < specs_.links.size(); ++k) {
    const int i = specs_.links[k].link;
    const Wrench& w = wrench_W_[k];
    if (i < 0) {
      mb_.addBaseForce(reference::bt::toBt(w.force_N));
      mb_.addBaseTorque(reference::bt::toBt(w.moment_Nm));
    } else {
      mb_.addLinkForce(i, reference::bt::toBt(w.force_N));
      mb_.addLinkTorque(i, reference::bt::toBt(w.moment_Nm));
    }
  }
}

std::unique_ptr<Water> addWater(btMultiBodyDynamicsWorld& world, btMultiBody& multibody, WaterSpecs specs) {
  return std::make_unique<Water>(world, multibody, std::move(specs));
}

}  // namespace castor
