#include "mindgraph/world.hpp"

#include <stdexcept>

namespace mindgraph {

const std::vector<std::string>& World::places() const {
  static const std::vector<std::string> none;
  return none;
}

void World::reset_to_test_start(std::size_t index) {
  throw std::logic_error("this world has no test starts (asked for start " + std::to_string(index) +
                         ")");
}

}  // namespace mindgraph
