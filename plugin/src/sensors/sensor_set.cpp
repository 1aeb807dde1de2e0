#include "castor/sensors/sensor_set.hpp"

namespace castor::sensors {

BodyMotion motionOverStep(const Mat3& R_WB, const Vec3& v0_Bo_W, const Vec3& v1_Bo_W, const Vec3& omega0_W, const Vec3& omega1_W,
                          double dt_s) {
  BodyMotion m;
  m.R_WB = R_WB;
  m.a_Bo_W = (v1_Bo_W - v0_Bo_W) / dt_s;
  m.omega_B = R_WB.transpose() * omega1_W;
  m.alpha_B = R_WB.transpose() * ((omega1_W - omega0_W) / dt_s);  // alpha is the same in B and W (imu.hpp)
  return m;
}

SensorSet::SensorSet(const SensorSetSpec& spec, const Vec3& g_W) : g_W_(g_W) {
  if (spec.imu) imu_.emplace(*spec.imu);
  if (spec.depth) depth_.emplace(*spec.depth);
  n_columns_ = columns(spec).size();
}

std::vector<std::string> SensorSet::columns(const SensorSetSpec& spec) {
  std::vector<std::string> c;
  if (spec.imu) {
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string("imu_gyro_") + a + "_radps");
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string("imu_acc_") + a + "_mps2");
  }
  if (spec.depth) c.push_back("depth_m");
  return c;
}

bool SensorSet::due(double t_s) const { return (imu_ && imu_->due(t_s)) || (depth_ && depth_->due(t_s)); }

void SensorSet::sample(double t_s, const Vec3& p_Bo_W, const BodyMotion& motion) {
  if (imu_) imu_->sample(t_s, motion, g_W_);
  if (depth_) depth_->sample(t_s, p_Bo_W, motion.R_WB);
}

void SensorSet::write(double* out) const {
  std::size_t c = 0;
  if (imu_) {
    const ImuReading& r = imu_->last();
    for (int k = 0; k < 3; ++k) out[c++] = r.gyro_radps_S[k];
    for (int k = 0; k < 3; ++k) out[c++] = r.specific_force_mps2_S[k];
  }
  if (depth_) out[c++] = depth_->last();
}

}  // namespace castor::sensors
