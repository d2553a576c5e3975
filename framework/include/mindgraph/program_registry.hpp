#pragma once
// The registry a program owns: every type an architecture file can name (codelet types,
// memory types, world types, the top-level sections of the layers above) and the tables of
// those layers (the experiment library's protocols, as an extension). Nothing registers
// itself: each library exposes `register_builtins(Registry&)`, the program calls the ones
// it links and installs the registry for the code that loads architectures:
//
//   mindgraph::Registry registry;
//   mindgraph::register_builtins(registry);             // bool, int, double, ..., external
//   mindgraph::codelets::register_builtins(registry);   // the built-in codelets
//   mindgraph::RegistryScope in_use(registry);          // what the loader consults
//
// A plugin's MINDGRAPH_PLUGIN(registry) function gets a Registry of its own to fill; the
// loader then adds all of it to the registry in use, or none when a name exists already
// (plugin.hpp). A test can make a registry of its own and install it for its duration.
//
// Lookups are made while architectures load and minds are built, never per cycle: a mind
// keeps the TypeInfo and factories it was built from, so the registry must outlive the
// minds built while it was in use.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/registry.hpp"
#include "mindgraph/value_type.hpp"
#include "mindgraph/world_registry.hpp"

namespace mindgraph {

/// A table that a layer above the framework keeps in the registry (the experiment
/// library's protocols): merged with a plugin's registrations like the framework's own.
class RegistryExtension {
 public:
  virtual ~RegistryExtension() = default;
  /// "protocol 'x'" for each entry, for messages.
  virtual std::vector<std::string> entry_names() const = 0;
  /// One text per entry of `incoming` (the same extension type) whose name exists here, or
  /// twice in `incoming`.
  virtual std::vector<std::string> conflicts(const RegistryExtension& incoming) const = 0;
  /// Moves every entry of `incoming` here (after conflicts() came back empty).
  virtual void merge(RegistryExtension& incoming) = 0;
};

namespace detail {
struct PluginBook;  // the plugins loaded into a registry (plugin.cpp)
}

class Registry {
 public:
  Registry();
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  CodeletRegistry& codelets() { return codelets_; }
  const CodeletRegistry& codelets() const { return codelets_; }
  TypeRegistry& memory_types() { return memory_types_; }
  const TypeRegistry& memory_types() const { return memory_types_; }
  WorldRegistry& worlds() { return worlds_; }
  const WorldRegistry& worlds() const { return worlds_; }
  SectionRegistry& sections() { return sections_; }
  const SectionRegistry& sections() const { return sections_; }

  /// The extension table of type E (default-constructible, derived from
  /// RegistryExtension), made empty on first use.
  template <class E>
  E& extension() {
    std::lock_guard lock(mutex_);
    auto& slot = extensions_[std::type_index(typeid(E))];
    if (!slot) slot = std::make_unique<E>();
    return static_cast<E&>(*slot);
  }
  /// The extension table of type E, or nullptr when nothing made it.
  template <class E>
  const E* find_extension() const {
    std::lock_guard lock(mutex_);
    auto it = extensions_.find(std::type_index(typeid(E)));
    return it == extensions_.end() ? nullptr : static_cast<const E*>(it->second.get());
  }

  // --- registering (what register_builtins functions and plugins call) ------------------
  /// Codelet class C: `static Manifest manifest();` and a constructor taking
  /// `const CodeletConfig&` (its ports declared once: port_decl.hpp). Duplicate names
  /// throw std::logic_error (naming both origins).
  template <class C>
  Registry& add_codelet() {
    return add_codelet_type(codelet_type_of<C>());
  }
  /// Memory type T under a YAML name (trivially copyable types get a checkpoint codec).
  template <class T>
  Registry& add_memory_type(std::string name) {
    return add_memory_type_info(type_info_of<T>(std::move(name)));
  }
  Registry& add_codelet_type(CodeletType type);
  /// A memory type with YAML conversions and a codec (TypeInfo's optional members).
  Registry& add_memory_type_info(TypeInfo info);
  Registry& add_world_type(WorldType type);
  Registry& add_section(ArchitectureSection section);

  /// "codelet type 'x'", "memory type 'y'", ... for everything registered here.
  std::vector<std::string> names() const;
  bool empty() const { return names().empty(); }
  /// Adds everything registered in `incoming` (a plugin's registrations) with `origin` as
  /// the codelet types' origin: all of it, or, when a name exists already (or twice in
  /// `incoming`), none; then throws InputError naming `who` (default: `origin`) and the
  /// names.
  void merge(Registry& incoming, const std::string& origin, const std::string& who = {});

  /// The registry in use (installed by a RegistryScope). Throws std::logic_error when no
  /// registry is installed: the program must make one (see above).
  static Registry& current();
  /// The registry in use, or nullptr.
  static Registry* current_or_null();

  detail::PluginBook& plugin_book() { return *plugins_; }

 private:
  CodeletRegistry codelets_;
  TypeRegistry memory_types_;
  WorldRegistry worlds_;
  SectionRegistry sections_;
  mutable std::mutex mutex_;
  std::map<std::type_index, std::unique_ptr<RegistryExtension>> extensions_;
  std::unique_ptr<detail::PluginBook> plugins_;
};

/// Installs `registry` as the registry in use for its lifetime (process-wide: the threads
/// of a sweep or of the live server see it too) and restores the previous one after.
class RegistryScope {
 public:
  explicit RegistryScope(Registry& registry);
  ~RegistryScope();
  RegistryScope(const RegistryScope&) = delete;
  RegistryScope& operator=(const RegistryScope&) = delete;

 private:
  Registry* previous_;
};

/// The framework's built-ins: the memory types bool, int, double, string, vector and
/// matrix, and the world type `external` (a world the program provides).
void register_builtins(Registry& registry);

}  // namespace mindgraph
