#pragma once
// Registrations held back until they can be checked as a whole: what a plugin's
// MINDGRAPH_PLUGIN function registers (through mindgraph::Registry), and what static
// initialisers register while a plugin's library is being opened. The plugin loader checks
// every name against the registries (conflicts() — an InputError then, not an exception
// thrown from a static initialiser, which no caller of dlopen can catch) and adds all of
// them (commit()) or none.
#include <memory>
#include <string>
#include <vector>

#include "mindgraph/registry.hpp"
#include "mindgraph/value_type.hpp"
#include "mindgraph/world_registry.hpp"

namespace mindgraph::detail {

struct RegistrationStage {
  // `caller`: the code that registered (a return address), to tell a plugin's own static
  // initialisers from those of the libraries it pulls in. Null for Registry calls.
  struct CodeletEntry {
    CodeletType type;
    const void* caller = nullptr;
  };
  struct TypeEntry {
    std::unique_ptr<TypeInfo> info;  // a unique_ptr: a static registration holds a reference
    const void* caller = nullptr;
  };
  struct WorldEntry {
    WorldType type;
    const void* caller = nullptr;
  };
  std::vector<CodeletEntry> codelets;
  std::vector<TypeEntry> types;
  std::vector<WorldEntry> worlds;

  bool empty() const { return codelets.empty() && types.empty() && worlds.empty(); }
  /// "codelet type 'x'" ... for messages.
  std::vector<std::string> names() const;
  /// One text per entry whose name (or C++ type) is registered already, or twice here:
  /// "codelet type 'test.source' (registered by builtin)".
  std::vector<std::string> conflicts() const;
  /// Adds every entry to its registry, codelet types with `origin`. Call after conflicts()
  /// came back empty; empties the stage.
  void commit(const std::string& origin);
  /// Moves the entries whose caller satisfies `pred` into a new stage.
  template <class Pred>
  RegistrationStage take_if(Pred pred) {
    RegistrationStage out;
    move_if(codelets, out.codelets, pred);
    move_if(types, out.types, pred);
    move_if(worlds, out.worlds, pred);
    return out;
  }

 private:
  template <class V, class Pred>
  static void move_if(V& from, V& to, Pred pred) {
    V keep;
    for (auto& e : from) (pred(e.caller) ? to : keep).push_back(std::move(e));
    from = std::move(keep);
  }
};

/// While non-null (a plugin's library is being opened, under the plugin loader's lock),
/// CodeletRegistry::add, TypeRegistry::add_info and WorldRegistry::add put what static
/// initialisers register here instead of registering it.
RegistrationStage* static_stage();
void set_static_stage(RegistrationStage* stage);

/// Suspends the static stage for its lifetime (the built-in memory types are registered
/// the first time the type registry is used, which may be during a plugin's dlopen).
class StageSuspension {
 public:
  StageSuspension() : saved_(static_stage()) { set_static_stage(nullptr); }
  ~StageSuspension() { set_static_stage(saved_); }
  StageSuspension(const StageSuspension&) = delete;
  StageSuspension& operator=(const StageSuspension&) = delete;

 private:
  RegistrationStage* saved_;
};

}  // namespace mindgraph::detail
