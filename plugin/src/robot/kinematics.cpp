#include "castor/robot/kinematics.hpp"

namespace castor::robot {

std::vector<Pose> linkPoses(const RobotModel& model, const Pose& T_W_root, const Eigen::VectorXd& q_rad) {
  std::vector<Pose> T(model.links.size());
  T[0] = T_W_root;
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const Joint& j = model.joints[i];
    T[j.child_link] = T[j.parent_link] * jointTransform(j, q_rad[static_cast<Eigen::Index>(i)]);
  }
  return T;
}

Vec3 centreOfMass_root(const RobotModel& model, const Eigen::VectorXd& q_rad) {
  const std::vector<Pose> T = linkPoses(model, Pose::Identity(), q_rad);
  Vec3 sum = Vec3::Zero();
  double m = 0.0;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Inertial& in = model.links[i].inertial;
    sum += in.mass_kg * (T[i] * in.com_L);
    m += in.mass_kg;
  }
  return sum / m;
}

Mat6 compositeRigidBodyMatrix(const RobotModel& model, const Eigen::VectorXd& q_rad, const Vec3& point_root) {
  return compositeRigidBodyMatrix(model, linkPoses(model, Pose::Identity(), q_rad), point_root);
}

Mat6 compositeRigidBodyMatrix(const RobotModel& model, const std::vector<Pose>& T, const Vec3& point_root) {
  double m = 0.0;
  Vec3 first_moment = Vec3::Zero();  // sum m_i r_i, r_i from the point to the link's CoM
  Mat3 I_point = Mat3::Zero();
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Inertial& in = model.links[i].inertial;
    const Mat3 R = T[i].linear();
    const Vec3 r = T[i] * in.com_L - point_root;
    m += in.mass_kg;
    first_moment += in.mass_kg * r;
    // Parallel-axis theorem: I_point = R I_c R^T + m (r.r 1 - r r^T).
    I_point += R * in.inertia_com_L * R.transpose() + in.mass_kg * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  Mat3 S;  // skew(first_moment) = m S(r_g)
  S << 0, -first_moment.z(), first_moment.y(), first_moment.z(), 0, -first_moment.x(), -first_moment.y(), first_moment.x(), 0;
  Mat6 M;
  M.topLeftCorner<3, 3>() = m * Mat3::Identity();
  M.topRightCorner<3, 3>() = -S;
  M.bottomLeftCorner<3, 3>() = S;
  M.bottomRightCorner<3, 3>() = I_point;
  return M;
}

}  // namespace castor::robot
