#pragma once
// What a codelet type publishes about itself: its ports and parameters. The loader checks
// architecture files against manifests; `mindgraph codelets` prints them; the docs'
// codelet catalogue is generated from them.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <typeindex>
#include <variant>
#include <vector>

#include "mindgraph/value_type.hpp"

namespace mindgraph {

enum class PortDirection { Input, Output };

struct PortSpec {
  std::string name;
  PortDirection direction;
  std::type_index type;  // typeid(AnyType) accepts any memory type
  bool required = true;
  std::string doc;
  /// Registered name of the type ("double", "vector", ..., or "any").
  std::string type_name() const { return TypeRegistry::current().name_of(type); }
};

enum class ParamType { Bool, Int, Double, String, DoubleList, IntList, StringList };
std::string_view param_type_name(ParamType t);

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                                std::vector<std::int64_t>, std::vector<std::string>>;

/// "true", "3", "0.5", "\"text\"", "[1, 2]" — for messages and docs.
std::string param_value_str(const ParamValue& v);

struct ParamSpec {
  std::string name;
  ParamType type;
  std::optional<ParamValue> default_value;                // none: required, unless `optional`
  double min = -std::numeric_limits<double>::infinity();  // inclusive, numbers and lists
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // non-empty: a String must be one of these
  std::string doc;
  /// Can be fed by a memory instead of a constant (`alpha: {memory: learning_rate}`): the
  /// codelet reads it each cycle through a ParamSource (param_source.hpp). Numbers only.
  bool modulable = false;
  /// No default and not required: the codelet sees whether it was given
  /// (CodeletConfig::has) — for a value that checks another source instead of setting it.
  bool optional = false;

  /// Converts (int -> double, int list -> double list) and checks type, NaN/inf, range and
  /// choices. Returns an error text ("expected a number in [0, 1], found 3") or empty.
  std::string check(ParamValue& value) const;
  /// "number in [0, 1]", "one of signed|absolute", ... for messages and docs.
  std::string expectation() const;
};

/// Converts a checked parameter value to T (ints are accepted where doubles are declared);
/// nullopt when it holds another type. CodeletConfig::param and CodeletNode::param use it.
template <class T>
std::optional<T> param_as(const ParamValue& v) {
  if constexpr (std::is_same_v<T, double>) {
    if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  }
  if constexpr (std::is_same_v<T, int>) {
    if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<int>(*i);
    return std::nullopt;
  } else {
    if (auto* x = std::get_if<T>(&v)) return *x;
    return std::nullopt;
  }
}

/// A service a codelet needs from its Mind (a world), named in words ("grid world"): the
/// Mind checks it when the codelet is added, so a missing one is reported by that name.
struct ServiceSpec {
  std::type_index type;
  std::string name;
};

class Manifest {
 public:
  Manifest(std::string type_name, std::string doc, std::string role = {});

  const std::string& type_name() const { return type_name_; }
  const std::string& doc() const { return doc_; }
  const std::string& role() const { return role_; }
  const std::vector<PortSpec>& ports() const { return ports_; }
  const std::vector<ParamSpec>& params() const { return params_; }
  const std::vector<ServiceSpec>& services() const { return services_; }
  /// The declared service of that C++ type, nullptr when the manifest does not declare it.
  const ServiceSpec* service(std::type_index type) const;
  const PortSpec* port(std::string_view name) const;
  const ParamSpec* param(std::string_view name) const;
  std::vector<std::string> port_names(PortDirection d) const;
  std::vector<std::string> param_names() const;

  template <class T>
  Manifest& input(std::string name, std::string doc, bool required = true) {
    return add_port({std::move(name), PortDirection::Input, typeid(T), required, std::move(doc)});
  }
  template <class T>
  Manifest& output(std::string name, std::string doc, bool required = true) {
    return add_port({std::move(name), PortDirection::Output, typeid(T), required, std::move(doc)});
  }
  Manifest& param_bool(std::string name, std::optional<bool> def, std::string doc);
  Manifest& param_int(std::string name, std::optional<std::int64_t> def, std::string doc,
                      double min = -std::numeric_limits<double>::infinity(),
                      double max = std::numeric_limits<double>::infinity());
  Manifest& param_double(std::string name, std::optional<double> def, std::string doc,
                         double min = -std::numeric_limits<double>::infinity(),
                         double max = std::numeric_limits<double>::infinity());
  Manifest& param_string(std::string name, std::optional<std::string> def, std::string doc);
  Manifest& param_choice(std::string name, std::string def, std::vector<std::string> choices,
                         std::string doc);
  Manifest& param_doubles(std::string name, std::optional<std::vector<double>> def, std::string doc,
                          double min = -std::numeric_limits<double>::infinity(),
                          double max = std::numeric_limits<double>::infinity());
  Manifest& param_ints(std::string name, std::optional<std::vector<std::int64_t>> def,
                       std::string doc);
  Manifest& param_strings(std::string name, std::optional<std::vector<std::string>> def,
                          std::string doc);
  /// Marks the parameter declared last as modulable (ParamSpec::modulable): an architecture
  /// may bind it to a double memory. Only number parameters; the codelet must read it with
  /// CodeletConfig::param_source(). Throws std::logic_error otherwise.
  Manifest& modulable();
  /// Names of the modulable parameters, in declaration order.
  std::vector<std::string> modulable_param_names() const;
  /// A number that may be left out (no default; ParamSpec::optional).
  Manifest& param_double_optional(std::string name, std::string doc,
                                  double min = -std::numeric_limits<double>::infinity(),
                                  double max = std::numeric_limits<double>::infinity());
  /// The codelet needs the service S (c.service<S>() in its constructor), `name` saying
  /// what it is in words: "grid world".
  template <class S>
  Manifest& needs(std::string name) {
    return add_service({typeid(S), std::move(name)});
  }
  /// Marks the type as not safe in the threaded modes (run: {mind: threaded}, Mind::start()):
  /// it reaches state that no memory lock guards (a world object shared with other
  /// codelets, a global). `why` says what, for the load error. By default a codelet is
  /// thread-safe: in the threaded modes each run holds the locks of every memory it uses,
  /// so a codelet that reaches shared state only through its ports (and its own members)
  /// is safe.
  Manifest& not_thread_safe(std::string why) {
    thread_safe_ = false;
    thread_unsafe_why_ = std::move(why);
    return *this;
  }
  bool thread_safe() const { return thread_safe_; }
  const std::string& thread_unsafe_why() const { return thread_unsafe_why_; }
  /// The ports a codelet declares once, in its `static constexpr auto ports()`
  /// (port_decl.hpp): one PortSpec per declaration, in their order.
  template <class Declared>
  requires requires(const Declared& d, Manifest& m) { d.add_to(m); }
  Manifest& ports(const Declared& declared) {
    declared.add_to(*this);
    return *this;
  }
  Manifest& add_port(PortSpec spec);
  Manifest& add_param(ParamSpec spec);
  Manifest& add_service(ServiceSpec spec);

 private:
  std::string type_name_;
  std::string doc_;
  std::string role_;
  std::vector<PortSpec> ports_;
  std::vector<ParamSpec> params_;
  std::vector<ServiceSpec> services_;
  bool thread_safe_ = true;
  std::string thread_unsafe_why_;
};

}  // namespace mindgraph
