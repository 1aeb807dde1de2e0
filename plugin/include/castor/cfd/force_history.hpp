#pragma once
// What an OpenFOAM run leaves that castor reads: the forces function object's history (force.dat
// and moment.dat: time, then total, pressure and viscous parts as "(x y z)" groups), the
// solverInfo function object's residuals (solverInfo.dat, tab-separated with a header naming the
// columns) and the yPlus function object's y+ (yPlus.dat: time, patch, min, max, average).
// Every reader throws InputError naming the file and the line it cannot read.

#include <map>
#include <string>
#include <vector>

#include "castor/core/types.hpp"

namespace castor::cfd {

struct ForceSample {
  double time = 0.0;  // s (unsteady) or the iteration (steady)
  Vec3 force_N = Vec3::Zero(), pressure_force_N = Vec3::Zero(), viscous_force_N = Vec3::Zero();
  Vec3 moment_Nm = Vec3::Zero(), pressure_moment_Nm = Vec3::Zero(), viscous_moment_Nm = Vec3::Zero();
};

/// force.dat and moment.dat of one run, joined by time (both must list the same times).
std::vector<ForceSample> readForceHistory(const std::string& force_dat, const std::string& moment_dat);

/// solverInfo.dat: per field's initial residual ("Ux", "Uy", "Uz", "p", "k", "omega") its
/// history, one value per row; `times` the rows' times.
struct Residuals {
  std::vector<double> times;
  std::map<std::string, std::vector<double>> initial;
};
Residuals readResiduals(const std::string& solver_info_dat);

/// y+ on one patch at the last time yPlus.dat lists; found = false if the file lists none.
struct YPlus {
  bool found = false;
  double time = 0.0, min = 0.0, max = 0.0, average = 0.0;
};
YPlus readYPlus(const std::string& yplus_dat, const std::string& patch);

/// Every y+ row of the patch: min over the rows' minima, max over their maxima, mean of averages.
YPlus yPlusRange(const std::string& yplus_dat, const std::string& patch);

}  // namespace castor::cfd
