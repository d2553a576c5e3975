#pragma once
// The table of codelet types, one of the tables of a program's Registry
// (program_registry.hpp). A codelet class is registered by the library that defines it, in
// its register_builtins(Registry&) function, or by a plugin in its MINDGRAPH_PLUGIN
// function:
//
//   registry.add_codelet<SurvivalDrive>();
//
// where SurvivalDrive has `static Manifest manifest();` and a constructor taking
// `const CodeletConfig&` (its ports declared once, in `static constexpr auto ports()`:
// port_decl.hpp).
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mindgraph/codelet.hpp"
#include "mindgraph/codelet_config.hpp"
#include "mindgraph/manifest.hpp"
#include "mindgraph/port_decl.hpp"

namespace mindgraph {

struct CodeletType {
  Manifest manifest;
  std::function<std::unique_ptr<Codelet>(const CodeletConfig&)> make;
  std::string origin;  // "builtin" or the plugin's path
};

class CodeletRegistry {
 public:
  CodeletRegistry() = default;
  /// The table of the registry in use (Registry::current()).
  static CodeletRegistry& current();

  /// Throws std::logic_error on a duplicate type name (naming both origins).
  void add(CodeletType type);
  const CodeletType* find(std::string_view type_name) const;
  std::vector<std::string> names() const;
  std::vector<const CodeletType*> all() const;

  /// Removes and returns every type (Registry::merge moves a plugin's types with it).
  std::vector<std::unique_ptr<CodeletType>> take_all();

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<CodeletType>, std::less<>> types_;
};

/// The registry entry of codelet class C (its manifest and a factory).
template <class C>
CodeletType codelet_type_of() {
  return CodeletType{C::manifest(),
                     [](const CodeletConfig& config) -> std::unique_ptr<Codelet> {
                       auto codelet = std::make_unique<C>(config);
                       CodeletHooks<C>::apply(*codelet);
                       return codelet;
                     },
                     {}};
}

}  // namespace mindgraph
