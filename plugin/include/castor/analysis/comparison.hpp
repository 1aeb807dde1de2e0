#pragma once
// Reference against theory (physics.md 7): for each posture angle the maximum and RMS of
// |reference - theory| over the whole run and after the settle time, and the same for the joint
// torques. PostureComparison is online (constant memory, fed sample by sample while both
// simulators step in lockstep, so an hour-long run costs what a minute-long one does);
// compareTrajectories is the batch form for two stored trajectories. Angle differences are
// wrapped to (-pi, pi], so a yaw that went once round in both does not count as an error.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/io/paper_results.hpp"
#include "castor/io/posture.hpp"

namespace castor::analysis {

/// Running maximum of |e| and root mean square of e.
class ErrorAccumulator {
 public:
  void add(double e);
  double maxAbs() const { return max_abs_; }
  double rms() const;
  std::size_t count() const { return n_; }

 private:
  double max_abs_ = 0.0;
  double sum_sq_ = 0.0;
  std::size_t n_ = 0;
};

/// One error statistic per posture angle, in roll, pitch, yaw order.
using AngleErrors = std::array<ErrorAccumulator, 3>;

struct ComparisonResult {
  double settle_s = 0.0;
  AngleErrors after_settle, whole_run;                                  // rad
  std::vector<std::string> joint_names;                                 // for the torque errors
  std::vector<ErrorAccumulator> torque_after_settle, torque_whole_run;  // N m, per joint
};

class PostureComparison {
 public:
  explicit PostureComparison(double settle_s, std::vector<std::string> joint_names = {});

  /// Both samples must be at the same time (to 1e-9 s); std::invalid_argument otherwise.
  void add(const io::PostureSample& reference, const io::PostureSample& theory);
  /// Joint torques at time t_s, one per joint name given to the constructor.
  void addTorques(double t_s, const Eigen::VectorXd& reference_Nm, const Eigen::VectorXd& theory_Nm);

  const ComparisonResult& result() const { return r_; }

 private:
  ComparisonResult r_;
};

/// Batch comparison of two trajectories sampled at the same times.
ComparisonResult compareTrajectories(const std::vector<io::PostureSample>& reference,
                                     const std::vector<io::PostureSample>& theory, double settle_s);

/// Text table: per angle the reference and theory amplitudes, our maximum and RMS errors after the
/// settle time and over the whole run, and, given the paper's maxima (io/paper_results.hpp: for
/// one of the paper's scenes), a note with them beside it.
std::string comparisonTable(const ComparisonResult& r, const std::array<double, 3>& reference_amplitude_rad,
                            const std::array<double, 3>& theory_amplitude_rad, const std::optional<io::PaperMaxError>& paper);

}  // namespace castor::analysis
