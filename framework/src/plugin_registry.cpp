#include "mindgraph/plugin_registry.hpp"

#include "mindgraph/diagnostics.hpp"
#include "registration_stage.hpp"

namespace mindgraph {

Registry& Registry::add_codelet_type(CodeletType type) {
  stage_->codelets.push_back({std::move(type), nullptr});
  return *this;
}

Registry& Registry::add_memory_type_info(TypeInfo info) {
  stage_->types.push_back({std::make_unique<TypeInfo>(std::move(info)), nullptr});
  return *this;
}

Registry& Registry::add_world_type(WorldType type) {
  stage_->worlds.push_back({std::move(type), nullptr});
  return *this;
}

void register_types(const std::function<void(Registry&)>& registration,
                    const std::string& origin) {
  detail::RegistrationStage stage;
  Registry registry(stage);
  registration(registry);
  const std::vector<std::string> taken = stage.conflicts();
  if (!taken.empty()) {
    Diagnostic d;  // no location: the registration is code, not a file
    d.message = origin + " registers names that exist already: ";
    for (std::size_t i = 0; i < taken.size(); ++i) d.message += (i ? ", " : "") + taken[i];
    d.expected = "type names that are not registered yet";
    throw InputError(std::move(d));
  }
  stage.commit(origin);
}

}  // namespace mindgraph
