#include "castor/analysis/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace castor::analysis {

namespace {

constexpr double kRad2Deg = 180.0 / M_PI;

double wrappedDifference(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

void requireSameTime(double t_ref, double t_th) {
  if (std::abs(t_ref - t_th) > 1e-9 * std::max(1.0, std::abs(t_ref)))
    throw std::invalid_argument("comparison: reference sample at t = " + std::to_string(t_ref) +
                                " s paired with a theory sample at t = " + std::to_string(t_th) + " s");
}

}  // namespace

void ErrorAccumulator::add(double e) {
  max_abs_ = std::max(max_abs_, std::abs(e));
  sum_sq_ += e * e;
  ++n_;
}

double ErrorAccumulator::rms() const { return n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0; }

PostureComparison::PostureComparison(double settle_s, std::vector<std::string> joint_names) {
  r_.settle_s = settle_s;
  r_.torque_after_settle.resize(joint_names.size());
  r_.torque_whole_run.resize(joint_names.size());
  r_.joint_names = std::move(joint_names);
}

void PostureComparison::add(const io::PostureSample& ref, const io::PostureSample& th) {
  requireSameTime(ref.t_s, th.t_s);
  const double e[3] = {wrappedDifference(ref.euler.roll_rad, th.euler.roll_rad), ref.euler.pitch_rad - th.euler.pitch_rad,
                       wrappedDifference(ref.euler.yaw_rad, th.euler.yaw_rad)};
  for (int i = 0; i < 3; ++i) {
    r_.whole_run[static_cast<std::size_t>(i)].add(e[i]);
    if (ref.t_s >= r_.settle_s) r_.after_settle[static_cast<std::size_t>(i)].add(e[i]);
  }
}

void PostureComparison::addTorques(double t_s, const Eigen::VectorXd& ref, const Eigen::VectorXd& th) {
  const auto n = static_cast<Eigen::Index>(r_.joint_names.size());
  if (ref.size() != n || th.size() != n)
    throw std::invalid_argument("comparison: expected " + std::to_string(n) + " joint torques, got " +
                                std::to_string(ref.size()) + " and " + std::to_string(th.size()));
  for (Eigen::Index j = 0; j < n; ++j) {
    const double e = ref[j] - th[j];
    r_.torque_whole_run[static_cast<std::size_t>(j)].add(e);
    if (t_s >= r_.settle_s) r_.torque_after_settle[static_cast<std::size_t>(j)].add(e);
  }
}

ComparisonResult compareTrajectories(const std::vector<io::PostureSample>& ref, const std::vector<io::PostureSample>& th,
                                     double settle_s) {
  if (ref.size() != th.size())
    throw std::invalid_argument("comparison: the trajectories have " + std::to_string(ref.size()) + " and " +
                                std::to_string(th.size()) + " samples");
  PostureComparison c(settle_s);
  for (std::size_t i = 0; i < ref.size(); ++i) c.add(ref[i], th[i]);
  return c.result();
}

std::string comparisonTable(const ComparisonResult& r, const std::array<double, 3>& ref_amp, const std::array<double, 3>& th_amp,
                            const std::optional<io::PaperMaxError>& paper) {
  const char* names[3] = {"roll", "pitch", "yaw"};
  std::string out;
  char line[256];
  // Verification: both simulators share the force laws, gait and robot, so the error measures
  // the two solvers; the paper's ADAMS-vs-MATLAB errors measure its simplifications and belong
  // beside the ablation's variant that makes them (docs/physics.md §7), not in this table.
  std::snprintf(line, sizeof line, "Verification, reference (Bullet) vs theory, degrees; errors after t = %.1f s unless marked\n",
                r.settle_s);
  out += line;
  std::snprintf(line, sizeof line, "%-6s %10s %10s %10s %10s %12s %12s\n", "angle", "ref p-p", "theory p-p", "max |err|",
                "rms err", "max (whole)", "rms (whole)");
  out += line;
  for (std::size_t i = 0; i < 3; ++i) {
    std::snprintf(line, sizeof line, "%-6s %10.3f %10.3f %10.3f %10.3f %12.3f %12.3f\n", names[i], ref_amp[i] * kRad2Deg,
                  th_amp[i] * kRad2Deg, r.after_settle[i].maxAbs() * kRad2Deg, r.after_settle[i].rms() * kRad2Deg,
                  r.whole_run[i].maxAbs() * kRad2Deg, r.whole_run[i].rms() * kRad2Deg);
    out += line;
  }
  out += "(shared force laws: the error is the two integrators'; `castor validate` checks the physics)\n";
  if (paper) {
    std::snprintf(line, sizeof line,
                  "(the paper's ADAMS-vs-MATLAB maxima, roll %.2f, pitch %.2f, yaw %.2f, %s: compare them with `castor "
                  "ablation`'s \"paper's 5 simplifications\" row)\n",
                  paper->roll_pitch_yaw_deg[0], paper->roll_pitch_yaw_deg[1], paper->roll_pitch_yaw_deg[2], paper->gait.c_str());
    out += line;
  }
  return out;
}

}  // namespace castor::analysis
