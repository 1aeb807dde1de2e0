#pragma once
// Private to the run pipeline (run.cpp): each record's columns as one table of name and value,
// so the names the header carries and the values each row carries come from one place and
// cannot drift apart. referenceExtraColumns and theoryExtraColumns (app/run.hpp) are its names;
// the per-joint and per-foot names are io/record_columns.hpp's, which the renderer reads by.

#include <functional>
#include <string>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/io/posture.hpp"
#include "castor/reference/water.hpp"
#include "castor/scene/scene.hpp"
#include "castor/theory/posture_dynamics.hpp"

namespace castor::app {

/// What one row of a record is made of: the posture, the joints' rates and powers, the sensors'
/// and the controller's held values (written into `sensors` and `commands` for the row), and the
/// simulator's own part (the reference's joint angles, torques and feet; the theory's legs).
struct SampleValues {
  io::PostureSample posture;
  const Eigen::VectorXd* qd_radps = nullptr;
  const Eigen::VectorXd* power_W = nullptr;
  std::vector<double> sensors, commands;
  // The reference's.
  const Eigen::VectorXd* q_rad = nullptr;
  const Eigen::VectorXd* torque_Nm = nullptr;
  const std::vector<FootReport>* feet = nullptr;
  // The theory's.
  const theory::LegOutputs* legs = nullptr;
};

/// A record's column: its name and how its value is read from a sample.
struct RecordColumn {
  std::string name;
  std::function<double(const SampleValues&)> value;
};

/// reference.csv's columns and theory.csv's, posture first (io::kPostureColumns).
std::vector<RecordColumn> referenceRecord(const scene::Scene& scene);
std::vector<RecordColumn> theoryRecord(const scene::Scene& scene);

/// The table's names.
std::vector<std::string> columnNames(const std::vector<RecordColumn>& columns);
/// One row of the table's values for `sample`, into row (resized).
void fillRow(const std::vector<RecordColumn>& columns, const SampleValues& sample, std::vector<double>& row);

}  // namespace castor::app
