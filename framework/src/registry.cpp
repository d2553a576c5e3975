#include "mindgraph/registry.hpp"

#include <stdexcept>

#include "mindgraph/program_registry.hpp"

namespace mindgraph {

CodeletRegistry& CodeletRegistry::current() { return Registry::current().codelets(); }

void CodeletRegistry::add(CodeletType type) {
  std::lock_guard lock(mutex_);
  if (type.origin.empty()) type.origin = "builtin";
  const std::string name = type.manifest.type_name();
  if (auto it = types_.find(name); it != types_.end())
    throw std::logic_error("codelet type '" + name + "' is registered twice: by " +
                           it->second->origin + " and by " + type.origin);
  types_.emplace(name, std::make_unique<CodeletType>(std::move(type)));
}

const CodeletType* CodeletRegistry::find(std::string_view type_name) const {
  std::lock_guard lock(mutex_);
  auto it = types_.find(type_name);
  return it == types_.end() ? nullptr : it->second.get();
}

std::vector<std::string> CodeletRegistry::names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [name, type] : types_) out.push_back(name);
  return out;
}

std::vector<const CodeletType*> CodeletRegistry::all() const {
  std::lock_guard lock(mutex_);
  std::vector<const CodeletType*> out;
  for (const auto& [name, type] : types_) out.push_back(type.get());
  return out;
}

std::vector<std::unique_ptr<CodeletType>> CodeletRegistry::take_all() {
  std::lock_guard lock(mutex_);
  std::vector<std::unique_ptr<CodeletType>> out;
  for (auto& [name, type] : types_) out.push_back(std::move(type));
  types_.clear();
  return out;
}

}  // namespace mindgraph
