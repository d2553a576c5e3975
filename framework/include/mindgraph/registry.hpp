#pragma once
// The registry of codelet types. In the program and its libraries, registering a type is
// one line next to its class:
//
//   MINDGRAPH_REGISTER_CODELET(SurvivalDrive);
//
// where SurvivalDrive has `static Manifest manifest();` and a constructor taking
// `const CodeletConfig&` (its ports declared once, in `static constexpr auto ports()`:
// port_decl.hpp). Plugins do not use static registration: they register their
// types in their MINDGRAPH_PLUGIN function (plugin.hpp), which the loader calls.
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
  static CodeletRegistry& global();

  /// Throws std::logic_error on a duplicate type name (naming both origins). While a
  /// plugin's library is being opened, the type is held back for the plugin loader instead
  /// (plugin.cpp: a plugin may not register from static initialisers).
  void add(CodeletType type);
  const CodeletType* find(std::string_view type_name) const;
  std::vector<std::string> names() const;
  std::vector<const CodeletType*> all() const;

  /// Origin recorded for types added from now on (set while a plugin loads).
  void set_origin(std::string origin);

 private:
  CodeletRegistry() = default;
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<CodeletType>, std::less<>> types_;
  std::string origin_ = "builtin";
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

template <class C>
struct CodeletRegistrar {
  CodeletRegistrar() { CodeletRegistry::global().add(codelet_type_of<C>()); }
};

}  // namespace mindgraph

#define MINDGRAPH_REGISTER_CODELET(Class)                                        \
  static const ::mindgraph::CodeletRegistrar<Class> MINDGRAPH_CONCAT(           \
      mindgraph_codelet_registrar_, __LINE__) {}
