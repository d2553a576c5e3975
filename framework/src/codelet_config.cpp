#include "mindgraph/codelet_config.hpp"

#include "mindgraph/mind.hpp"
#include "mindgraph/wiring.hpp"

namespace mindgraph {

bool CodeletConfig::previous(std::string_view port) const {
  auto it = ports_.find(port);
  return it != ports_.end() && it->second.previous;
}

Memory* CodeletConfig::find_checked(std::string_view port, std::optional<PortDirection> direction,
                                    std::optional<std::type_index> type) const {
  const PortSpec* spec = manifest_->port(port);
  if (spec == nullptr)
    throw std::logic_error("codelet '" + name_ + "' (type " + manifest_->type_name() +
                           ") asks for port '" + std::string(port) +
                           "', which its manifest does not declare");
  if (direction && spec->direction != *direction)
    throw std::logic_error("codelet '" + name_ + "': port '" + spec->name +
                           "' used with the wrong direction");
  if (type && spec->type != *type && spec->type != std::type_index(typeid(AnyType)))
    throw std::logic_error("codelet '" + name_ + "': port '" + spec->name + "' is declared " +
                           spec->type_name() + " but read as " +
                           TypeRegistry::current().name_of(*type));
  auto it = ports_.find(port);
  if (it == ports_.end()) {
    if (spec->required)
      throw std::logic_error("codelet '" + name_ + "': required port '" + spec->name +
                             "' is not bound");
    return nullptr;
  }
  if (type && it->second.memory->type().index != *type)
    throw TypeMismatch("codelet '" + name_ + "': port '" + spec->name + "' reads as " +
                       TypeRegistry::current().name_of(*type) + " but memory '" +
                       it->second.memory->name() + "' holds " + it->second.memory->type().name);
  return it->second.memory;
}

void CodeletConfig::declare_value_count(std::string_view port, std::int64_t count, ValueRole role,
                                        std::string what) const {
  if (const Memory* m = find_checked(port, {}, std::type_index(typeid(std::int64_t))))
    value_counts_.push_back({m, count, role, std::move(what)});
}

const Memory* CodeletConfig::param_memory(std::string_view name) const {
  auto it = param_memories_.find(name);
  return it == param_memories_.end() ? nullptr : it->second;
}

ParamSource CodeletConfig::param_source(std::string_view name) const {
  const ParamSpec* spec = manifest_->param(name);
  if (spec == nullptr || spec->type != ParamType::Double)
    throw std::logic_error("codelet '" + name_ + "' (type " + manifest_->type_name() +
                           ") asks for number parameter '" + std::string(name) +
                           "', which its manifest does not declare");
  if (auto it = param_memories_.find(name); it != param_memories_.end())
    return ParamSource(*it->second, spec->min, spec->max, &spec->name);
  return ParamSource(param<double>(name));
}

const SourceLocation& CodeletConfig::param_location(std::string_view name) const {
  static const SourceLocation nowhere;
  if (wiring_ == nullptr) return nowhere;
  if (auto it = wiring_->param_where.find(std::string(name)); it != wiring_->param_where.end())
    return it->second;
  return wiring_->where;
}

void CodeletConfig::reject_param(std::string_view name, const std::string& message,
                                 const std::string& expected) const {
  throw InputError(Diagnostic{param_location(name),
                              "codelet '" + name_ + "' (type " + manifest_->type_name() +
                                  "): parameter '" + std::string(name) + "': " + message,
                              expected,
                              {}});
}

void CodeletConfig::param_error(std::string_view name, const char* wanted) const {
  if (param_memories_.count(name))
    throw std::logic_error("codelet '" + name_ + "': parameter '" + std::string(name) +
                           "' is fed by memory '" + param_memories_.find(name)->second->name() +
                           "' and has no constant: the codelet must read it with "
                           "param_source()");
  throw std::logic_error("codelet '" + name_ + "': parameter '" + std::string(name) +
                         "' is missing or not " + wanted);
}

void CodeletConfig::param_range_error(std::string_view name, std::int64_t value) const {
  throw std::out_of_range("parameter '" + std::string(name) + "' is " + std::to_string(value) +
                          ", beyond what this codelet takes (an int in [" +
                          std::to_string(std::numeric_limits<int>::min()) + ", " +
                          std::to_string(std::numeric_limits<int>::max()) + "])");
}

}  // namespace mindgraph
