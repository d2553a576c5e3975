#include "mindgraph/experiment/standard_library.hpp"

#include "grid_builtin_parts.hpp"
#include "mindgraph/arena/builtins.hpp"
#include "mindgraph/codelets/builtins.hpp"
#include "mindgraph/experiment/builtins.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/grid/builtins.hpp"

namespace mindgraph::experiment {

void register_grid_protocols(Registry& registry) {
  ProtocolRegistry& protocols = ProtocolRegistry::in(registry);
  protocols.add(multi_agent_protocol_type());
  protocols.add(grid_episodic_protocol_type());
  for (auto& section : multi_agent_sections()) registry.add_section(std::move(section));
}

void register_standard_library(Registry& registry) {
  mindgraph::register_builtins(registry);
  grid::register_builtins(registry);
  codelets::register_builtins(registry);
  arena::register_builtins(registry);
  experiment::register_builtins(registry);
  register_grid_protocols(registry);
}

}  // namespace mindgraph::experiment
