#include "mindgraph/experiment/builtins.hpp"

#include "builtin_parts.hpp"
#include "mindgraph/codelets/builtins.hpp"
#include "mindgraph/grid/builtins.hpp"

namespace mindgraph::experiment {

void register_builtins(Registry& registry) {
  ProtocolRegistry& protocols = ProtocolRegistry::in(registry);
  protocols.add(episodic_protocol_type());
  protocols.add(multi_agent_protocol_type());
  protocols.add(grid_episodic_protocol_type());
  for (auto& section : multi_agent_sections()) registry.add_section(std::move(section));
  registry.add_section(record_section());
  registry.add_section(run_section());
}

void register_standard_library(Registry& registry) {
  mindgraph::register_builtins(registry);
  grid::register_builtins(registry);
  codelets::register_builtins(registry);
  experiment::register_builtins(registry);
}

}  // namespace mindgraph::experiment
