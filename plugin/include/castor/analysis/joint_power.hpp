#pragma once
// Mechanical power of the joint drives and the cost of transport (physics.md 4.8), from the
// sampled rows of a run: each joint's power tau q', their mean after the settle time (net, and
// the positive part alone) and the dimensionless cost of transport P+ / (m g u).

#include <Eigen/Core>
#include <optional>

namespace castor::analysis {

/// Each joint's power, tau_j qd_j (W): positive while the drive does work on the limb.
Eigen::VectorXd jointPower_W(const Eigen::VectorXd& tau_Nm, const Eigen::VectorXd& qd_radps);

/// Means over the samples at or after the settle time (the samples PostureStats averages).
class JointPowerStats {
 public:
  explicit JointPowerStats(double settle_s) : settle_s_(settle_s) {}
  /// power_W: one sample's per-joint powers.
  void add(double t_s, const Eigen::VectorXd& power_W);
  /// True when a sample at t_s enters the means (it is not before the settle time).
  bool counts(double t_s) const { return t_s >= settle_s_; }
  /// Mean of sum_j tau_j qd_j: what the drives put in, less what the legs gave back.
  double meanNet_W() const { return n_ ? net_sum_ / static_cast<double>(n_) : 0.0; }
  /// Mean of sum_j max(tau_j qd_j, 0): what drives that cannot recover energy, and cannot pass
  /// it from one joint to another, must supply.
  double meanPositive_W() const { return n_ ? positive_sum_ / static_cast<double>(n_) : 0.0; }
  std::size_t count() const { return n_; }

 private:
  double settle_s_;
  double net_sum_ = 0.0, positive_sum_ = 0.0;
  std::size_t n_ = 0;
};

/// P+ / (m g u), dimensionless; empty if the mean forward speed u is not positive (the robot
/// did not move forward, so no distance to charge the energy to) or m g is not.
std::optional<double> costOfTransport(double mean_positive_power_W, double mass_kg, double g_mps2, double u_mps);

}  // namespace castor::analysis
