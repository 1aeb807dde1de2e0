#pragma once
// A finished run as the renderer needs it: the robot (the URDF the run used), its webbed feet,
// reference.csv and, when present, theory.csv; and the Frame at any time, interpolated between
// the recorded samples.
//
// Run folder (castor run writes it):
//   summary.json   "scene" (the scene as run) and "scene_file"; scene.robot.urdf is relative to
//                  the scene file's folder, scene_file to the folder castor run was started in
//   reference.csv  t,x,y,z,roll,pitch,yaw,u,v,w,p,q,r, q_<joint>_rad ..., and optionally per foot
//                  <foot>_drag_{x,y,z}_W_N, <foot>_lift_{x,y,z}_W_N, <foot>_area_m2
//   theory.csv     optional, same first 13 columns; joint and web columns optional (the
//                  reference's are used where absent)
//
// The ghost stands where the reference robot is (same position) with the theory's attitude and
// joint angles: what it shows is the posture error, not the drift between the two paths.

#include <optional>
#include <string>
#include <vector>

#include "castor/io/csv_reader.hpp"
#include "castor/render/camera.hpp"
#include "castor/render/frame.hpp"
#include "castor/robot/robot_model.hpp"

namespace castor::render {

class RunData {
 public:
  /// InputError (naming the file and what is wrong) if the folder is missing, is not a run
  /// folder, the run has no data, the robot cannot be found, or the files do not match the
  /// record in summary.json (io/run_folder.hpp).
  static RunData load(const std::string& run_dir);

  const robot::RobotModel& robot() const { return robot_; }
  const std::vector<WebFoot>& webs() const { return webs_; }
  bool hasTheory() const { return theory_.has_value(); }
  bool hasFootForces() const { return !force_columns_.empty(); }
  const std::string& gaitLabel() const { return gait_label_; }
  double beginTime() const { return t_ref_.front(); }
  double endTime() const { return t_ref_.back(); }

  /// The picture's content at time t (clamped to the run): poses interpolated linearly between
  /// samples, the camera heading smoothed over a few seconds of travel.
  Frame frameAt(double t_s) const;

  /// A floor a little below the lowest point the body reached, m.
  double floorHeight() const;
  /// A tripod camera beside the middle of the path (left of the mean heading), turning to follow the body.
  CameraRig fixedRig(double vertical_fov_rad) const;

 private:
  struct Columns {                                   // column indices in one table
    std::size_t posture[7] = {0, 0, 0, 0, 0, 0, 0};  // t x y z roll pitch yaw
    std::vector<int> q;                              // per joint, -1 if absent
    std::vector<int> area;                           // per web, -1 if absent
  };
  struct ForceColumns {
    int web = -1;
    std::size_t drag[3], lift[3];
  };

  double interpolate(const io::CsvTable& table, const std::vector<double>& times, std::size_t column, double t_s) const;
  RobotPose pose(const io::CsvTable& table, const std::vector<double>& times, const Columns& c, double t_s,
                 const Vec3* position_W) const;
  double headingAt(double t_s) const;

  std::string run_dir_;
  robot::RobotModel robot_;
  std::vector<WebFoot> webs_;
  std::string gait_label_;
  io::CsvTable reference_;
  std::optional<io::CsvTable> theory_;
  std::vector<double> t_ref_, t_theory_;
  Columns ref_cols_, theory_cols_;
  std::vector<ForceColumns> force_columns_;
};

}  // namespace castor::render
