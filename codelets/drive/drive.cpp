#include "mindgraph/codelets/drive/drive.hpp"

#include <stdexcept>

namespace mindgraph::motivation {

int need_index(const grid::GridWorldConfig& world, std::string_view name) {
  if (name.empty() && !world.needs.empty()) return 0;
  std::string names;
  for (std::size_t i = 0; i < world.needs.size(); ++i) {
    if (world.needs[i].name == name) return static_cast<int>(i);
    names += (names.empty() ? "" : ", ") + world.needs[i].name;
  }
  throw std::invalid_argument("params.need is '" + std::string(name) +
                              "', but the world's needs are " +
                              (names.empty() ? std::string("none") : names));
}

}  // namespace mindgraph::motivation
