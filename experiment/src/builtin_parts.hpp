#pragma once
// The experiment library's built-in protocol and sections, one function in the source file
// of each; register_builtins (builtins.cpp) adds them.
#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/experiment/protocol.hpp"

namespace mindgraph::experiment {

ProtocolType episodic_protocol_type();  // episodic_protocol.cpp
ArchitectureSection record_section();   // recorder.cpp
ArchitectureSection run_section();      // run_section.cpp

}  // namespace mindgraph::experiment
