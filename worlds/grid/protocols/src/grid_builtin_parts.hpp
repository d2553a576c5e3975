#pragma once
// The grid protocols library's built-in protocols and sections, one function in the source
// file of each; register_grid_protocols (standard_library.cpp) adds them.
#include <vector>

#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/experiment/protocol.hpp"

namespace mindgraph::experiment {

ProtocolType multi_agent_protocol_type();                 // multi_agent_protocol.cpp
ProtocolType grid_episodic_protocol_type();               // settings.cpp
std::vector<ArchitectureSection> multi_agent_sections();  // agents, interaction

}  // namespace mindgraph::experiment
