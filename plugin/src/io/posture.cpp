#include "castor/io/posture.hpp"

namespace castor::io {

PostureSample makePostureSample(double t_s, const Vec3& p_WBo, const Mat3& R_WB, const Vec3& v_W, const Vec3& omega_W,
                                const PostureSample* previous) {
  PostureSample s;
  s.t_s = t_s;
  s.p_WBo = p_WBo;
  s.euler = eulerFromRotation(R_WB);
  if (previous) {
    s.euler.roll_rad = unwrapNear(s.euler.roll_rad, previous->euler.roll_rad);
    s.euler.yaw_rad = unwrapNear(s.euler.yaw_rad, previous->euler.yaw_rad);
  }
  s.v_B = R_WB.transpose() * v_W;
  s.omega_B = R_WB.transpose() * omega_W;
  return s;
}

}  // namespace castor::io
