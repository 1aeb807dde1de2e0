// [fluid], [hydro], [body], [feet.*], [limb_drag.*], [links.*] and [ballast]: the water, which of
// its loads act, and the parts of the robot they act on.

#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/mesh/triangle_mesh.hpp"
#include "castor/scene/coefficient_table_file.hpp"
#include "castor/scene/ballast.hpp"
#include "scene_bounds.hpp"
#include "scene_tables.hpp"

namespace castor::scene::detail {

namespace {

// [feet.<link>.coefficients]: a word (flat_plate) or a table naming the model.
hydro::CoefficientLaw parseCoefficients(Section& foot, const ScenePaths& paths) {
  hydro::CoefficientLaw law;
  if (!foot.has("coefficients") || foot.isString("coefficients")) {
    foot.string("coefficients", {"flat_plate"});
    law.model = hydro::CoefficientModel::flat_plate;
    return law;
  }
  Section c = foot.table("coefficients");
  const std::string model = c.string("model", {"flat_plate", "constant", "table"});
  if (model == "flat_plate") {
    law.model = hydro::CoefficientModel::flat_plate;
  } else if (model == "constant") {
    law.model = hydro::CoefficientModel::constant;
    law.constant.drag = c.number("cd", bounds::forceCoefficient());
    law.constant.lift = c.number("cl", bounds::liftCoefficient());
  } else {
    law.model = hydro::CoefficientModel::table;
    const std::string file = c.string("file");
    try {
      const std::string table_path = resolveKeyPath(c, "file", file, paths);
      law.table = readCoefficientTable(table_path);
      paths.read(table_path);
    } catch (const InputError& e) {
      // Say which scene key asked for the table.
      const std::string by =
          c.definedIn("file").empty() ? "--set " + c.key("file") + "=" + file : c.key("file") + " in " + c.definedIn("file");
      throw InputError(e.file(), e.where(), e.detail() + " (the coefficient table named by " + by + ")");
    }
  }
  c.finish();
  return law;
}

// One foot; `earlier` are the feet read before it (each leg's web schedule has one foot).
FootSpec parseFoot(Section& fe, const std::string& name, const Scene& sc, const ScenePaths& paths,
                   const std::vector<FootSpec>& earlier) {
  const robot::RobotModel& model = sc.robot;
  Section f = fe.table(name);
  FootSpec spec;
  spec.link = model.linkIndex(name);
  if (spec.link < 0) fe.fail(name, "is not a link of " + model.source_path + linkSuggestion(model, name));
  if (spec.link == 0) fe.fail(name, "is the root link (the body); a foot must be a limb link");
  spec.leg = legIndex(f, "leg", sc.leg_names);
  spec.area_extended_m2 = f.number("area_extended", bounds::area());
  spec.area_contracted_m2 = f.number("area_contracted", bounds::area());
  if (spec.area_contracted_m2 > spec.area_extended_m2)
    f.fail("area_contracted", "is larger than area_extended; the web contracts for the recovery stroke");
  spec.geometry.centre_L = f.vec3("centre", bounds::linkPoint());
  spec.geometry.axis_L = unitVector(f, "axis");
  spec.geometry.normal_L = unitVector(f, "normal");
  if (std::abs(spec.geometry.axis_L.dot(spec.geometry.normal_L)) > 1e-6)
    f.fail("normal", "is not perpendicular to 'axis' (the normal of a plate is normal to its length)");
  spec.geometry.length_m = f.number("length", bounds::length());
  spec.geometry.blade_elements = f.integer("blade_elements", 1, 256);
  spec.coefficients = parseCoefficients(f, paths);
  f.finish();
  for (const FootSpec& other : earlier)
    if (other.leg == spec.leg) f.fail("leg", "another foot already follows this leg's web schedule");
  return spec;
}

// links.<name>.volume = "mesh": the volume and centre the link's mesh visual encloses.
LinkBuoyancy meshBuoyancy(Section& ls, const std::string& name, int l, const Scene& sc, mesh::MeshCache& meshes) {
  const robot::RobotModel& model = sc.robot;
  LinkBuoyancy b;
  b.link = l;
  ls.string("volume", {"mesh"});
  const robot::Link& link = model.links[static_cast<std::size_t>(l)];
  const robot::Visual* mesh_visual = nullptr;
  for (const auto& v : link.visuals)
    if (v.shape == robot::Visual::Shape::mesh) {
      mesh_visual = &v;
      break;
    }
  if (!mesh_visual) ls.fail("volume", "is \"mesh\" but link '" + name + "' has no mesh visual in " + model.source_path);
  // Errors about the mesh say which scene key asked for it, and through which URDF.
  const std::string asked_by = " (the buoyancy mesh of link '" + name + "' in " + model.source_path + ", for links." + name +
                               ".volume = \"mesh\" in " + (ls.definedIn("volume").empty() ? sc.path : ls.definedIn("volume")) +
                               ")";
  mesh::VolumeProperties vp;
  try {
    vp = meshes.closedVolume(mesh_visual->mesh_path, mesh_visual->mesh_scale);
  } catch (const InputError& e) {
    throw InputError(e.file(), e.where(), e.detail() + asked_by);
  }
  b.volume_m3 = vp.volume_m3 * std::abs(mesh_visual->origin_L.linear().determinant());
  if (const std::string why = mesh::displacementProblem(b.volume_m3, sc.density_kgm3, link.inertial.mass_kg, name);
      sc.buoyancy && !why.empty())
    throw InputError(mesh_visual->mesh_path, "", why + asked_by);
  b.centre_L = mesh_visual->origin_L * vp.centroid;
  b.source = mesh_visual->mesh_path;
  if (ls.has("centre_of_buoyancy")) ls.fail("centre_of_buoyancy", "is given but volume = \"mesh\" takes it from the mesh");
  return b;
}

}  // namespace

void parseFluid(Section& top, Scene& sc) {
  Section fl = top.table("fluid");
  sc.density_kgm3 = fl.number("density", bounds::density());
  // Read by castor cfd only; the default (Scene) is fresh water at 20 C.
  sc.kinematic_viscosity_m2ps = fl.number("kinematic_viscosity", sc.kinematic_viscosity_m2ps, bounds::kinematicViscosity());
  sc.current.mean_W = fl.vec3("current", bounds::waterSpeed());
  if (auto gust = fl.optionalTable("current_gust")) {
    sc.current.amplitude_W = gust->vec3("amplitude", bounds::waterSpeed());
    sc.current.frequency_hz = gust->number("frequency", bounds::disturbanceFrequency());
    sc.current.phase_rad = gust->number("phase_deg", sc.current.phase_rad / kDeg, Range::closed(-360.0, 360.0)) * kDeg;
    gust->finish();
  }
  // A pulse of current (a gust from the side or below): velocity, start, duration, edge time.
  if (auto pulse = fl.optionalTable("current_pulse")) {
    sc.current.pulse_W = pulse->vec3("velocity", bounds::waterSpeed());
    sc.current.pulse_start_s = pulse->number("start_s", bounds::instant());
    sc.current.pulse_duration_s = pulse->number("duration_s", bounds::duration());
    sc.current.pulse_rise_s = pulse->number("rise_s", std::min(0.5, 0.5 * sc.current.pulse_duration_s), bounds::instant());
    if (2.0 * sc.current.pulse_rise_s > sc.current.pulse_duration_s)
      pulse->fail("rise_s", "is " + numberText(sc.current.pulse_rise_s) + " s: both edges must fit in duration_s = " +
                                numberText(sc.current.pulse_duration_s) + " s; expected rise_s <= duration_s / 2");
    pulse->finish();
  }
  fl.finish();
}

void parseHydro(Section& top, Scene& sc) {
  Section hy = top.table("hydro");
  sc.feet_forces = hy.boolean("feet");
  sc.body_forces = hy.boolean("body");
  sc.buoyancy = hy.boolean("buoyancy");
  sc.added_mass = hy.boolean("added_mass");
  // Keys added after the first release; their defaults keep a scene written before them loading
  // with the physics it can describe: limb drag where it gives limb segments, the webs' added mass
  // with the feet's forces, the Munk wrench with the hull's added mass.
  sc.limb_drag = hy.boolean("limb_drag", top.has("limb_drag"));
  sc.foot_added_mass = hy.boolean("foot_added_mass", sc.feet_forces);
  sc.foot_added_mass_whole_law = hy.string("foot_added_mass_law", "whole", {"whole", "acceleration_only"}) == "whole";
  sc.munk_moment = hy.boolean("munk_moment", sc.added_mass);
  hy.finish();
}

BodySpec parseBody(Section& top) {
  Section bo = top.table("body");
  BodySpec body;
  body.tow_force_B = bo.vec3("tow_force", bounds::force());
  body.cfd.x = bo.array3("cfd_fit_x", bounds::fitCoefficient());
  body.cfd.y = bo.array3("cfd_fit_y", bounds::fitCoefficient());
  body.cfd.z = bo.array3("cfd_fit_z", bounds::fitCoefficient());
  body.cfd.max_speed_mps = bo.number("cfd_max_speed", Range::upTo(0.0, 10.0, "m/s", "the top of a hull's measured speeds"));
  body.centre_of_pressure_L = bo.vec3("centre_of_pressure", bounds::linkPoint());
  body.damping.linear = bo.vec6("damping_linear", bounds::damping());
  body.damping.quadratic = bo.vec6("damping_quadratic", bounds::damping());
  body.added_mass = bo.vec6("added_mass", bounds::addedMass());
  bo.finish();
  return body;
}

std::vector<FootSpec> parseFeet(Section& top, const Scene& sc, const ScenePaths& paths) {
  // May be left out only where no foot force is asked for, so that a scene that wants feet
  // cannot lose them to a missing table.
  if (!top.has("feet") && (sc.feet_forces || sc.foot_added_mass))
    top.failMissing("feet",
                    "a table [feet.<link>] per webbed foot, since hydro.feet or hydro.foot_added_mass is true "
                    "(set both to false for a robot without feet)");
  Section fe = top.tableOrEmpty("feet");
  std::vector<FootSpec> feet;
  for (const std::string& name : fe.keys()) feet.push_back(parseFoot(fe, name, sc, paths, feet));
  fe.finish();
  return feet;
}

// Cross-flow drag of every limb link that is not a foot.
std::vector<LimbDragSpec> parseLimbDrag(Section& top, Scene& sc) {
  const robot::RobotModel& model = sc.robot;
  std::vector<LimbDragSpec> segments;
  std::vector<bool> seen(model.links.size(), false);
  if (auto ld = top.optionalTable("limb_drag")) {
    for (const std::string& name : ld->keys()) {
      const int l = model.linkIndex(name);
      if (l < 0) ld->fail(name, "is not a link of " + model.source_path + linkSuggestion(model, name));
      if (l == 0) ld->fail(name, "is the root link (the body), whose drag is the [body] hull's");
      for (const FootSpec& f : sc.feet)
        if (f.link == l) ld->fail(name, "is a foot ([feet." + name + "]); its web has the foot force law");
      Section s = ld->table(name);
      LimbDragSpec spec;
      spec.link = l;
      spec.segment.start_L = s.vec3("start", bounds::linkPoint());
      spec.segment.axis_L = unitVector(s, "axis");
      spec.segment.length_m = s.number("length", bounds::length());
      spec.segment.diameter_m = s.number("diameter", bounds::length());
      spec.segment.drag_coefficient = s.number("drag_coefficient", bounds::forceCoefficient());
      // The strips of the strip sum the exact integral replaced (docs/physics.md §4.6): still
      // read and range-checked, so that older scenes load, and otherwise ignored.
      if (s.has("strips")) {
        s.integer("strips", 1, 256);
        sc.ignored_keys.push_back(s.key("strips"));
      }
      s.finish();
      seen[static_cast<std::size_t>(l)] = true;
      segments.push_back(spec);
    }
    ld->finish();
  }
  if (!sc.limb_drag) return {};
  for (std::size_t l = 1; l < model.links.size(); ++l) {
    bool foot = false;
    for (const FootSpec& f : sc.feet) foot = foot || f.link == static_cast<int>(l);
    if (!foot && !seen[l])
      top.fail("limb_drag", "has no [limb_drag." + model.links[l].name +
                                "] segment: hydro.limb_drag = true needs one for "
                                "every link that is neither the body nor a foot (start, axis, length, diameter, "
                                "drag_coefficient), or set hydro.limb_drag = false");
  }
  return segments;
}

// Buoyancy: a volume and centre per link, given or measured from the link's mesh.
std::vector<LinkBuoyancy> parseLinks(Section& top, const Scene& sc, const ScenePaths& paths) {
  const robot::RobotModel& model = sc.robot;
  std::vector<LinkBuoyancy> buoyancy(model.links.size());
  auto li = top.optionalTable("links");
  if (!li) {
    if (sc.buoyancy) top.fail("links", "missing: hydro.buoyancy = true needs a [links.<name>] volume for every link");
    for (std::size_t l = 0; l < model.links.size(); ++l) buoyancy[l].link = static_cast<int>(l);
    return buoyancy;
  }
  std::vector<bool> seen(model.links.size(), false);
  for (const std::string& name : li->keys()) {
    const int l = model.linkIndex(name);
    if (l < 0) li->fail(name, "is not a link of " + model.source_path + linkSuggestion(model, name));
    Section ls = li->table(name);
    LinkBuoyancy& b = buoyancy[static_cast<std::size_t>(l)];
    if (ls.isString("volume")) {
      b = meshBuoyancy(ls, name, l, sc, paths.cache->meshes());
    } else {
      b.link = l;
      b.volume_m3 = ls.number("volume", bounds::volume());
      b.centre_L = ls.vec3("centre_of_buoyancy", bounds::linkPoint());
      b.source = "scene";
    }
    ls.finish();
    seen[static_cast<std::size_t>(l)] = true;
  }
  for (std::size_t l = 0; l < model.links.size(); ++l)
    if (!seen[l])
      li->failTable("has no entry for link '" + model.links[l].name + "' (give volume = 0 for a link that displaces no water)");
  li->finish();
  return buoyancy;
}

// Applied to the body here, so both simulators see it (physics.md 4.7).
void parseBallast(Section& top, Scene& sc, const ScenePaths& paths) {
  sc.body_without_ballast = sc.robot.links[0].inertial;
  sc.body_buoyancy_without_ballast = sc.link_buoyancy[0];
  auto ba = top.optionalTable("ballast");
  if (!ba) return;
  Ballast b;
  const double robot_kg = sc.robot.totalMass_kg();
  b.mass_kg = ba->number("mass", bounds::mass());
  if (std::abs(b.mass_kg) > robot_kg)
    ba->fail("mass", "is " + numberText(b.mass_kg) + " kg, more than the whole robot's " + numberText(robot_kg) +
                         " kg; expected |mass| <= " + numberText(robot_kg) +
                         " kg (a weight, or a float's net buoyancy if negative)");
  b.position_B = ba->vec3("position", bounds::linkPoint());
  // Ballast is carried in or on the hull.
  if (const std::string why = outsideHullProblem(sc.robot, b.position_B, paths.cache->meshes()); !why.empty())
    ba->fail("position", why);
  ba->finish();
  setBallast(sc, b);
}

}  // namespace castor::scene::detail
