#include "mindgraph/experiment/builtins.hpp"

#include "builtin_parts.hpp"

namespace mindgraph::experiment {

void register_builtins(Registry& registry) {
  ProtocolRegistry::in(registry).add(episodic_protocol_type());
  registry.add_section(record_section());
  registry.add_section(run_section());
}

}  // namespace mindgraph::experiment
