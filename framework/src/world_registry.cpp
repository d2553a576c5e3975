#include "mindgraph/world_registry.hpp"

#include <stdexcept>

#include "registration_stage.hpp"

namespace mindgraph {

WorldRegistry& WorldRegistry::global() {
  static WorldRegistry* registry = new WorldRegistry();
  return *registry;
}

// noinline: the return address must be the registering code's (registration_stage.hpp).
__attribute__((noinline)) void WorldRegistry::add(WorldType type) {
  if (detail::RegistrationStage* stage = detail::static_stage()) {
    stage->worlds.push_back({std::move(type), __builtin_return_address(0)});
    return;
  }
  std::lock_guard lock(mutex_);
  const std::string name = type.name;
  if (!types_.emplace(name, std::move(type)).second)
    throw std::logic_error("world type '" + name + "' is registered twice");
}

const WorldType* WorldRegistry::find(std::string_view name) const {
  std::lock_guard lock(mutex_);
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> WorldRegistry::names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [name, type] : types_) out.push_back(name);
  return out;
}

}  // namespace mindgraph
