#include "castor/sensors/imu.hpp"

#include <cmath>

namespace castor::sensors {

ImuReading idealImuReading(const ImuMount& m, const BodyMotion& b, const Vec3& g_W) {
  const Vec3& p = m.p_BoS_B;
  const Vec3 a_S_W = b.a_Bo_W + b.R_WB * (b.alpha_B.cross(p) + b.omega_B.cross(b.omega_B.cross(p)));
  const Mat3 R_SB = m.R_BS.transpose();
  ImuReading r;
  r.gyro_radps_S = R_SB * b.omega_B;
  r.specific_force_mps2_S = R_SB * (b.R_WB.transpose() * (a_S_W - g_W));
  return r;
}

namespace {
// Distinct, well-separated seeds for each stream from one user seed (SplitMix64's own increment).
std::uint64_t streamSeed(std::uint64_t seed, unsigned stream) {
  return seed * 0x2545F4914F6CDD1DULL + 0x9E3779B97F4A7C15ULL * (stream + 1);
}

// True once t_s has reached sample index k at rate_hz; robust to the round-off of t = n dt.
bool dueAt(double t_s, long k, double rate_hz) { return t_s * rate_hz >= static_cast<double>(k) - 1e-9; }
}  // namespace

ImuSpec consumerMemsImu() {
  ImuSpec s;
  s.gyro = {2.4e-4, 2.0e-5, 100.0};   // rad/s/sqrt(Hz), rad/s, s
  s.accel = {1.7e-3, 4.0e-4, 100.0};  // m/s^2/sqrt(Hz), m/s^2, s
  return s;
}

DepthSpec pressureDepthSensor() {
  DepthSpec s;
  s.noise_m = 0.002;
  return s;
}

Imu::Imu(const ImuSpec& spec) : spec_(spec) {
  for (unsigned i = 0; i < 6; ++i) noise_.emplace_back(i < 3 ? spec.gyro : spec.accel, spec.rate_hz, streamSeed(spec.seed, i));
}

bool Imu::due(double t_s) const { return dueAt(t_s, next_index_, spec_.rate_hz); }

const ImuReading& Imu::sample(double t_s, const BodyMotion& motion, const Vec3& g_W) {
  if (!dueAt(t_s, next_index_, spec_.rate_hz)) return last_;
  while (dueAt(t_s, next_index_ + 1, spec_.rate_hz)) ++next_index_;  // a late call takes one sample, not many
  ++next_index_;
  last_ = idealImuReading(spec_.mount, motion, g_W);
  for (int i = 0; i < 3; ++i) {
    last_.gyro_radps_S[i] += noise_[static_cast<std::size_t>(i)].next();
    last_.specific_force_mps2_S[i] += noise_[static_cast<std::size_t>(i + 3)].next();
  }
  return last_;
}

DepthSensor::DepthSensor(const DepthSpec& spec) : spec_(spec), noise_(streamSeed(spec.seed, 6)) {}

bool DepthSensor::due(double t_s) const { return dueAt(t_s, next_index_, spec_.rate_hz); }

double DepthSensor::sample(double t_s, const Vec3& p_Bo_W, const Mat3& R_WB) {
  if (!dueAt(t_s, next_index_, spec_.rate_hz)) return last_m_;
  while (dueAt(t_s, next_index_ + 1, spec_.rate_hz)) ++next_index_;
  ++next_index_;
  last_m_ = depthBelowSurface_m(p_Bo_W + R_WB * spec_.p_BoS_B, spec_.surface_z_m) + spec_.noise_m * noise_.next();
  return last_m_;
}

}  // namespace castor::sensors
