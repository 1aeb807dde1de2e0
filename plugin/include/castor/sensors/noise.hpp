#pragma once
// Seeded, portable noise for the sensor models. std::normal_distribution's algorithm is left to
// the standard library, so the same seed could give other samples with another library; these
// generators are written out (SplitMix64, Box-Muller) and give the same samples everywhere.

#include <cstdint>

#include "castor/sensors/sensor_specs.hpp"

namespace castor::sensors {

/// Standard normal samples from a 64-bit seed: SplitMix64 (Steele, Lea & Flood 2014) for uniform
/// bits, the Box-Muller transform for pairs of normals.
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : state_(seed) {}
  double next();

 private:
  std::uint64_t nextBits();
  double nextUniformOpen();  // in (0, 1)
  std::uint64_t state_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

class AxisNoise {
 public:
  AxisNoise(const AxisNoiseSpec& spec, double rate_hz, std::uint64_t seed);
  /// The error of the next sample (white part plus the current bias).
  double next();
  double bias() const { return bias_; }

 private:
  GaussianSource source_;
  double white_sigma_ = 0.0;
  double bias_decay_ = 1.0;  // exp(-1 / (rate tau))
  double bias_drive_ = 0.0;  // sigma_b sqrt(1 - decay^2), keeps the bias stationary
  double bias_ = 0.0;
};

}  // namespace castor::sensors
