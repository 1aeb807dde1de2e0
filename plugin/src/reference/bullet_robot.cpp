#include "castor/reference/bullet_robot.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Eigenvalues>
#include <cstdint>
#include <cstring>

#include "bullet_convert.hpp"

namespace castor::reference {

using robot::Pose;

namespace {

// Principal frame of an inertia: rotation whose columns are the principal axes (right-handed)
// and the diagonal inertia in it.
void principal(const Mat3& I_L, Mat3& R_LP, Vec3& I_P) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig(I_L);
  R_LP = eig.eigenvectors();
  I_P = eig.eigenvalues();
  // Keep axes near the link's own axes when the inertia is already diagonal, so Bullet's frame
  // matches the link frame in the common case (pure bookkeeping; physics is unaffected).
  if ((I_L - Mat3(I_L.diagonal().asDiagonal())).norm() <= 1e-15 * I_L.norm()) {
    R_LP.setIdentity();
    I_P = I_L.diagonal();
  }
  if (R_LP.determinant() < 0.0) R_LP.col(2) *= -1.0;
}

}  // namespace

BulletRobot::BulletRobot(const robot::RobotModel& model, bool fixed_base, const Pose& T_W_root, double extra_body_mass_kg,
                         const Mat3& extra_body_inertia_L)
    : model_(model), folded_mass_kg_(extra_body_mass_kg), folded_inertia_L_(extra_body_inertia_L) {
  model_.links[0].inertial.mass_kg += extra_body_mass_kg;
  model_.links[0].inertial.inertia_com_L += extra_body_inertia_L;

  const std::size_t n = model_.links.size();
  T_LP_.resize(n);
  std::vector<Vec3> I_P(n);
  for (std::size_t i = 0; i < n; ++i) {
    Mat3 R;
    principal(model_.links[i].inertial.inertia_com_L, R, I_P[i]);
    T_LP_[i] = Pose::Identity();
    T_LP_[i].linear() = R;
    T_LP_[i].translation() = model_.links[i].inertial.com_L;
  }

  T_P0L0_ = T_LP_[0].inverse();  // constant; rootPose_W needs it before every step
  const int num_links = static_cast<int>(model_.joints.size());
  mb_ = std::make_unique<btMultiBody>(num_links, model_.links[0].inertial.mass_kg, bt::toBt(I_P[0]), fixed_base,
                                      /*canSleep=*/false);
  for (int j = 0; j < num_links; ++j) {
    const robot::Joint& joint = model_.joints[static_cast<std::size_t>(j)];
    const auto p = static_cast<std::size_t>(joint.parent_link), c = static_cast<std::size_t>(joint.child_link);
    const Pose T_PpJ = T_LP_[p].inverse() * joint.T_LpJ;  // joint frame in the parent's principal frame
    const Pose& T_J_Pc = T_LP_[c];                        // child principal frame in the joint frame
    const Mat3 R_Pp_Pc = T_PpJ.linear() * T_J_Pc.linear();
    mb_->setupRevolute(j, model_.links[c].inertial.mass_kg, bt::toBt(I_P[c]), bulletIndex(joint.parent_link),
                       bt::toBtQuat(R_Pp_Pc.transpose()), bt::toBt(T_J_Pc.linear().transpose() * joint.axis_J),
                       bt::toBt(T_PpJ.translation()), bt::toBt(T_J_Pc.linear().transpose() * T_J_Pc.translation()),
                       /*disableParentCollision=*/true);
  }
  mb_->finalizeMultiDof();
  mb_->setHasSelfCollision(false);
  mb_->setUseGyroTerm(true);
  // Bullet's defaults damp every multibody (0.04) and clamp joint speeds at 100 rad/s; the fluid
  // does all the damping here, and divergence is caught by the run's own limits.
  mb_->setLinearDamping(0.0);
  mb_->setAngularDamping(0.0);
  mb_->setMaxCoordinateVelocity(1e4);
  const Pose T_W_P0 = T_W_root * T_LP_[0];
  mb_->setBasePos(bt::toBt(Vec3(T_W_P0.translation())));
  mb_->setWorldToBaseRot(bt::toBtQuat(T_W_P0.linear().transpose()));
  mb_->setBaseVel(btVector3(0, 0, 0));
  mb_->setBaseOmega(btVector3(0, 0, 0));
}

BulletRobot::~BulletRobot() = default;

void BulletRobot::linkStates(std::vector<LinkState>& out) const {
  const std::size_t n = model_.links.size();
  out.resize(n);
  LinkState& base = out[0];
  // Bullet keeps world-to-link rotations: R_WP is their transpose.
  base.R_WP = bt::toEigen(mb_->getWorldToBaseRot()).toRotationMatrix().transpose();
  base.p_WPo = bt::toEigen(mb_->getBasePos());
  base.v_W = bt::toEigen(mb_->getBaseVel());
  base.omega_W = bt::toEigen(mb_->getBaseOmega());
  // Joint speeds follow the base's six entries in Bullet's velocity vector (as getJointVel reads them).
  const btScalar* qd_all = mb_->getVelocityVector() + 6;
  for (int j = 0; j < mb_->getNumLinks(); ++j) {
    const btMultibodyLink& link = mb_->getLink(j);
    const LinkState& p = out[static_cast<std::size_t>(link.m_parent + 1)];
    LinkState& c = out[static_cast<std::size_t>(j + 1)];
    // m_cachedRotParentToThis maps parent coordinates to this link's (R_PcPp): R_WPc = R_WPp R_PcPp^T.
    const Mat3 R_PcPp = bt::toEigen(link.m_cachedRotParentToThis).toRotationMatrix();
    c.R_WP.noalias() = p.R_WP * R_PcPp.transpose();
    // Three link-frame vectors to world in one product: parent's centre of mass -> this one, the
    // joint axis, and (Bullet's axisBottom of a revolute joint, axis x (pivot -> centre of mass))
    // the centre of mass's velocity per unit joint rate.
    Mat3 local;
    local << bt::toEigen(link.m_cachedRVector), bt::toEigen(link.getAxisTop(0)), bt::toEigen(link.getAxisBottom(0));
    const Mat3 world = c.R_WP.lazyProduct(local);
    const double qd = qd_all[link.m_dofOffset];
    c.p_WPo = p.p_WPo + world.col(0);
    c.omega_W = p.omega_W + qd * world.col(1);
    c.v_W = p.v_W + p.omega_W.cross(world.col(0)) + qd * world.col(2);
  }
}

bool BulletRobot::updateStateKey() const {
  // Everything linkStates reads: the base pose, the joint positions behind the cached joint
  // transforms, and the velocity vector (base twist, then joint speeds), compared bit for bit
  // (equal bits give equal states, NaN included) and stored.
  const int n = mb_->getNumLinks();
  const auto n_vel = static_cast<std::size_t>(6 + mb_->getNumDofs());
  const std::size_t size = 7 + n_vel + static_cast<std::size_t>(n);
  bool changed = current_key_.size() != size;
  if (changed) current_key_.assign(size, 0.0);
  double* k = current_key_.data();
  auto put = [&k, &changed](const double* x, std::size_t count) {
    if (std::memcmp(k, x, count * sizeof(double)) != 0) {
      changed = true;
      std::memcpy(k, x, count * sizeof(double));
    }
    k += count;
  };
  put(&mb_->getBasePos()[0], 3);
  put(&mb_->getWorldToBaseRot()[0], 4);
  put(mb_->getVelocityVector(), n_vel);
  for (int j = 0; j < n; ++j) {
    std::uint64_t stored, now;  // one value: compared as bits in a register, not through memcmp
    std::memcpy(&stored, k, sizeof stored);
    std::memcpy(&now, &mb_->getLink(j).m_jointPos[0], sizeof now);
    changed |= stored != now;
    std::memcpy(k++, &now, sizeof now);
  }
  return changed;
}

const std::vector<LinkState>& BulletRobot::currentLinkStates() const {
  if (updateStateKey()) linkStates(current_);
  return current_;
}

Pose BulletRobot::rootPose_W() const {
  Pose T_W_P0 = Pose::Identity();
  T_W_P0.linear() = bt::toEigen(mb_->getWorldToBaseRot()).toRotationMatrix().transpose();
  T_W_P0.translation() = bt::toEigen(mb_->getBasePos());
  return T_W_P0 * T_P0L0_;
}

Vec3 BulletRobot::rootOriginVelocity_W() const {
  const Pose T_W_L = rootPose_W();
  const Vec3 com_W = bt::toEigen(mb_->getBasePos());
  return bt::toEigen(mb_->getBaseVel()) + bt::toEigen(mb_->getBaseOmega()).cross(T_W_L.translation() - com_W);
}

Vec3 BulletRobot::rootOmega_W() const { return bt::toEigen(mb_->getBaseOmega()); }

double BulletRobot::jointPosition(int j) const { return mb_->getJointPos(j); }
double BulletRobot::jointVelocity(int j) const { return mb_->getJointVel(j); }

void BulletRobot::setJointState(int j, double q, double qd) {
  mb_->setJointPos(j, q);
  mb_->setJointVel(j, qd);
}

void BulletRobot::addJointTorque(int j, double tau) { mb_->addJointTorque(j, tau); }

void BulletRobot::addLinkWrenches(const std::vector<Wrench>& w_W) {
  // Bullet's addBaseForce, addLinkForce and the torque versions add to these world-frame
  // members; done here in line.
  btMultiBody& mb = *mb_;
  mb.addBaseForce(bt::toBt(w_W[0].force_N));
  mb.addBaseTorque(bt::toBt(w_W[0].moment_Nm));
  for (std::size_t i = 1; i < w_W.size(); ++i) {
    btMultibodyLink& link = mb.getLink(bulletIndex(static_cast<int>(i)));
    link.m_appliedForce += bt::toBt(w_W[i].force_N);
    link.m_appliedTorque += bt::toBt(w_W[i].moment_Nm);
  }
}

}  // namespace castor::reference
