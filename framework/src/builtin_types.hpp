#pragma once
// The framework's built-in types, registered by register_builtins(Registry&)
// (framework/src/builtins.cpp).
#include "mindgraph/value_type.hpp"
#include "mindgraph/world_registry.hpp"

namespace mindgraph::detail {

/// bool, int, double, string, vector, matrix (value_type.cpp).
void register_builtin_memory_types(TypeRegistry& registry);
/// `world: {type: external}` (world_registry.cpp).
WorldType external_world_type();

}  // namespace mindgraph::detail
