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
#include "castor/hydro/buoyancy.hpp"
#include "castor/reference/tick_hooks.hpp"

namespace castor {

namespace {

// Values checked against others are shown to ten digits, where a near miss still shows.
constexpr int kDigits = 10;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError("", "castor::addWater: " + where, what);
}

double bulletMass(const btMultiBody& mb, int link) { return link < 0 ? mb.getBaseMass() : mb.getLinkMass(link); }

void checkSpecs(const btMultiBodyDynamicsWorld& world, const btMultiBody& mb, const WaterSpecs& specs) {
  bool in_world = false;
  for (int i = 0; i < world.getNumMultibodies(); ++i) in_world = in_world || world.getMultiBody(i) == &mb;
  if (!in_world) fail("multibody", "is not in this world (add it with world.addMultiBody first)");
  if (!(std::isfinite(specs.density_kgm3) && specs.density_kgm3 > 0.0))
    fail("specs.density_kgm3", "is " + numberText(specs.density_kgm3, kDigits) + "; expected a positive density in kg/m^3");
  const int n = mb.getNumLinks();
  std::set<int> seen;
  for (std::size_t k = 0; k < specs.links.size(); ++k) {
    const LinkWater& l = specs.links[k];
    const std::string at = "specs.links[" + std::to_string(k) + "]" + (l.name.empty() ? "" : " ('" + l.name + "')");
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
      if (g.strips < 1) fail(seg + ".strips", "is " + std::to_string(g.strips) + "; expected >= 1");
    }
    if (l.hull) {
      const HullWater& h = *l.hull;
      if (!((h.damping.linear.array() >= 0.0).all() && (h.damping.quadratic.array() >= 0.0).all()))
        fail(at + ".hull.damping", "has a negative coefficient; damping must take energy out");
      if (!(h.cfd.max_speed_mps > 0.0))
        fail(at + ".hull.cfd.max_speed_mps", "is " + numberText(h.cfd.max_speed_mps, kDigits) + "; expected > 0");
      if (!h.centre_of_pressure.allFinite() || !h.tow_force_N.allFinite()) fail(at + ".hull", "has a non-finite vector");
    }
  }
}

}  // namespace

reference::StepLimit waterStepLimit(const btMultiBody& mb, const WaterSpecs& specs) {
  static const char* const kAxis[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  reference::StepLimit limit;
  for (std::size_t k = 0; k < specs.links.size(); ++k) {
    const LinkWater& l = specs.links[k];
    if (!l.hull || l.link < -1 || l.link >= mb.getNumLinks()) continue;
    // The least inertia the hull's loads act on: the link's own (Bullet's frame is principal).
    const double m = bulletMass(mb, l.link);
    const btVector3 I = l.link < 0 ? mb.getBaseInertia() : mb.getLinkInertia(l.link);
    for (int i = 0; i < 6; ++i) {
      const bool rot = i >= 3;
      const double speed = rot ? specs.max_angular_speed_radps
                               : specs.max_speed_mps + specs.current.mean_W.norm() + specs.current.amplitude_W.norm() +
                                     specs.current.pulse_W.norm();
      const double c = reference::hullDampingSlope(l.hull->damping, l.hull->cfd, i, speed);
      const double h = reference::dampingStepLimit_s(c, 0.0, rot ? I[i - 3] : m);
      if (h < limit.max_step_s) {
        limit.max_step_s = h;
        limit.binding = std::string("the ") + kAxis[i] + " damping of the hull of specs.links[" + std::to_string(k) + "]" +
                        (l.name.empty() ? "" : " ('" + l.name + "')") + " (" + numberText(c, 3) +
                        (rot ? " N m s at specs.max_angular_speed_radps = " + numberText(specs.max_angular_speed_radps) + " rad/s"
                             : " N s/m at specs.max_speed_mps = " + numberText(specs.max_speed_mps) + " m/s") +
                        ", on the link's " + numberText(rot ? I[i - 3] : m, 3) + (rot ? " kg m^2" : " kg") +
                        ", applied explicitly)";
      }
    }
  }
  return limit;
}

struct Water::Scratch {
  btAlignedObjectArray<btVector3> omega, vel;  // per link + 1, each in its own link frame
};

Water::Water(btMultiBodyDynamicsWorld& world, btMultiBody& multibody, WaterSpecs specs)
    : world_(world), mb_(multibody), specs_(std::move(specs)), scratch_(std::make_unique<Scratch>()) {
  checkSpecs(world_, mb_, specs_);
  const reference::StepLimit limit = waterStepLimit(mb_, specs_);
  const std::string advice =
      "Step the world with stepSimulation(dt, max_substeps, fixed_step) and fixed_step <= " + numberText(limit.max_step_s, 3) +
      " s, or lower specs.max_speed_mps";
  const double h = reference::TickHooks::lastFixedStep_s(world_);
  if (h > limit.max_step_s * (1.0 + 1e-9))
    fail("world", "was last stepped with a fixed step of " + numberText(h, 10) + " s, longer than the " +
                      numberText(limit.max_step_s, 3) + " s that " + limit.binding + " is stable for. " + advice);
  std::vector<hydro::LinkLoads::Foot> feet;
  std::vector<hydro::LinkLoads::Limb> limbs;
  for (std::size_t k = 0; k < specs_.links.size(); ++k) {
    const LinkWater& l = specs_.links[k];
    const int spec = static_cast<int>(k);  // LinkLoads' "link" is the spec's index here
    if (l.foot) {
      feet.push_back({spec, l.foot->geometry, l.foot->law});
      foot_spec_.push_back(k);
    }
    for (const hydro::LimbSegment& g : l.limbs) limbs.push_back({spec, g});
    hydro::HullLoadParams p;
    if (l.hull) {
      p.cfd_and_damping = true;
      p.body.cfd = l.hull->cfd;
      p.body.damping = l.hull->damping;
      p.body.r_cop_B = l.hull->centre_of_pressure;  // link frame origin is the centre of mass
      p.tow_force_B = l.hull->tow_force_N;
    }
    hull_params_.push_back(p);
  }
  link_loads_ = hydro::LinkLoads(std::move(feet), std::move(limbs), specs_.density_kgm3);
  foot_area_m2_.resize(foot_spec_.size());
  states_.resize(specs_.links.size());
  wrench_W_.resize(specs_.links.size());
  scratch_->omega.resize(mb_.getNumLinks() + 1);
  scratch_->vel.resize(mb_.getNumLinks() + 1);
  hooks_ = std::make_unique<reference::TickHooks>(world_);
  hooks_->keepForcesPerStep(mb_);  // the water's loads act for the internal step they were computed for
  if (std::isfinite(limit.max_step_s)) hooks_->limitStep(limit.max_step_s, "castor::addWater", limit.binding, advice);
  hooks_->add([this](double t, double) { apply(t); });
}

Water::~Water() = default;

double Water::time() const { return hooks_->time(); }

void Water::apply(double t_s) {
  mb_.compTreeLinkVelocities(&scratch_->omega[0], &scratch_->vel[0]);
  const Vec3 g_W = reference::bt::toEigen(world_.getGravity());
  const Vec3 v_c_W = specs_.current.velocity_W(t_s);
  const Vec3 a_c_W = specs_.current.acceleration_W(t_s);
  const double rho = specs_.density_kgm3;
  for (std::size_t k = 0; k < specs_.links.size(); ++k) {
    const int i = specs_.links[k].link;
    // The link's Bullet frame in the world: its centre of mass, principal axes.
    RigidState& s = states_[k];
    s.p_W = reference::bt::toEigen(mb_.localPosToWorld(i, btVector3(0, 0, 0)));
    for (int c = 0; c < 3; ++c) {
      btVector3 e(0, 0, 0);
      e[c] = 1.0;
      s.R_WL.col(c) = reference::bt::toEigen(mb_.localDirToWorld(i, e));
    }
    s.v_W = s.R_WL * reference::bt::toEigen(scratch_->vel[i + 1]);
    s.omega_W = s.R_WL * reference::bt::toEigen(scratch_->omega[i + 1]);
  }
  for (std::size_t f = 0; f < foot_spec_.size(); ++f) {
    const FootWater& foot = *specs_.links[foot_spec_[f]].foot;
    foot_area_m2_[f] = foot.area_schedule_m2 ? foot.area_schedule_m2(t_s) : foot.area_m2;
  }
  std::fill(wrench_W_.begin(), wrench_W_.end(), Wrench{});
  // Feet and limb segments, each link's in its frame (hydro::LinkLoads, as the plugin).
  link_loads_.addWrenches_W([this](int k) -> const RigidState& { return states_[static_cast<std::size_t>(k)]; }, v_c_W,
                            foot_area_m2_, wrench_W_);
  for (std::size_t k = 0; k < specs_.links.size(); ++k) {
    const LinkWater& l = specs_.links[k];
    const int i = l.link;
    const RigidState& s = states_[k];
    Wrench& w = wrench_W_[k];
    if (l.hull) {
      const Wrench hull_B =
          hydro::hullLoad_B(hull_params_[k], s.R_WL.transpose() * (s.v_W - v_c_W), s.R_WL.transpose() * s.omega_W, Vec3::Zero())
              .wrench_B;
      w.force_N += s.R_WL * hull_B.force_N;
      w.moment_Nm += s.R_WL * hull_B.moment_Nm;
    }
    if (l.volume_m3 > 0.0) {
      const Vec3 F_W = hydro::buoyancyForce_W(rho, l.volume_m3, g_W);
      w.force_N += F_W;
      w.moment_Nm += (s.R_WL * l.centre_of_buoyancy).cross(F_W);
      // An accelerating current pushes a displaced volume with rho V a_c (Froude-Krylov).
      w.force_N += hydro::fluidAccelerationForce_B(rho, l.volume_m3, Vec3::Zero(), a_c_W);
    }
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

WaterSpecs waterSpecsFromScene(const scene::Scene& sc, const btMultiBody& mb, const std::map<std::string, int>& bullet_index) {
  if (sc.added_mass && !sc.body.added_mass.isZero(0.0))
    throw InputError(sc.path, "hydro.added_mass",
                     "castor::addWater applies no added mass to a multibody it did not build (the added mass has to be "
                     "folded into the multibody's inertia); set hydro.added_mass = false, or use castor::addToWorld");
  if (sc.foot_added_mass && sc.feet_forces && !sc.feet.empty())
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
  WaterSpecs specs;
  specs.density_kgm3 = sc.density_kgm3;
  specs.current = sc.current;
  specs.max_speed_mps = sc.limits.max_speed_mps;
  specs.max_angular_speed_radps = sc.limits.max_angular_speed_radps;
  std::map<int, std::size_t> spec_of_model_link;
  // The spec of a scene link: found by name, its geometry moved from the URDF link frame to the
  // centre of mass (the Bullet frame, assumed to keep the URDF link's axes).
  auto specFor = [&](int model_link, const std::string& key) -> LinkWater& {
    auto it = spec_of_model_link.find(model_link);
    if (it != spec_of_model_link.end()) return specs.links[it->second];
    const robot::Link& link = sc.robot.links[static_cast<std::size_t>(model_link)];
    const auto found = index.find(link.name);
    if (found == index.end())
      throw InputError(sc.path, key,
                       "link '" + link.name + "' is not a link of the multibody (" +
                           (bullet_index.empty() ? "by its link names" : "by the names in bullet_index") + ")");
    const Mat3& I = link.inertial.inertia_com_L;
    if ((I - Mat3(I.diagonal().asDiagonal())).norm() > 1e-12 * std::max(1e-300, I.norm()))
      throw InputError(sc.path, key,
                       "link '" + link.name +
                           "' has an inertia that is not diagonal in its URDF frame, so its Bullet "
                           "axes are not the URDF's; give its spec in code, in the multibody's link frame");
    LinkWater l;
    l.link = found->second;
    l.name = link.name;
    l.mass_kg = link.inertial.mass_kg;
    specs.links.push_back(l);
    spec_of_model_link[model_link] = specs.links.size() - 1;
    return specs.links.back();
  };
  auto toCom = [&](int model_link, const Vec3& p_L) {
    return Vec3(p_L - sc.robot.links[static_cast<std::size_t>(model_link)].inertial.com_L);
  };
  if (sc.feet_forces) {
    const auto gait = std::make_shared<const gait::Gait>(sc.makeGait());
    for (const scene::FootSpec& f : sc.feet) {
      const std::string name = sc.robot.links[static_cast<std::size_t>(f.link)].name;
      LinkWater& l = specFor(f.link, "feet." + name);
      FootWater foot;
      foot.geometry = f.geometry;
      foot.geometry.centre_L = toCom(f.link, f.geometry.centre_L);
      foot.law = f.coefficients;
      const double a_c = f.area_contracted_m2, a_e = f.area_extended_m2;
      const int leg = f.leg;
      foot.area_schedule_m2 = [gait, a_c, a_e, leg](double t) { return gait::webArea(a_c, a_e, gait->webExtension(leg, t)); };
      l.foot = foot;
    }
  }
  for (const scene::LimbDragSpec& d : sc.limb_drag_segments) {  // empty with hydro.limb_drag = false
    LinkWater& l = specFor(d.link, "limb_drag." + sc.robot.links[static_cast<std::size_t>(d.link)].name);
    hydro::LimbSegment seg = d.segment;
    seg.start_L = toCom(d.link, d.segment.start_L);
    l.limbs.push_back(seg);
  }
  if (sc.body_forces || !sc.body.tow_force_B.isZero(0.0)) {
    LinkWater& l = specFor(0, "body");
    HullWater h;
    if (sc.body_forces) {
      h.cfd = sc.body.cfd;
      h.damping = sc.body.damping;
    }
    h.centre_of_pressure = toCom(0, sc.body.centre_of_pressure_L);
    h.tow_force_N = sc.body.tow_force_B;
    l.hull = h;
  }
  if (sc.buoyancy)
    for (const scene::LinkBuoyancy& b : sc.link_buoyancy) {
      if (!(b.volume_m3 > 0.0)) continue;
      LinkWater& l = specFor(b.link, "links." + sc.robot.links[static_cast<std::size_t>(b.link)].name);
      l.volume_m3 = b.volume_m3;
      l.centre_of_buoyancy = toCom(b.link, b.centre_L);
    }
  return specs;
}

}  // namespace castor
