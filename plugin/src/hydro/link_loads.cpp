#include "castor/hydro/link_loads.hpp"

#include <map>
#include <utility>

namespace castor::hydro {

LinkLoads::LinkLoads(std::vector<Foot> feet, std::vector<Limb> limbs, double rho_kgm3)
    : feet_(std::move(feet)), limbs_(std::move(limbs)), rho_kgm3_(rho_kgm3) {
  // Group by link so each link's flow and rotation are computed once a step.
  std::map<std::size_t, LinkGroup> by_link;
  for (std::size_t k = 0; k < feet_.size(); ++k) by_link[static_cast<std::size_t>(feet_[k].link)].feet.push_back(k);
  for (std::size_t k = 0; k < limbs_.size(); ++k) by_link[static_cast<std::size_t>(limbs_[k].link)].limbs.push_back(k);
  for (auto& [link, group] : by_link) {
    group.link = link;
    groups_.push_back(std::move(group));
  }
}

std::vector<int> LinkLoads::links() const {
  std::vector<int> out;
  for (const LinkGroup& g : groups_) out.push_back(static_cast<int>(g.link));
  return out;
}

}  // namespace castor::hydro
