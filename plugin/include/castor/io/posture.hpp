#pragma once
// The posture sample every trajectory starts with (reference.csv and theory.csv alike):
//   t, x y z (world, m), roll pitch yaw (Z-Y-X Euler of the body frame, rad),
//   u v w (body-frame velocity of the body frame origin, m/s), p q r (body-frame angular rate, rad/s)

#include <array>
#include <string>

#include "castor/core/euler.hpp"
#include "castor/core/types.hpp"

namespace castor::io {

inline constexpr std::array<const char*, 13> kPostureColumns = {"t", "x", "y", "z", "roll", "pitch", "yaw",
                                                                "u", "v", "w", "p", "q",    "r"};

struct PostureSample {
  double t_s = 0.0;
  Vec3 p_WBo = Vec3::Zero();
  EulerZYX euler;
  Vec3 v_B = Vec3::Zero();
  Vec3 omega_B = Vec3::Zero();

  void toArray(double* out) const {
    const double v[13] = {t_s,     p_WBo.x(), p_WBo.y(), p_WBo.z(),   euler.roll_rad, euler.pitch_rad, euler.yaw_rad,
                          v_B.x(), v_B.y(),   v_B.z(),   omega_B.x(), omega_B.y(),    omega_B.z()};
    for (int i = 0; i < 13; ++i) out[i] = v[i];
  }
};

/// Builds a sample from the body frame's pose and the world velocity of its origin; roll and yaw
/// are unwrapped against `previous` so that sampled angles are continuous.
PostureSample makePostureSample(double t_s, const Vec3& p_WBo, const Mat3& R_WB, const Vec3& v_W, const Vec3& omega_W,
                                const PostureSample* previous);

}  // namespace castor::io
