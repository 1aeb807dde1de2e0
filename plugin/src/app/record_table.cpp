#include "record_table.hpp"

#include "castor/control/controllers.hpp"
#include "castor/io/record_columns.hpp"
#include "castor/sensors/sensor_set.hpp"

namespace castor::app {

namespace {

void addPosture(std::vector<RecordColumn>& cols) {
  for (std::size_t k = 0; k < io::kPostureColumns.size(); ++k)
    cols.push_back({io::kPostureColumns[k], [k](const SampleValues& s) {
                      double v[13];
                      s.posture.toArray(v);
                      return v[k];
                    }});
}

// What both records end with: the joint rates and powers, the sensors' held readings and the
// controller's commands (when they run).
void addRatesSensorsCommands(const scene::Scene& sc, std::vector<RecordColumn>& cols) {
  for (std::size_t j = 0; j < sc.robot.joints.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    cols.push_back({io::jointRateColumn(sc.robot.joints[j].name), [i](const SampleValues& s) { return (*s.qd_radps)[i]; }});
  }
  for (std::size_t j = 0; j < sc.robot.joints.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    cols.push_back({io::jointPowerColumn(sc.robot.joints[j].name), [i](const SampleValues& s) { return (*s.power_W)[i]; }});
  }
  const std::vector<std::string> sensor_names = sensors::SensorSet::columns(sc.sensors);
  for (std::size_t k = 0; k < sensor_names.size(); ++k)
    cols.push_back({sensor_names[k], [k](const SampleValues& s) { return s.sensors[k]; }});
  if (sc.control.enabled()) {
    const std::vector<std::string> command_names = control::ControlLoop::columns(sc.control.leg_names);
    for (std::size_t k = 0; k < command_names.size(); ++k)
      cols.push_back({command_names[k], [k](const SampleValues& s) { return s.commands[k]; }});
  }
}

}  // namespace

std::vector<RecordColumn> referenceRecord(const scene::Scene& sc) {
  std::vector<RecordColumn> cols;
  addPosture(cols);
  for (std::size_t j = 0; j < sc.robot.joints.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    cols.push_back({io::jointAngleColumn(sc.robot.joints[j].name), [i](const SampleValues& s) { return (*s.q_rad)[i]; }});
  }
  for (std::size_t j = 0; j < sc.robot.joints.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    cols.push_back({io::jointTorqueColumn(sc.robot.joints[j].name), [i](const SampleValues& s) { return (*s.torque_Nm)[i]; }});
  }
  if (sc.feet_forces)
    for (std::size_t f = 0; f < sc.feet.size(); ++f) {
      const std::string n = sc.robot.links[static_cast<std::size_t>(sc.feet[f].link)].name;
      for (int k = 0; k < 3; ++k)
        cols.push_back({io::footDragColumn(n, k), [f, k](const SampleValues& s) { return (*s.feet)[f].drag_N[k]; }});
      for (int k = 0; k < 3; ++k)
        cols.push_back({io::footLiftColumn(n, k), [f, k](const SampleValues& s) { return (*s.feet)[f].lift_N[k]; }});
      cols.push_back({io::footAlphaColumn(n), [f](const SampleValues& s) { return (*s.feet)[f].alpha_rad(); }});
      cols.push_back({io::webAreaColumn(n), [f](const SampleValues& s) { return (*s.feet)[f].area_m2; }});
    }
  addRatesSensorsCommands(sc, cols);
  return cols;
}

std::vector<RecordColumn> theoryRecord(const scene::Scene& sc) {
  std::vector<RecordColumn> cols;
  addPosture(cols);
  for (std::size_t j = 0; j < sc.robot.joints.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    cols.push_back({io::jointTorqueColumn(sc.robot.joints[j].name), [i](const SampleValues& s) { return s.legs->torque_Nm[i]; }});
  }
  // Each hip's wrench on the body (the legs' root joints, model order), then their sum; body
  // axes, moment about the body's centre of mass.
  const auto wrench = [&cols](const std::string& who, const std::function<const Wrench&(const SampleValues&)>& of) {
    for (int k = 0; k < 3; ++k)
      cols.push_back({io::hipWrenchColumn(who, k), [of, k](const SampleValues& s) { return of(s).force_N[k]; }});
    for (int k = 0; k < 3; ++k)
      cols.push_back({io::hipWrenchColumn(who, 3 + k), [of, k](const SampleValues& s) { return of(s).moment_Nm[k]; }});
  };
  std::size_t hip = 0;
  for (const auto& j : sc.robot.joints)
    if (j.parent_link == 0) {
      const std::size_t h = hip++;
      wrench(j.name, [h](const SampleValues& s) -> const Wrench& { return s.legs->hip_on_body_B[h]; });
    }
  wrench("total", [](const SampleValues& s) -> const Wrench& { return s.legs->hips_on_body_B; });
  addRatesSensorsCommands(sc, cols);
  return cols;
}

std::vector<std::string> columnNames(const std::vector<RecordColumn>& columns) {
  std::vector<std::string> names;
  names.reserve(columns.size());
  for (const RecordColumn& c : columns) names.push_back(c.name);
  return names;
}

void fillRow(const std::vector<RecordColumn>& columns, const SampleValues& sample, std::vector<double>& row) {
  row.resize(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) row[c] = columns[c].value(sample);
}

}  // namespace castor::app
