#pragma once
// The declared types of memory values. Each type has a name used in YAML and in error
// messages ("double", "vector", "grid_state", ...). Built-ins: bool, int (int64), double,
// string, vector (Eigen column vector of doubles), matrix (row-major Eigen matrix of
// doubles), registered by the framework's register_builtins(Registry&). Libraries and plugins
// register their own structs with Registry::add_memory_type<T>(name) (program_registry.hpp).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

namespace YAML {
class Node;
}

namespace mindgraph {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class Memory;
struct Clock;

/// Marker for ports that accept a memory of any type (recorders, loggers).
struct AnyType {};

struct TypeInfo {
  std::string name;
  std::type_index index;
  /// Creates a memory object holding a default-constructed value of this type.
  std::function<std::unique_ptr<Memory>(std::string name, std::uint32_t id, const Clock* clock)>
      make_memory;
  /// Optional: sets a memory's value from YAML (throws YAML::Exception or InputError).
  std::function<void(Memory&, const YAML::Node&)> from_yaml;
  /// Optional: the value as YAML (for run.json, traces).
  std::function<YAML::Node(const Memory&)> to_yaml;
  /// The value's bytes in a checkpoint (docs/robustness.md) and back. Trivially copyable
  /// types get a byte copy (type_info_of); others give their own, or a checkpoint of a mind
  /// holding one is refused with an error naming the memory and its type (never skipped).
  /// `load` reads exactly what `save` wrote and throws std::runtime_error on data that does
  /// not fit.
  std::function<void(std::ostream&, const Memory&)> save;
  std::function<void(std::istream&, Memory&)> load;
  bool checkpointable() const { return save && load; }
};

class TypeRegistry {
 public:
  TypeRegistry() = default;
  /// The table of the registry in use (Registry::current()).
  static TypeRegistry& current();

  template <class T>
  const TypeInfo& add(std::string name);

  const TypeInfo* find(std::string_view name) const;
  const TypeInfo* find(std::type_index index) const;
  template <class T>
  const TypeInfo* find() const {
    return find(std::type_index(typeid(T)));
  }
  /// Throws std::logic_error naming the C++ type when T was never registered.
  const TypeInfo& get(std::type_index index) const;
  template <class T>
  const TypeInfo& get() const {
    return get(std::type_index(typeid(T)));
  }
  /// Name of a registered type, "any" for AnyType, or the C++ name as a fallback.
  std::string name_of(std::type_index index) const;
  std::vector<std::string> names() const;

  /// Low-level: adds a fully built TypeInfo (duplicates of name or C++ type throw
  /// std::logic_error).
  const TypeInfo& add_info(TypeInfo info);
  /// Adds a TypeInfo keeping its address (Registry::merge moves a plugin's types with it).
  const TypeInfo& insert(std::unique_ptr<TypeInfo> info);
  /// Removes and returns every type.
  std::vector<std::unique_ptr<TypeInfo>> take_all();

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<TypeInfo>, std::less<>> by_name_;
  std::map<std::type_index, const TypeInfo*> by_index_;
};

}  // namespace mindgraph
