#pragma once
// The experiment library's built-in protocols and sections, one function in the source
// file of each; register_builtins (builtins.cpp) adds them.
#include <vector>

#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/experiment/protocol.hpp"

namespace mindgraph::experiment {

ProtocolType episodic_protocol_type();                    // episodic_protocol.cpp
ProtocolType multi_agent_protocol_type();                 // multi_agent_protocol.cpp
ProtocolType grid_episodic_protocol_type();               // settings.cpp
std::vector<ArchitectureSection> multi_agent_sections();  // agents, interaction
ArchitectureSection record_section();                     // recorder.cpp
ArchitectureSection run_section();                        // run_section.cpp

}  // namespace mindgraph::experiment
