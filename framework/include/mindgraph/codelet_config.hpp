#pragma once
// What a codelet's constructor receives: its ports already resolved to memories (and
// type-checked against its manifest), its parameters checked and defaulted, and the
// services of the Mind (a world, for example). A constructor takes what it needs once;
// nothing is looked up by name afterwards.
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/manifest.hpp"
#include "mindgraph/param_source.hpp"
#include "mindgraph/port.hpp"

namespace mindgraph {

class Mind;
struct Wiring;

class CodeletConfig {
 public:
  struct Bound {
    Memory* memory = nullptr;  // outputs to a container: the writer's own member
    bool previous = false;
  };

  CodeletConfig(Mind& mind, std::string name, const Manifest& manifest)
      : mind_(&mind), name_(std::move(name)), manifest_(&manifest) {}

  const std::string& name() const { return name_; }
  const Manifest& manifest() const { return *manifest_; }
  Mind& mind() const { return *mind_; }

  template <class T>
  Input<T> input(std::string_view port) const {
    return Input<T>(find_checked(port, PortDirection::Input, typeid(T)));
  }
  template <class T>
  Output<T> output(std::string_view port) const {
    return Output<T>(find_checked(port, PortDirection::Output, typeid(T)));
  }
  /// Ports of type "any": the raw memory (nullptr when an optional port is unbound).
  Memory* memory(std::string_view port) const { return find_checked(port, {}, {}); }
  bool bound(std::string_view port) const { return ports_.count(std::string(port)) != 0; }
  bool previous(std::string_view port) const;

  /// Typed parameter; ints are accepted where doubles are declared. A parameter the
  /// architecture feeds from a memory has no constant: reading it here is a logic_error
  /// (a modulable parameter is read with param_source()).
  template <class T>
  T param(std::string_view name) const;
  /// A number parameter as a per-cycle source: its constant, or the memory it is bound to
  /// (only parameters the manifest marks modulable can be bound).
  ParamSource param_source(std::string_view name) const;
  /// The memory feeding a parameter (nullptr: a constant).
  const Memory* param_memory(std::string_view name) const;
  /// Whether the parameter has a value: always for those with a default or required, for
  /// an optional one (ParamSpec::optional) only when the architecture gives it.
  bool has(std::string_view name) const { return params_.count(name) != 0; }
  /// Where the architecture gives the parameter (its value's file, line and column), else
  /// where it declares the codelet.
  const SourceLocation& param_location(std::string_view name) const;
  /// Rejects the parameter's value: throws InputError at param_location(name), naming the
  /// codelet, for a value that is valid alone but not with the rest (another source).
  [[noreturn]] void reject_param(std::string_view name, const std::string& message,
                                 const std::string& expected = {}) const;

  template <class S>
  S& service() const;

  /// What a codelet does with the values 0 .. count-1 of the int memory bound to `port`:
  /// it executes them (a motor: any other value fails at run time) or chooses among them
  /// (a learner whose weights have `count` rows, from which the action selection picks).
  /// The Mind checks, as it adds codelets, that no codelet chooses among more values of a
  /// memory than another executes: an error when the file is loaded, naming both, instead
  /// of a failure in the middle of a run. `what`, for the message: "learns 6 actions
  /// (params.actions)".
  enum class ValueRole { Executes, Chooses };
  void declare_value_count(std::string_view port, std::int64_t count, ValueRole role,
                           std::string what) const;
  /// The same for the bound input `port` (nothing when an optional port is unbound): for a
  /// port declared in ports() (port_decl.hpp), whose name is written there only.
  void declare_value_count(const Input<std::int64_t>& port, std::int64_t count, ValueRole role,
                           std::string what) const {
    if (port.bound()) value_counts_.push_back({&port.memory(), count, role, std::move(what)});
  }

  // Filled by the Mind.
  std::map<std::string, Bound, std::less<>> ports_;
  std::map<std::string, ParamValue, std::less<>> params_;
  // Filled by declare_value_count() (from the constructor, which gets a const config),
  // read by the Mind.
  struct ValueCount {
    const Memory* memory;
    std::int64_t count;
    ValueRole role;
    std::string what;
  };
  mutable std::vector<ValueCount> value_counts_;
  std::map<std::string, const MemoryOf<double>*, std::less<>> param_memories_;
  const Wiring* wiring_ = nullptr;

 private:
  Memory* find_checked(std::string_view port, std::optional<PortDirection> direction,
                       std::optional<std::type_index> type) const;
  [[noreturn]] void param_error(std::string_view name, const char* wanted) const;
  [[noreturn]] void param_range_error(std::string_view name, std::int64_t value) const;
  Mind* mind_;
  std::string name_;
  const Manifest* manifest_;
};

template <class T>
T CodeletConfig::param(std::string_view name) const {
  auto it = params_.find(name);
  if (it == params_.end()) param_error(name, "a value");
  if constexpr (std::is_same_v<T, int>) {
    // An int64 parameter the manifest does not bound may not fit: refuse, never wrap.
    if (auto* i = std::get_if<std::int64_t>(&it->second))
      if (*i < std::numeric_limits<int>::min() || *i > std::numeric_limits<int>::max())
        param_range_error(name, *i);
  }
  if (auto v = param_as<T>(it->second)) return *v;
  param_error(name, std::is_same_v<T, int> ? "an int" : "another type");
}

}  // namespace mindgraph
