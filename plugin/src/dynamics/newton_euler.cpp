#include "castor/dynamics/newton_euler.hpp"

#include "castor/robot/kinematics.hpp"

namespace castor::dynamics {

namespace {

// Acceleration of a point at r from a body point moving with acceleration a, on a body turning at
// omega with angular acceleration alpha: a + alpha x r + omega x (omega x r).
Vec3 pointAcceleration(const Vec3& a, const Vec3& alpha, const Vec3& omega, const Vec3& r) {
  return a + alpha.cross(r) + omega.cross(omega.cross(r));
}

// The acceleration half of the outward pass for child c of parent p through a joint with axis z
// (c.omega_W already set): r_po parent's centre of mass -> joint origin, r_oc joint origin ->
// child's centre of mass.
void accelerate(const LinkKinematics& p, LinkKinematics& c, const Vec3& z, const Vec3& r_po, const Vec3& r_oc, double qd,
                double qdd) {
  c.alpha_W = p.alpha_W + z * qdd + p.omega_W.cross(z * qd);
  const Vec3 a_o = pointAcceleration(p.a_com_W, p.alpha_W, p.omega_W, r_po);
  c.a_com_W = pointAcceleration(a_o, c.alpha_W, c.omega_W, r_oc);
}

}  // namespace

NewtonEuler::NewtonEuler(const robot::RobotModel& model)
    : model_(model), links_(model.links.size()), joints_(model.joints.size()), z_W_(model.joints.size()) {}

void NewtonEuler::kinematics(const BaseMotion& base, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& qdd) {
  {
    LinkKinematics& r = links_[0];
    r.T_WL = base.T_W_root;
    const Vec3 c = r.T_WL.linear() * model_.links[0].inertial.com_L;  // origin -> CoM
    r.p_com_W = r.T_WL.translation() + c;
    r.omega_W = base.omega_W;
    r.alpha_W = base.alpha_W;
    r.v_com_W = base.v_W + base.omega_W.cross(c);
    r.a_com_W = pointAcceleration(base.a_W, base.alpha_W, base.omega_W, c);
  }
  for (std::size_t i = 0; i < model_.joints.size(); ++i) {
    const robot::Joint& j = model_.joints[i];
    const auto ii = static_cast<Eigen::Index>(i);
    const LinkKinematics& p = links_[j.parent_link];
    LinkKinematics& c = links_[j.child_link];
    c.T_WL = p.T_WL * robot::jointTransform(j, q[ii]);
    const Vec3 z = c.T_WL.linear() * j.axis_J;
    z_W_[i] = z;
    const Vec3 o = c.T_WL.translation();
    const Vec3 r_po = o - p.p_com_W;
    const Vec3 r_oc = c.T_WL.linear() * model_.links[j.child_link].inertial.com_L;
    c.p_com_W = o + r_oc;
    c.omega_W = p.omega_W + z * qd[ii];
    const Vec3 v_o = p.v_com_W + p.omega_W.cross(r_po);
    c.v_com_W = v_o + c.omega_W.cross(r_oc);
    accelerate(p, c, z, r_po, r_oc, qd[ii], qdd[ii]);
    joints_[i].origin_W = o;
  }
}

void NewtonEuler::reaccelerate(const BaseMotion& base, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  {
    LinkKinematics& r = links_[0];
    const Vec3 c = r.T_WL.linear() * model_.links[0].inertial.com_L;
    r.alpha_W = base.alpha_W;
    r.a_com_W = pointAcceleration(base.a_W, base.alpha_W, base.omega_W, c);
  }
  for (std::size_t i = 0; i < model_.joints.size(); ++i) {
    const robot::Joint& j = model_.joints[i];
    const auto ii = static_cast<Eigen::Index>(i);
    const LinkKinematics& p = links_[j.parent_link];
    LinkKinematics& c = links_[j.child_link];
    const Vec3 r_po = c.T_WL.translation() - p.p_com_W;
    const Vec3 r_oc = c.T_WL.linear() * model_.links[j.child_link].inertial.com_L;
    accelerate(p, c, z_W_[i], r_po, r_oc, qd[ii], qdd[ii]);
  }
}

void NewtonEuler::inverseDynamics(const BaseMotion& base, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& qdd, const std::vector<Wrench>& ext_W, const Vec3& gravity_W) {
  kinematics(base, q, qd, qdd);
  inwardPass(ext_W, gravity_W);
}

void NewtonEuler::inverseDynamics(const std::vector<LinkMotion>& motion, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                  const Vec3& a_root_W, const Vec3& alpha_root_W, const std::vector<Wrench>& ext_W,
                                  const Vec3& gravity_W) {
  accelerations(motion, qd, qdd, a_root_W, alpha_root_W);
  inwardPass(ext_W, gravity_W);
}

void NewtonEuler::accelerations(const std::vector<LinkMotion>& motion, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                const Vec3& a_root_W, const Vec3& alpha_root_W) {
  // The outward pass of kinematics() with poses and velocities read instead of computed: the
  // link frame origin is the centre of mass less R com_L, and the joint origin is the child's
  // link frame origin (URDF).
  auto place = [&](std::size_t li, LinkKinematics& k) {
    const LinkMotion& m = motion[li];
    const Vec3 r_oc = m.R_WL * model_.links[li].inertial.com_L;
    k.T_WL.linear() = m.R_WL;
    k.T_WL.translation() = m.p_com_W - r_oc;
    k.p_com_W = m.p_com_W;
    k.v_com_W = m.v_com_W;
    k.omega_W = m.omega_W;
    return r_oc;
  };
  {
    LinkKinematics& r = links_[0];
    const Vec3 c = place(0, r);
    r.alpha_W = alpha_root_W;
    r.a_com_W = pointAcceleration(a_root_W, alpha_root_W, r.omega_W, c);
  }
  for (std::size_t i = 0; i < model_.joints.size(); ++i) {
    const robot::Joint& j = model_.joints[i];
    const auto ii = static_cast<Eigen::Index>(i);
    const LinkKinematics& p = links_[j.parent_link];
    LinkKinematics& c = links_[j.child_link];
    const Vec3 r_oc = place(static_cast<std::size_t>(j.child_link), c);
    const Vec3 z = c.T_WL.linear() * j.axis_J;
    z_W_[i] = z;
    const Vec3 o = c.T_WL.translation();
    const Vec3 r_po = o - p.p_com_W;
    accelerate(p, c, z, r_po, r_oc, qd[ii], qdd[ii]);
    joints_[i].origin_W = o;
  }
}

void NewtonEuler::inwardPass(const std::vector<Wrench>& ext_W, const Vec3& gravity_W) {
  for (JointWrench& jw : joints_) {
    jw.force_W.setZero();
    jw.moment_W.setZero();
  }
  // Inward pass. Child links have larger indices than their parents, so a reverse sweep over
  // the joints visits every child before its parent; each joint's wrench is complete when it is
  // visited and is then passed on to the parent's joint.
  for (std::size_t k = model_.joints.size(); k-- > 0;) {
    const robot::Joint& j = model_.joints[k];
    const int li = j.child_link;
    const robot::Inertial& in = model_.links[li].inertial;
    const LinkKinematics& L = links_[li];
    const Mat3 R = L.T_WL.linear();
    const Mat3 I_W = R * in.inertia_com_L * R.transpose();
    JointWrench& jw = joints_[k];
    // Forces from children were accumulated into jw.force_W / moment_W (about this joint origin).
    const Vec3 f = in.mass_kg * (L.a_com_W - gravity_W) - ext_W[li].force_N;
    const Vec3 r_oc = L.p_com_W - jw.origin_W;
    jw.force_W += f;
    jw.moment_W += I_W * L.alpha_W + L.omega_W.cross(I_W * L.omega_W) - ext_W[li].moment_Nm + r_oc.cross(f);
    jw.torque_Nm = z_W_[k].dot(jw.moment_W);
    // Pass this joint's wrench to the parent's joint: the child pushes on the parent with the
    // same wrench the parent exerts on it, with the moment moved to the parent joint's origin.
    const int pj = model_.links[j.parent_link].parent_joint;
    if (pj >= 0) {
      JointWrench& pw = joints_[pj];
      pw.force_W += jw.force_W;
      pw.moment_W += jw.moment_W + (jw.origin_W - pw.origin_W).cross(jw.force_W);
    }
  }
}

Eigen::VectorXd NewtonEuler::torques() const {
  Eigen::VectorXd tau(joints_.size());
  for (std::size_t i = 0; i < joints_.size(); ++i) tau[static_cast<Eigen::Index>(i)] = joints_[i].torque_Nm;
  return tau;
}

Wrench NewtonEuler::wrenchOnRootFromChildren() const {
  Wrench w;
  const Vec3 c = links_[0].p_com_W;
  for (std::size_t i = 0; i < model_.joints.size(); ++i) {
    if (model_.joints[i].parent_link != 0) continue;
    const JointWrench& jw = joints_[i];
    w.force_N -= jw.force_W;
    w.moment_Nm -= jw.moment_W + (jw.origin_W - c).cross(jw.force_W);
  }
  return w;
}

}  // namespace castor::dynamics
