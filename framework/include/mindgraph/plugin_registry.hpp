#pragma once
// What a plugin's MINDGRAPH_PLUGIN function (plugin.hpp) registers into. Nothing added here
// is visible before the function returns: the loader then checks every name against the
// registries and adds all of them, or none when one exists already.
//
// A program can share one registration function with a plugin build of the same code:
// register_types(fn) registers into the program's registries at once.
#include <functional>
#include <string>
#include <utility>

#include "mindgraph/memory.hpp"
#include "mindgraph/registry.hpp"
#include "mindgraph/world_registry.hpp"

namespace mindgraph {

namespace detail {
struct RegistrationStage;
}

class Registry {
 public:
  /// Codelet class C: `static Manifest manifest();` and a constructor taking
  /// `const CodeletConfig&` (as for MINDGRAPH_REGISTER_CODELET).
  template <class C>
  Registry& add_codelet() {
    return add_codelet_type(codelet_type_of<C>());
  }
  /// Memory type T under a YAML name (as MINDGRAPH_REGISTER_TYPE).
  template <class T>
  Registry& add_memory_type(std::string name) {
    return add_memory_type_info(type_info_of<T>(std::move(name)));
  }
  Registry& add_codelet_type(CodeletType type);
  /// A memory type with YAML conversions (TypeInfo::from_yaml, to_yaml).
  Registry& add_memory_type_info(TypeInfo info);
  Registry& add_world_type(WorldType type);

  /// For the loader (and register_types): registrations go to `stage`.
  explicit Registry(detail::RegistrationStage& stage) : stage_(&stage) {}

 private:
  detail::RegistrationStage* stage_;
};

/// Runs `registration` and adds what it registered to the program's registries, types
/// of codelets with `origin`: all of them, or, when a name exists already, none (throws
/// InputError naming `origin` and the types).
void register_types(const std::function<void(Registry&)>& registration,
                    const std::string& origin = "builtin");

}  // namespace mindgraph
