#include "mindgraph/value_type.hpp"

#include <cxxabi.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <stdexcept>

#include "builtin_types.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph {
namespace {

// YAML conversions for the built-in types: initial values in architecture files.
template <class T>
void add_scalar(TypeRegistry& registry, const char* name) {
  TypeInfo info = type_info_of<T>(name);
  info.from_yaml = [](Memory& m, const YAML::Node& node) {
    m.mutable_ref<T>() = node.as<T>();
    m.touch();
  };
  info.to_yaml = [](const Memory& m) { return YAML::Node(m.get<T>()); };
  registry.add_info(std::move(info));
}

// A checkpoint holds a vector or a matrix as state_io::put_dense writes it, read back into
// the memory's own storage (resized: a memory's shape is set by the codelets at build).
template <class T>
void add_dense_codec(TypeInfo& info) {
  info.save = [](std::ostream& out, const Memory& m) {
    state_io::put_dense(out, static_cast<const MemoryOf<T>&>(m).value);
  };
  info.load = [](std::istream& in, Memory& m) {
    state_io::get_dense_resized(in, static_cast<MemoryOf<T>&>(m).value);
  };
}

void add_string(TypeRegistry& registry) {
  TypeInfo info = type_info_of<std::string>("string");
  info.from_yaml = [](Memory& m, const YAML::Node& node) {
    m.mutable_ref<std::string>() = node.as<std::string>();
    m.touch();
  };
  info.to_yaml = [](const Memory& m) { return YAML::Node(m.get<std::string>()); };
  info.save = [](std::ostream& out, const Memory& m) {
    state_io::put_string(out, static_cast<const MemoryOf<std::string>&>(m).value);
  };
  info.load = [](std::istream& in, Memory& m) {
    static_cast<MemoryOf<std::string>&>(m).value = state_io::get_string(in);
  };
  registry.add_info(std::move(info));
}

void add_vector(TypeRegistry& registry) {
  TypeInfo info = type_info_of<Vector>("vector");
  add_dense_codec<Vector>(info);
  info.from_yaml = [](Memory& m, const YAML::Node& node) {
    const auto values = node.as<std::vector<double>>();
    m.mutable_ref<Vector>() = Eigen::Map<const Vector>(values.data(), values.size());
    m.touch();
  };
  info.to_yaml = [](const Memory& m) {
    const Vector& v = m.get<Vector>();
    return YAML::Node(std::vector<double>(v.data(), v.data() + v.size()));
  };
  registry.add_info(std::move(info));
}

void add_matrix(TypeRegistry& registry) {
  TypeInfo info = type_info_of<Matrix>("matrix");
  add_dense_codec<Matrix>(info);
  info.from_yaml = [](Memory& m, const YAML::Node& node) {
    const auto rows = node.as<std::vector<std::vector<double>>>();
    Matrix& out = m.mutable_ref<Matrix>();
    const auto cols = rows.empty() ? 0 : static_cast<Eigen::Index>(rows.front().size());
    out.resize(static_cast<Eigen::Index>(rows.size()), cols);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (static_cast<Eigen::Index>(rows[r].size()) != cols)
        throw std::invalid_argument("matrix rows differ in length");
      for (Eigen::Index c = 0; c < cols; ++c) out(static_cast<Eigen::Index>(r), c) = rows[r][c];
    }
    m.touch();
  };
  info.to_yaml = [](const Memory& m) {
    const Matrix& v = m.get<Matrix>();
    YAML::Node rows;
    for (Eigen::Index r = 0; r < v.rows(); ++r) {
      std::vector<double> row(v.cols());
      for (Eigen::Index c = 0; c < v.cols(); ++c) row[c] = v(r, c);
      rows.push_back(row);
    }
    return rows;
  };
  registry.add_info(std::move(info));
}

// "std::vector<int, ...>" rather than "St6vectorIiSaIiEE" in messages about unregistered types.
std::string demangle(const char* mangled) {
  int status = 0;
  char* text = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
  std::string out = status == 0 && text != nullptr ? text : mangled;
  std::free(text);
  return out;
}

}  // namespace

TypeRegistry& TypeRegistry::current() { return Registry::current().memory_types(); }

void detail::register_builtin_memory_types(TypeRegistry& registry) {
  add_scalar<bool>(registry, "bool");
  add_scalar<std::int64_t>(registry, "int");
  add_scalar<double>(registry, "double");
  add_string(registry);
  add_vector(registry);
  add_matrix(registry);
}

const TypeInfo& TypeRegistry::add_info(TypeInfo info) {
  return insert(std::make_unique<TypeInfo>(std::move(info)));
}

const TypeInfo& TypeRegistry::insert(std::unique_ptr<TypeInfo> owned) {
  std::lock_guard lock(mutex_);
  const TypeInfo& info = *owned;
  if (by_name_.count(info.name))
    throw std::logic_error("memory type '" + info.name + "' is registered twice");
  if (by_index_.count(info.index))
    throw std::logic_error("C++ type " + demangle(info.index.name()) +
                           " is registered twice (second name '" + info.name + "')");
  const TypeInfo* raw = owned.get();
  by_index_.emplace(raw->index, raw);
  by_name_.emplace(raw->name, std::move(owned));
  return *raw;
}

const TypeInfo* TypeRegistry::find(std::string_view name) const {
  std::lock_guard lock(mutex_);
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : it->second.get();
}

const TypeInfo* TypeRegistry::find(std::type_index index) const {
  std::lock_guard lock(mutex_);
  auto it = by_index_.find(index);
  return it == by_index_.end() ? nullptr : it->second;
}

const TypeInfo& TypeRegistry::get(std::type_index index) const {
  if (const TypeInfo* info = find(index)) return *info;
  throw std::logic_error(
      "C++ type " + demangle(index.name()) +
      " is not a registered memory type (register it: Registry::add_memory_type<T>(name))");
}

std::string TypeRegistry::name_of(std::type_index index) const {
  if (index == std::type_index(typeid(AnyType))) return "any";
  if (const TypeInfo* info = find(index)) return info->name;
  return demangle(index.name());
}

std::vector<std::unique_ptr<TypeInfo>> TypeRegistry::take_all() {
  std::lock_guard lock(mutex_);
  std::vector<std::unique_ptr<TypeInfo>> out;
  for (auto& [name, info] : by_name_) out.push_back(std::move(info));
  by_name_.clear();
  by_index_.clear();
  return out;
}

std::vector<std::string> TypeRegistry::names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [name, info] : by_name_) out.push_back(name);
  return out;
}

}  // namespace mindgraph
