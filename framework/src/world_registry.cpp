#include "mindgraph/world_registry.hpp"

#include <stdexcept>

namespace mindgraph {

WorldRegistry& WorldRegistry::global() {
  static WorldRegistry* registry = new WorldRegistry();
  return *registry;
}

void WorldRegistry::add(WorldType type) {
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
