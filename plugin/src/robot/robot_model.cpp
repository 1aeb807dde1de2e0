#include "castor/robot/robot_model.hpp"

#include <algorithm>

namespace castor::robot {

const Visual* firstMeshVisual(const Link& link) {
  for (const Visual& v : link.visuals)
    if (v.shape == Visual::Shape::mesh) return &v;
  return nullptr;
}

int RobotModel::linkIndex(const std::string& n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotModel::jointIndex(const std::string& n) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

double RobotModel::totalMass_kg() const {
  double m = 0.0;
  for (const Link& l : links) m += l.inertial.mass_kg;
  return m;
}

std::vector<int> RobotModel::chainTo(int link) const {
  std::vector<int> chain;
  for (int j = links[link].parent_joint; j >= 0; j = links[joints[j].parent_link].parent_joint) chain.push_back(j);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace castor::robot
