#include "castor/render/run_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"
#include "castor/io/posture.hpp"
#include "castor/io/record_columns.hpp"
#include "castor/io/run_folder.hpp"
#include "castor/robot/kinematics.hpp"
#include "castor/robot/urdf_loader.hpp"

namespace castor::render {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kHeadingWindow_s = 1.5;      // half-width of the travel window that sets the heading
constexpr double kHeadingYawWeight_m = 0.05;  // below this much travel the body's yaw decides
constexpr double kFloorBelow_m = 0.6;

const json& member(const json& j, const char* key, const std::string& file, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(file, where, std::string("missing key '") + key + "'");
  return j.at(key);
}

Vec3 vec3(const json& j, const std::string& file, const std::string& where) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw InputError(file, where, "expected three numbers");
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

std::vector<double> column(const io::CsvTable& t, std::size_t c) {
  std::vector<double> v(t.numRows());
  for (std::size_t r = 0; r < v.size(); ++r) v[r] = t.at(r, c);
  return v;
}

void checkTimes(const std::vector<double>& t, const std::string& file) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
      throw InputError(file, "line " + std::to_string(i + 2),
                       "time does not increase (" + std::to_string(t[i]) + " s after " + std::to_string(t[i - 1]) + " s)");
}

}  // namespace

RunData RunData::load(const std::string& run_dir) {
  RunData d;
  d.run_dir_ = run_dir;
  if (const std::string why = whyNotDirectory(run_dir); !why.empty()) throw InputError(run_dir, "", "run folder " + why);
  const std::string summary_path = (fs::path(run_dir) / "summary.json").string();
  const std::string reference_path = (fs::path(run_dir) / "reference.csv").string();
  if (!whyNotRegularFile(summary_path).empty())
    throw InputError(run_dir, "", "not a run folder: no summary.json (castor run SCENE --out DIR writes one)");
  if (!whyNotRegularFile(reference_path).empty()) throw InputError(run_dir, "", "the run has no data: no reference.csv");

  json summary;
  {
    std::ifstream in(summary_path);
    try {
      summary = json::parse(in);
    } catch (const json::exception& e) {
      throw InputError(summary_path, "", std::string("not valid JSON: ") + e.what());
    }
  }

  // The robot: scene.robot.urdf relative to the scene file's folder.
  const json& scene = member(summary, "scene", summary_path, "");
  const json& urdf_j = member(member(scene, "robot", summary_path, "scene"), "urdf", summary_path, "scene.robot");
  const json& scene_file_j = member(summary, "scene_file", summary_path, "");
  if (!urdf_j.is_string() || !scene_file_j.is_string()) throw InputError(summary_path, "scene.robot.urdf", "expected text");
  const fs::path scene_file = scene_file_j.get<std::string>();
  fs::path urdf = urdf_j.get<std::string>();
  if (urdf.is_relative()) urdf = scene_file.parent_path() / urdf;
  if (!whyNotRegularFile(urdf.string()).empty())
    throw InputError(summary_path, "scene.robot.urdf",
                     "the robot '" + urdf.string() + "' does not exist (resolved against the folder of scene_file '" +
                         scene_file.string() + "'" +
                         (scene_file.is_relative() ? ", which is relative to the folder castor run was started in" : "") + ")");
  d.robot_ = robot::loadUrdf(urdf.lexically_normal().string());

  // Gait label for the overlay.
  if (scene.contains("gait") && scene["gait"].is_object()) {
    const json& g = scene["gait"];
    std::ostringstream label;
    if (g.contains("type") && g["type"].is_string())
      label << g["type"].get<std::string>() << " gait";
    else if (g.contains("legs"))
      label << "per_leg gait";  // the type a scene that names its legs defaults to
    if (g.contains("frequency") && g["frequency"].is_number()) {
      label.precision(2);
      label << std::fixed << (label.tellp() > 0 ? ", " : "") << g["frequency"].get<double>() << " Hz";
    }
    d.gait_label_ = label.str();
  }

  // Webbed feet: narrowed with the recorded web area, along the axis across length and normal.
  if (scene.contains("feet") && scene["feet"].is_object()) {
    for (const auto& [name, f] : scene["feet"].items()) {
      const std::string where = "scene.feet." + name;
      WebFoot w;
      w.link = d.robot_.linkIndex(name);
      if (w.link < 0) throw InputError(summary_path, where, "no link '" + name + "' in " + urdf.string());
      w.centre_L = vec3(member(f, "centre", summary_path, where), summary_path, where + ".centre");
      const Vec3 axis = vec3(member(f, "axis", summary_path, where), summary_path, where + ".axis");
      const Vec3 normal = vec3(member(f, "normal", summary_path, where), summary_path, where + ".normal");
      w.width_axis_L = axis.cross(normal);
      const json& area = member(f, "area_extended", summary_path, where);
      if (!area.is_number() || !(area.get<double>() > 0.0) || !(w.width_axis_L.norm() > 1e-9))
        throw InputError(summary_path, where, "needs a positive area_extended and axis not parallel to normal");
      w.area_extended_m2 = area.get<double>();
      w.width_axis_L.normalize();
      d.webs_.push_back(w);
    }
  }

  // The tables.
  d.reference_ = io::readCsv(reference_path);
  if (d.reference_.numRows() == 0) throw InputError(reference_path, "", "the run has no data (a header and no rows)");
  const std::string theory_path = (fs::path(run_dir) / "theory.csv").string();
  if (whyNotRegularFile(theory_path).empty()) {
    d.theory_ = io::readCsv(theory_path);
    if (d.theory_->numRows() == 0) d.theory_.reset();  // nothing to show; the reference still is
  }

  auto columns = [&](const io::CsvTable& t, bool joints_required) {
    Columns c;
    for (int k = 0; k < 7; ++k)
      c.posture[k] = t.requireColumn(io::kPostureColumns[static_cast<std::size_t>(k)]);  // t, x y z, roll pitch yaw
    for (const auto& j : d.robot_.joints) {
      const std::string name = io::jointAngleColumn(j.name);
      c.q.push_back(joints_required ? static_cast<int>(t.requireColumn(name)) : t.columnIndex(name));
    }
    for (const WebFoot& w : d.webs_)
      c.area.push_back(t.columnIndex(io::webAreaColumn(d.robot_.links[static_cast<std::size_t>(w.link)].name)));
    return c;
  };
  d.ref_cols_ = columns(d.reference_, true);
  d.t_ref_ = column(d.reference_, d.ref_cols_.posture[0]);
  checkTimes(d.t_ref_, reference_path);
  if (d.theory_) {
    d.theory_cols_ = columns(*d.theory_, false);
    d.t_theory_ = column(*d.theory_, d.theory_cols_.posture[0]);
    checkTimes(d.t_theory_, theory_path);
  }
  for (std::size_t wi = 0; wi < d.webs_.size(); ++wi) {
    const std::string n = d.robot_.links[static_cast<std::size_t>(d.webs_[wi].link)].name;
    ForceColumns fc;
    fc.web = static_cast<int>(wi);
    bool all = true;
    for (int k = 0; k < 3; ++k) {
      const int drag = d.reference_.columnIndex(io::footDragColumn(n, k));
      const int lift = d.reference_.columnIndex(io::footLiftColumn(n, k));
      all = all && drag >= 0 && lift >= 0;
      fc.drag[k] = static_cast<std::size_t>(std::max(drag, 0));
      fc.lift[k] = static_cast<std::size_t>(std::max(lift, 0));
    }
    if (all) d.force_columns_.push_back(fc);
  }
  // Last, so that a folder that cannot be read at all says why first: the files must be the ones
  // the summary records (a theory.csv of another run would otherwise become the ghost).
  io::requireMatchingRunFolder(run_dir);
  return d;
}

double RunData::interpolate(const io::CsvTable& table, const std::vector<double>& times, std::size_t c, double t) const {
  if (times.size() == 1 || t <= times.front()) return table.at(0, c);
  if (t >= times.back()) return table.at(times.size() - 1, c);
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  const double s = (t - times[i]) / (times[i + 1] - times[i]);
  return (1.0 - s) * table.at(i, c) + s * table.at(i + 1, c);
}

RobotPose RunData::pose(const io::CsvTable& table, const std::vector<double>& times, const Columns& c, double t,
                        const Vec3* position_W) const {
  RobotPose p;
  const EulerZYX e{interpolate(table, times, c.posture[4], t), interpolate(table, times, c.posture[5], t),
                   interpolate(table, times, c.posture[6], t)};
  p.T_W_root.linear() = rotationFromEuler(e);
  p.T_W_root.translation() = position_W
                                 ? *position_W
                                 : Vec3(interpolate(table, times, c.posture[1], t), interpolate(table, times, c.posture[2], t),
                                        interpolate(table, times, c.posture[3], t));
  p.q_rad.resize(static_cast<Eigen::Index>(robot_.numJoints()));
  for (std::size_t j = 0; j < robot_.numJoints(); ++j)
    p.q_rad[static_cast<Eigen::Index>(j)] = c.q[j] >= 0
                                                ? interpolate(table, times, static_cast<std::size_t>(c.q[j]), t)
                                                : interpolate(reference_, t_ref_, static_cast<std::size_t>(ref_cols_.q[j]), t);
  p.web_area_m2.resize(webs_.size());
  for (std::size_t w = 0; w < webs_.size(); ++w) {
    if (c.area[w] >= 0)
      p.web_area_m2[w] = interpolate(table, times, static_cast<std::size_t>(c.area[w]), t);
    else if (ref_cols_.area[w] >= 0)
      p.web_area_m2[w] = interpolate(reference_, t_ref_, static_cast<std::size_t>(ref_cols_.area[w]), t);
    else
      p.web_area_m2[w] = webs_[w].area_extended_m2;
  }
  return p;
}

double RunData::headingAt(double t) const {
  const double t0 = std::max(beginTime(), t - kHeadingWindow_s), t1 = std::min(endTime(), t + kHeadingWindow_s);
  const auto& c = ref_cols_.posture;
  const Vec3 a(interpolate(reference_, t_ref_, c[1], t0), interpolate(reference_, t_ref_, c[2], t0), 0.0);
  const Vec3 b(interpolate(reference_, t_ref_, c[1], t1), interpolate(reference_, t_ref_, c[2], t1), 0.0);
  const double yaw = interpolate(reference_, t_ref_, c[6], t);
  const Vec3 h = (b - a) + kHeadingYawWeight_m * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
  return std::atan2(h.y(), h.x());
}

Frame RunData::frameAt(double t_s) const {
  const double t = std::clamp(t_s, beginTime(), endTime());
  Frame f;
  f.t_s = t;
  f.reference = pose(reference_, t_ref_, ref_cols_, t, nullptr);
  const auto& c = ref_cols_.posture;
  f.hud.gait = gait_label_;
  f.hud.reference = {interpolate(reference_, t_ref_, c[4], t), interpolate(reference_, t_ref_, c[5], t),
                     interpolate(reference_, t_ref_, c[6], t)};
  if (theory_ && t >= t_theory_.front() - 1e-9 && t <= t_theory_.back() + 1e-9) {
    const Vec3 p_WBo = f.reference.T_W_root.translation();
    f.theory = pose(*theory_, t_theory_, theory_cols_, t, &p_WBo);
    const auto& tc = theory_cols_.posture;
    f.hud.theory = EulerZYX{interpolate(*theory_, t_theory_, tc[4], t), interpolate(*theory_, t_theory_, tc[5], t),
                            interpolate(*theory_, t_theory_, tc[6], t)};
  }
  if (!force_columns_.empty()) {
    const std::vector<robot::Pose> T = robot::linkPoses(robot_, f.reference.T_W_root, f.reference.q_rad);
    for (const ForceColumns& fc : force_columns_) {
      const WebFoot& w = webs_[static_cast<std::size_t>(fc.web)];
      const Vec3 origin_W = T[static_cast<std::size_t>(w.link)] * w.centre_L;
      Vec3 drag, lift;
      for (int k = 0; k < 3; ++k) {
        drag[k] = interpolate(reference_, t_ref_, fc.drag[k], t);
        lift[k] = interpolate(reference_, t_ref_, fc.lift[k], t);
      }
      f.arrows.push_back({ForceArrow::Kind::drag, origin_W, drag});
      f.arrows.push_back({ForceArrow::Kind::lift, origin_W, lift});
    }
  }
  f.camera_heading_rad = headingAt(t);
  return f;
}

double RunData::floorHeight() const {
  double z_min = reference_.at(0, ref_cols_.posture[3]);
  for (std::size_t r = 0; r < reference_.numRows(); ++r) z_min = std::min(z_min, reference_.at(r, ref_cols_.posture[3]));
  return z_min - kFloorBelow_m;
}

CameraRig RunData::fixedRig(double vertical_fov_rad) const {
  const auto& c = ref_cols_.posture;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t r = 0; r < reference_.numRows(); ++r) {
    const Vec3 p(reference_.at(r, c[1]), reference_.at(r, c[2]), reference_.at(r, c[3]));
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const std::size_t last = reference_.numRows() - 1;
  const Vec3 travel(reference_.at(last, c[1]) - reference_.at(0, c[1]), reference_.at(last, c[2]) - reference_.at(0, c[2]), 0.0);
  const double heading = travel.norm() > kHeadingYawWeight_m ? std::atan2(travel.y(), travel.x()) : reference_.at(0, c[6]);
  const Vec3 left(-std::sin(heading), std::cos(heading), 0.0);
  // Beside the middle of the path, near enough that the robot stays out of the fog, far enough
  // that it is seen whole at the start and the end.
  const double extent = (hi - lo).norm();
  CameraRig rig;
  rig.mode = CameraMode::fixed;
  rig.vertical_fov_rad = vertical_fov_rad;
  rig.track_body = true;
  rig.fixed_eye_W = 0.5 * (lo + hi) + (1.5 + 0.25 * extent) * left + 0.3 * Vec3::UnitZ();
  return rig;
}

}  // namespace castor::render
