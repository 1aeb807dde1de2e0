#pragma once
// Private to the scene loader: a scene's TOML merged with the base scenes it extends, as a
// LoadCache keeps it for the next load of the same text.

#include <toml++/toml.h>

#include <string>
#include <utility>
#include <vector>

namespace castor::scene::detail {

struct ResolvedTree {
  std::string key;                                               // source name, base folder, text
  std::vector<std::pair<std::string, std::string>> base_stamps;  // base scene, mesh::fileStamp
  toml::table root;                                              // its nodes keep the file and line they were parsed from
};

}  // namespace castor::scene::detail
