#include "mindgraph/manifest.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "mindgraph/diagnostics.hpp"

namespace mindgraph {

std::string_view param_type_name(ParamType t) {
  switch (t) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Double:
      return "number";
    case ParamType::String:
      return "string";
    case ParamType::DoubleList:
      return "list of numbers";
    case ParamType::IntList:
      return "list of ints";
    case ParamType::StringList:
      return "list of strings";
  }
  return "?";
}

std::string param_value_str(const ParamValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string>)
          return "'" + x + "'";
        else if constexpr (std::is_same_v<T, std::vector<std::string>>)
          return fmt::format("[{}]", fmt::join(x, ", "));
        else
          return fmt::format("{}", x);
      },
      v);
}

namespace {
bool bad_number(double d, const ParamSpec& spec, std::string& why) {
  if (!std::isfinite(d)) {
    why = fmt::format("expected a finite {}, found {}", spec.expectation(), d);
    return true;
  }
  if (d < spec.min || d > spec.max) {
    why = fmt::format("expected {} {}, found {}", spec.type == ParamType::Int ? "an" : "a",
                      spec.expectation(), d);
    return true;
  }
  return false;
}
}  // namespace

std::string ParamSpec::expectation() const {
  std::string out(param_type_name(type));
  if (!choices.empty()) return fmt::format("one of {}", fmt::join(choices, "|"));
  if (std::isfinite(min) && std::isfinite(max))
    out += fmt::format(" in [{}, {}]", min, max);
  else if (std::isfinite(min))
    out += fmt::format(" >= {}", min);
  else if (std::isfinite(max))
    out += fmt::format(" <= {}", max);
  return out;
}

std::string ParamSpec::check(ParamValue& value) const {
  std::string why;
  const auto found = [&] { return param_value_str(value); };
  switch (type) {
    case ParamType::Bool:
      if (!std::holds_alternative<bool>(value)) return "expected a bool, found " + found();
      return {};
    case ParamType::Int: {
      // A whole double (2.0, 1e3) becomes an int only when int64 holds it: the cast of one
      // out of range (1e30) is undefined behaviour, which showed another number.
      if (auto* d = std::get_if<double>(&value); d && std::isfinite(*d) && std::floor(*d) == *d &&
                                                 *d >= -9223372036854775808.0 &&
                                                 *d < 9223372036854775808.0)
        value = static_cast<std::int64_t>(*d);
      auto* i = std::get_if<std::int64_t>(&value);
      if (!i) return "expected an " + expectation() + ", found " + found();
      if (bad_number(static_cast<double>(*i), *this, why)) return why;
      return {};
    }
    case ParamType::Double: {
      if (auto* i = std::get_if<std::int64_t>(&value)) value = static_cast<double>(*i);
      auto* d = std::get_if<double>(&value);
      if (!d) return "expected a " + expectation() + ", found " + found();
      if (bad_number(*d, *this, why)) return why;
      return {};
    }
    case ParamType::String: {
      auto* s = std::get_if<std::string>(&value);
      if (!s) return "expected a " + expectation() + ", found " + found();
      if (!choices.empty() && std::find(choices.begin(), choices.end(), *s) == choices.end()) {
        const std::string hint = did_you_mean(*s, choices);  // "did you mean 'x'?" or ""
        return "expected " + expectation() + ", found '" + *s + "'" +
               (hint.empty() ? std::string() : "; " + hint);
      }
      return {};
    }
    case ParamType::DoubleList: {
      if (auto* is = std::get_if<std::vector<std::int64_t>>(&value))
        value = std::vector<double>(is->begin(), is->end());
      auto* ds = std::get_if<std::vector<double>>(&value);
      if (!ds) return "expected a " + expectation() + ", found " + found();
      for (double d : *ds)
        if (bad_number(d, *this, why)) return why;
      return {};
    }
    case ParamType::IntList:
      if (!std::holds_alternative<std::vector<std::int64_t>>(value))
        return "expected a " + expectation() + ", found " + found();
      return {};
    case ParamType::StringList:
      if (!std::holds_alternative<std::vector<std::string>>(value))
        return "expected a " + expectation() + ", found " + found();
      return {};
  }
  return {};
}

Manifest::Manifest(std::string type_name, std::string doc, std::string role)
    : type_name_(std::move(type_name)), doc_(std::move(doc)), role_(std::move(role)) {}

const PortSpec* Manifest::port(std::string_view name) const {
  for (const auto& p : ports_)
    if (p.name == name) return &p;
  return nullptr;
}

const ParamSpec* Manifest::param(std::string_view name) const {
  for (const auto& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> Manifest::port_names(PortDirection d) const {
  std::vector<std::string> out;
  for (const auto& p : ports_)
    if (p.direction == d) out.push_back(p.name);
  return out;
}

std::vector<std::string> Manifest::param_names() const {
  std::vector<std::string> out;
  for (const auto& p : params_) out.push_back(p.name);
  return out;
}

const ServiceSpec* Manifest::service(std::type_index type) const {
  for (const auto& s : services_)
    if (s.type == type) return &s;
  return nullptr;
}

Manifest& Manifest::add_service(ServiceSpec spec) {
  if (service(spec.type))
    throw std::logic_error(type_name_ + ": service '" + spec.name + "' twice");
  services_.push_back(std::move(spec));
  return *this;
}

Manifest& Manifest::add_port(PortSpec spec) {
  if (port(spec.name)) throw std::logic_error(type_name_ + ": port '" + spec.name + "' twice");
  ports_.push_back(std::move(spec));
  return *this;
}

Manifest& Manifest::add_param(ParamSpec spec) {
  if (param(spec.name))
    throw std::logic_error(type_name_ + ": parameter '" + spec.name + "' twice");
  if (spec.default_value) {
    const std::string why = spec.check(*spec.default_value);
    if (!why.empty())
      throw std::logic_error(type_name_ + ": default of '" + spec.name + "': " + why);
  }
  params_.push_back(std::move(spec));
  return *this;
}

Manifest& Manifest::modulable() {
  if (params_.empty()) throw std::logic_error(type_name_ + ": modulable() before any parameter");
  ParamSpec& last = params_.back();
  // A memory holds one double: a flag, a choice or a list cannot be fed by one.
  if (last.type != ParamType::Double)
    throw std::logic_error(type_name_ + ": parameter '" + last.name + "' is a " +
                           std::string(param_type_name(last.type)) +
                           "; only number parameters can be modulable");
  last.modulable = true;
  return *this;
}

std::vector<std::string> Manifest::modulable_param_names() const {
  std::vector<std::string> out;
  for (const auto& p : params_)
    if (p.modulable) out.push_back(p.name);
  return out;
}

namespace {
template <class T>
std::optional<ParamValue> opt(const std::optional<T>& v) {
  if (!v) return std::nullopt;
  return ParamValue(*v);
}
}  // namespace

Manifest& Manifest::param_bool(std::string name, std::optional<bool> def, std::string doc) {
  return add_param(
      {std::move(name), ParamType::Bool, opt(def), -INFINITY, INFINITY, {}, std::move(doc)});
}
Manifest& Manifest::param_int(std::string name, std::optional<std::int64_t> def, std::string doc,
                              double min, double max) {
  return add_param({std::move(name), ParamType::Int, opt(def), min, max, {}, std::move(doc)});
}
Manifest& Manifest::param_double(std::string name, std::optional<double> def, std::string doc,
                                 double min, double max) {
  return add_param({std::move(name), ParamType::Double, opt(def), min, max, {}, std::move(doc)});
}
Manifest& Manifest::param_double_optional(std::string name, std::string doc, double min,
                                          double max) {
  ParamSpec spec{std::move(name), ParamType::Double, std::nullopt, min, max, {}, std::move(doc)};
  spec.optional = true;
  return add_param(std::move(spec));
}
Manifest& Manifest::param_string(std::string name, std::optional<std::string> def,
                                 std::string doc) {
  return add_param(
      {std::move(name), ParamType::String, opt(def), -INFINITY, INFINITY, {}, std::move(doc)});
}
Manifest& Manifest::param_choice(std::string name, std::string def,
                                 std::vector<std::string> choices, std::string doc) {
  return add_param({std::move(name), ParamType::String, ParamValue(std::move(def)), -INFINITY,
                    INFINITY, std::move(choices), std::move(doc)});
}
Manifest& Manifest::param_doubles(std::string name, std::optional<std::vector<double>> def,
                                  std::string doc, double min, double max) {
  return add_param(
      {std::move(name), ParamType::DoubleList, opt(def), min, max, {}, std::move(doc)});
}
Manifest& Manifest::param_ints(std::string name, std::optional<std::vector<std::int64_t>> def,
                               std::string doc) {
  return add_param(
      {std::move(name), ParamType::IntList, opt(def), -INFINITY, INFINITY, {}, std::move(doc)});
}
Manifest& Manifest::param_strings(std::string name, std::optional<std::vector<std::string>> def,
                                  std::string doc) {
  return add_param(
      {std::move(name), ParamType::StringList, opt(def), -INFINITY, INFINITY, {}, std::move(doc)});
}

}  // namespace mindgraph
