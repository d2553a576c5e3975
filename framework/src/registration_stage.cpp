#include "registration_stage.hpp"

#include <atomic>
#include <set>
#include <typeindex>

namespace mindgraph::detail {
namespace {
std::atomic<RegistrationStage*> g_static_stage{nullptr};
}  // namespace

RegistrationStage* static_stage() { return g_static_stage.load(std::memory_order_acquire); }
void set_static_stage(RegistrationStage* stage) {
  g_static_stage.store(stage, std::memory_order_release);
}

std::vector<std::string> RegistrationStage::names() const {
  std::vector<std::string> out;
  for (const auto& c : codelets) out.push_back("codelet type '" + c.type.manifest.type_name() + "'");
  for (const auto& t : types) out.push_back("memory type '" + t.info->name + "'");
  for (const auto& w : worlds) out.push_back("world type '" + w.type.name + "'");
  return out;
}

std::vector<std::string> RegistrationStage::conflicts() const {
  std::vector<std::string> out;
  std::set<std::string> codelet_names, type_names, world_names;
  std::set<std::type_index> type_indices;
  for (const auto& c : codelets) {
    const std::string& name = c.type.manifest.type_name();
    if (const CodeletType* existing = CodeletRegistry::global().find(name))
      out.push_back("codelet type '" + name + "' (registered by " + existing->origin + ")");
    else if (!codelet_names.insert(name).second)
      out.push_back("codelet type '" + name + "' (twice by this plugin)");
  }
  for (const auto& t : types) {
    const TypeInfo& info = *t.info;
    if (TypeRegistry::global().find(info.name) != nullptr)
      out.push_back("memory type '" + info.name + "' (registered already)");
    else if (!type_names.insert(info.name).second)
      out.push_back("memory type '" + info.name + "' (twice by this plugin)");
    else if (TypeRegistry::global().find(info.index) != nullptr ||
             !type_indices.insert(info.index).second)
      out.push_back("memory type '" + info.name + "' (its C++ type " +
                    TypeRegistry::global().name_of(info.index) + " is registered already)");
  }
  for (const auto& w : worlds) {
    if (WorldRegistry::global().find(w.type.name) != nullptr)
      out.push_back("world type '" + w.type.name + "' (registered already)");
    else if (!world_names.insert(w.type.name).second)
      out.push_back("world type '" + w.type.name + "' (twice by this plugin)");
  }
  return out;
}

void RegistrationStage::commit(const std::string& origin) {
  StageSuspension direct;  // into the registries, even while a library is being opened
  // Memory types first: a codelet type's manifest names them.
  for (auto& t : types) TypeRegistry::global().insert(std::move(t.info));
  for (auto& c : codelets) {
    c.type.origin = origin;
    CodeletRegistry::global().add(std::move(c.type));
  }
  for (auto& w : worlds) WorldRegistry::global().add(std::move(w.type));
  codelets.clear();
  types.clear();
  worlds.clear();
}

}  // namespace mindgraph::detail
