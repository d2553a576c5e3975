#pragma once
// The grid protocols library's registration (the protocols grid_episodic and multi_agent,
// the sections agents and interaction), and the standard library: everything the tree's
// programs register.
#include "mindgraph/program_registry.hpp"

namespace mindgraph::experiment {

/// grid_episodic, multi_agent and their sections (docs/protocols.md, docs/multi-agent.md).
void register_grid_protocols(Registry& registry);

/// Everything the tree's programs register: the framework's, the grid's, the codelet
/// library's, the arena's, the experiment library's and the grid protocols' built-ins, in that order (the
/// CLI, the Python module and the test programs call this).
void register_standard_library(Registry& registry);

/// A registry with the standard library registered, in use for the object's lifetime: what
/// a program of the tree makes first (`mindgraph::experiment::StandardRegistry registry;`
/// at the top of main).
class StandardRegistry {
 public:
  StandardRegistry() : in_use_((register_standard_library(registry_), registry_)) {}
  Registry& registry() { return registry_; }

 private:
  Registry registry_;
  RegistryScope in_use_;
};

}  // namespace mindgraph::experiment
