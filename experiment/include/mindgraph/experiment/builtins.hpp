#pragma once
// The experiment library's registration: its protocols (episodic, multi_agent,
// grid_episodic: docs/protocols.md) and the sections it owns (agents, interaction, record,
// run: docs/yaml-reference.md).
#include "mindgraph/program_registry.hpp"

namespace mindgraph::experiment {

void register_builtins(Registry& registry);

/// Everything the tree's programs register: the framework's, the grid's, the codelet
/// library's and this library's built-ins, in that order (the CLI, the Python module and
/// the test programs call this).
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
