#include "castor/analysis/posture_stats.hpp"

#include <algorithm>
#include <cmath>

namespace castor::analysis {

void PostureStats::add(const io::PostureSample& s) {
  if (s.t_s < settle_s_) return;
  const double a[3] = {s.euler.roll_rad, s.euler.pitch_rad, s.euler.yaw_rad};
  if (n_ == 0) first_ = s;
  // The sample nearest the end of a cycle (within half a sample interval) closes it: the samples
  // before it are the cycle's, and its height is where the cycle ended.
  if (period_s_ > 0.0) {
    const double tol = n_ > 0 ? 0.5 * (s.t_s - last_.t_s) : 0.0;
    while (s.t_s >= first_.t_s + static_cast<double>(cycles_ + 1) * period_s_ - tol) {
      ++cycles_;
      std::copy(run_sum_, run_sum_ + 3, cycle_sum_);
      cycle_n_ = run_n_;
      cycle_end_t_s_ = s.t_s;
      cycle_end_z_m_ = s.p_WBo.z();
    }
  }
  for (int i = 0; i < 3; ++i) {
    min_[i] = std::min(min_[i], a[i]);
    max_[i] = std::max(max_[i], a[i]);
    run_sum_[i] += a[i];
  }
  ++run_n_;
  sum_u_ += s.v_B.x();
  last_ = s;
  ++n_;
}

std::array<double, 3> PostureStats::peakAbs() const {
  if (n_ == 0) return {0.0, 0.0, 0.0};
  return {std::max(std::abs(min_[0]), std::abs(max_[0])), std::max(std::abs(min_[1]), std::abs(max_[1])),
          std::max(std::abs(min_[2]), std::abs(max_[2]))};
}

std::array<double, 3> PostureStats::meanAngles() const {
  const double* sum = period_s_ > 0.0 ? cycle_sum_ : run_sum_;
  const std::size_t n = period_s_ > 0.0 ? cycle_n_ : run_n_;
  if (n == 0) return {0.0, 0.0, 0.0};
  const double k = 1.0 / static_cast<double>(n);
  return {sum[0] * k, sum[1] * k, sum[2] * k};
}

double PostureStats::meanVerticalSpeed() const {
  if (period_s_ > 0.0) {
    if (cycles_ == 0) return 0.0;
    return (cycle_end_z_m_ - first_.p_WBo.z()) / (cycle_end_t_s_ - first_.t_s);
  }
  if (n_ < 2 || last_.t_s <= first_.t_s) return 0.0;
  return (last_.p_WBo.z() - first_.p_WBo.z()) / (last_.t_s - first_.t_s);
}

double PostureStats::meanHorizontalSpeed() const {
  if (n_ < 2 || last_.t_s <= first_.t_s) return 0.0;
  return (last_.p_WBo - first_.p_WBo).head<2>().norm() / (last_.t_s - first_.t_s);
}

}  // namespace castor::analysis
