#include "mindgraph/registry.hpp"

#include <stdexcept>

#include "registration_stage.hpp"

namespace mindgraph {

CodeletRegistry& CodeletRegistry::global() {
  static CodeletRegistry* registry = new CodeletRegistry();
  return *registry;
}

// noinline: the return address must be the registering code's (registration_stage.hpp).
__attribute__((noinline)) void CodeletRegistry::add(CodeletType type) {
  if (detail::RegistrationStage* stage = detail::static_stage()) {
    stage->codelets.push_back({std::move(type), __builtin_return_address(0)});
    return;
  }
  std::lock_guard lock(mutex_);
  if (type.origin.empty()) type.origin = origin_;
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

void CodeletRegistry::set_origin(std::string origin) {
  std::lock_guard lock(mutex_);
  origin_ = std::move(origin);
}

}  // namespace mindgraph
