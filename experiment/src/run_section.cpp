// The `run:` section of an architecture, checked against the manifest of the protocol it
// names. Registered as an architecture section, so that `validate` runs this same code in
// its one pass; the Experiment runs it again on the mind it builds, so that everything
// `run` would reject, `validate` has rejected.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>

#include "builtin_parts.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/registry.hpp"
#include "mindgraph/world_registry.hpp"

namespace mindgraph::experiment {

YAML::Node section_of(const Architecture& arch, const char* key) {
  // A document that is not a mapping (reported by the loader) has no sections; yaml-cpp
  // throws on a key lookup into a scalar.
  if (!arch.document || !arch.document.IsMap()) return YAML::Node();
  return arch.document[key];
}

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string shape_of(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "empty";
  return "'" + n.Scalar() + "'";
}

std::vector<std::string> document_memories(const Architecture& arch) {
  std::vector<std::string> out;
  const YAML::Node memories = section_of(arch, "memories");
  if (memories && memories.IsMap())
    for (auto it = memories.begin(); it != memories.end(); ++it)
      if (it->first.IsScalar() && !it->second.IsNull()) out.push_back(it->first.Scalar());
  return out;
}

// Keys the experiment layer reads itself, whatever the protocol.
constexpr const char* kProtocolKey = "protocol";
constexpr const char* kBindingsKey = "bindings";
constexpr const char* kMindKey = "mind";
constexpr const char* kPeriodKey = "cycle_period_ms";
constexpr const char* kOrderKey = "cycle_order";

// run.KEY, a scalar among `choices` ("" when absent or null). Anything else is an error at
// the key ("unknown WHAT 'X' in run.KEY", with "did you mean"); false then.
bool read_run_choice(const Architecture& arch, const YAML::Node& run, const char* key,
                     const std::string& what, const std::vector<std::string>& choices,
                     const std::string& expected, Diagnostics& d, std::string& out) {
  out.clear();
  const YAML::Node node = run && run.IsMap() ? run[key] : YAML::Node();
  if (!node || node.IsNull()) return true;
  if (node.IsScalar() &&
      std::find(choices.begin(), choices.end(), node.Scalar()) != choices.end()) {
    out = node.Scalar();
    return true;
  }
  const std::string given = node.IsScalar() ? node.Scalar() : shape_of(node);
  d.error(arch.locate("run." + std::string(key)),
          "unknown " + what + " '" + given + "' in run." + key, expected,
          node.IsScalar() ? did_you_mean(given, choices) : std::string());
  return false;
}

// run.mind and run.cycle_period_ms (the experiment layer's, whatever the protocol) and, for
// a threaded mind, the thread safety of every codelet type.
void check_mind_mode(const Architecture& arch, const YAML::Node& run, const Mind* mind,
                     RunConfig& config, Diagnostics& d) {
  std::string mode;
  if (!read_run_choice(arch, run, kMindKey, "mind mode", {"synchronous", "threaded"},
                       "synchronous (the default: one deterministic cycle at a time) or threaded "
                       "(every codelet on its own thread, docs/concepts.md)",
                       d, mode))
    return;
  if (!mode.empty()) config.threaded = mode == "threaded";
  const YAML::Node period = run && run.IsMap() ? run[kPeriodKey] : YAML::Node();
  if (period && !period.IsNull()) {
    double ms = -1;
    try {
      ms = period.as<double>();
    } catch (const YAML::Exception&) {
    }
    if (!period.IsScalar() || !(ms >= 0.0 && ms <= 3.6e6)) {
      d.error(arch.locate("run." + std::string(kPeriodKey)),
              "run.cycle_period_ms is " + shape_of(period),
              "a number of milliseconds from 0 to 3600000 (the shortest time between the starts "
              "of two threaded cycles)");
      return;
    }
    config.cycle_period_ms = ms;
    if (!config.threaded && mode.empty())
      d.error(arch.locate("run." + std::string(kPeriodKey)),
              "run.cycle_period_ms is given, and the mind is synchronous",
              "run: {mind: threaded, cycle_period_ms: ...}, or no cycle_period_ms");
  }
  std::string order;
  if (!read_run_choice(arch, run, kOrderKey, "cycle order", {"free", "dataflow"},
                       "free (the default: the threads of a cycle run in the operating "
                       "system's order) or dataflow (a codelet waits for the earlier ones it "
                       "shares memories with: a run repeats to the bit, docs/concepts.md)",
                       d, order))
    return;
  if (!order.empty()) {
    config.dataflow = order == "dataflow";
    if (!config.threaded)
      d.error(arch.locate("run." + std::string(kOrderKey)),
              "run.cycle_order is given, and the mind is synchronous",
              "run: {mind: threaded, cycle_order: ...}, or no cycle_order (the synchronous "
              "cycle runs the codelets one by one in their order)");
  }
  if (!config.threaded) return;
  // From the file (so that a codelet that could not be built, a world missing, is checked
  // too), then any codelet of the mind the file does not declare.
  std::set<std::string> reported;
  const auto refuse = [&](const std::string& name, const Manifest& manifest) {
    if (manifest.thread_safe() || !reported.insert(name).second) return;
    SourceLocation where = arch.locate("codelets." + name + ".type");
    if (where.line == 0) where = arch.locate("codelets." + name);
    d.error(where,
            "codelet '" + name + "' (type " + manifest.type_name() + ") is not thread-safe (" +
                manifest.thread_unsafe_why() + "), and run.mind is threaded",
            "run: {mind: synchronous}, or a codelet type whose manifest is thread-safe "
            "(mindgraph codelets)");
  };
  const YAML::Node codelets = section_of(arch, "codelets");
  if (codelets && codelets.IsMap()) {
    for (auto it = codelets.begin(); it != codelets.end(); ++it) {
      if (!it->first.IsScalar() || !it->second.IsMap()) continue;
      const YAML::Node type = it->second["type"];
      if (!type || !type.IsScalar()) continue;
      if (const CodeletType* t = CodeletRegistry::current().find(type.Scalar()))
        refuse(it->first.Scalar(), t->manifest);
    }
  }
  if (mind != nullptr)
    for (const CodeletNode& node : mind->nodes())
      if (node.manifest != nullptr) refuse(node.codelet->name(), *node.manifest);
}

void check_bindings(const Architecture& arch, const YAML::Node& run, const ProtocolManifest& m,
                    const Mind* mind, RunConfig& config, Diagnostics& d) {
  const YAML::Node bindings = run && run.IsMap() ? run[kBindingsKey] : YAML::Node();
  std::map<std::string, std::string> named;  // role -> memory
  if (bindings && !bindings.IsNull()) {
    if (!bindings.IsMap()) {
      d.error(arch.locate("run.bindings"), "run.bindings is " + shape_of(bindings),
              "a mapping: role -> memory name");
    } else {
      for (auto it = bindings.begin(); it != bindings.end(); ++it) {
        const std::string role = it->first.Scalar();
        const std::string path = "run.bindings." + role;
        if (m.role(role) == nullptr) {
          d.error(arch.locate(path), "protocol '" + m.name + "' has no role '" + role + "'",
                  "one of " + join(m.role_names()) + " (mindgraph protocols " + m.name + ")",
                  did_you_mean(role, m.role_names()));
          continue;
        }
        if (!it->second.IsScalar() || it->second.Scalar().empty()) {
          d.error(arch.locate(path), "run binding '" + role + "' is " + shape_of(it->second),
                  "a memory name");
          continue;
        }
        named[role] = it->second.Scalar();
      }
    }
  }
  std::vector<std::string> memory_names;
  if (mind != nullptr) {
    for (const auto& mem : mind->memories()) memory_names.push_back(mem->name());
  } else {
    memory_names = document_memories(arch);
  }
  const std::set<std::string> declared_in_file = [&] {
    const auto v = document_memories(arch);
    return std::set<std::string>(v.begin(), v.end());
  }();
  for (const RoleSpec& role : m.roles) {
    const auto it = named.find(role.name);
    const bool explicit_binding = it != named.end();
    const std::string memory = explicit_binding ? it->second : role.name;
    const std::string path = explicit_binding ? "run.bindings." + role.name : std::string("run");
    const bool exists =
        std::find(memory_names.begin(), memory_names.end(), memory) != memory_names.end();
    if (!exists) {
      // A memory declared in the file that the mind lacks failed to build: reported already.
      if (mind != nullptr && declared_in_file.count(memory)) continue;
      if (explicit_binding) {
        d.error(arch.locate(path),
                "run binding '" + role.name + "' names unknown memory '" + memory + "'",
                "a memory declared under memories, of type " + role.type_name(),
                did_you_mean(memory, memory_names));
      } else if (role.required) {
        d.error(arch.locate(path),
                "protocol '" + m.name + "' needs a memory for role '" + role.name +
                    "' (unbound, and there is no memory named '" + role.name + "')",
                "run: {bindings: {" + role.name + ": MEMORY}} naming a memory of type " +
                    role.type_name());
      }
      continue;
    }
    if (mind == nullptr) continue;
    Memory* mem = mind->find_memory(memory);
    if (mem->is_container() || mem->type().index != role.type) {
      d.error(arch.locate(explicit_binding ? path : "memories." + memory),
              "memory '" + memory + "' bound to role '" + role.name + "' of protocol '" + m.name +
                  "' holds " + mem->type().name + (mem->is_container() ? " (a container)" : ""),
              "a plain memory of type " + role.type_name());
      continue;
    }
    config.bindings[role.name] = mem;
  }
  for (const RoleSpec& role : m.roles)
    if (!config.bindings.count(role.name)) config.bindings[role.name] = nullptr;
}

void check_world(const Architecture& arch, const ProtocolManifest& m, Diagnostics& d) {
  if (m.world.empty()) return;
  const YAML::Node world = section_of(arch, "world");
  const YAML::Node type = world && world.IsMap() ? world["type"] : YAML::Node();
  if (!world || world.IsNull()) {
    d.error(arch.locate("run.protocol"),
            "protocol '" + m.name + "' drives a " + m.world + " world, and the file declares none",
            "world: {type: " + m.world + ", ...}");
    return;
  }
  // A missing or unknown type is the world section's own error.
  if (type && type.IsScalar() && type.Scalar() != m.world &&
      WorldRegistry::current().find(type.Scalar()) != nullptr)
    d.error(arch.locate("world.type"),
            "protocol '" + m.name + "' drives a " + m.world + " world, this one is '" +
                type.Scalar() + "'",
            "world: {type: " + m.world + "} or another run.protocol");
}

}  // namespace

RunConfig check_run_section(const Architecture& arch, const Mind* mind, Diagnostics& d) {
  RunConfig config;
  config.architecture = &arch;
  const YAML::Node run = section_of(arch, "run");
  if (run && !run.IsNull() && !run.IsMap()) {
    d.error(arch.locate("run"), "run is " + shape_of(run), "a mapping (run: {episodes: 100, ...})");
    return config;
  }
  const ProtocolRegistry& registry = ProtocolRegistry::current();
  config.protocol = registry.default_name();
  const YAML::Node protocol = run ? run[kProtocolKey] : YAML::Node();
  if (protocol && !protocol.IsNull()) {
    if (!protocol.IsScalar()) {
      d.error(arch.locate("run.protocol"), "run.protocol is " + shape_of(protocol),
              "a protocol name: one of " + join(registry.names()));
      return config;
    }
    config.protocol = protocol.Scalar();
  }
  const ProtocolType* type = registry.find(config.protocol);
  if (type == nullptr) {
    d.error(arch.locate("run.protocol"), "unknown protocol '" + config.protocol + "'",
            registry.names().empty()
                ? std::string("a registered protocol (none is registered)")
                : "one of " + join(registry.names()) + " (mindgraph protocols)",
            did_you_mean(config.protocol, registry.names()));
    return config;
  }
  const ProtocolManifest& m = type->manifest;
  if (run && run.IsMap()) {
    for (auto it = run.begin(); it != run.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (key == kProtocolKey || key == kBindingsKey || key == kMindKey || key == kPeriodKey ||
          key == kOrderKey || m.key(key) != nullptr)
        continue;
      std::vector<std::string> known = m.key_names();
      known.push_back(kProtocolKey);
      known.push_back(kBindingsKey);
      known.push_back(kMindKey);
      known.push_back(kPeriodKey);
      known.push_back(kOrderKey);
      d.error(arch.locate("run." + key), "unknown key '" + key + "' in run",
              "one of " + join(known) + " (the keys of protocol '" + m.name + "')",
              did_you_mean(key, known));
    }
  }
  for (const ParamSpec& spec : m.keys) {
    const YAML::Node n = run && run.IsMap() ? run[spec.name] : YAML::Node();
    if (!n || n.IsNull()) {
      if (spec.default_value) config.values[spec.name] = *spec.default_value;
      continue;
    }
    ParamValue v;
    const std::string why = read_param_value(n, spec, v);
    if (!why.empty()) {
      d.error(arch.locate("run." + spec.name), "run." + spec.name + ": " + why);
      continue;
    }
    config.values[spec.name] = std::move(v);
  }
  check_world(arch, m, d);
  check_bindings(arch, run, m, mind, config, d);
  check_mind_mode(arch, run, mind, config, d);
  // A mind without codelets runs, and computes nothing: the protocol would write a run
  // folder of zeros (an emptied codelets:, or every codelet removed with ~). Read from the
  // file, not the mind: a mind whose build stopped at an earlier error has no codelets
  // either, and that is not a second error.
  const YAML::Node codelets = section_of(arch, "codelets");
  const bool no_codelets =
      !codelets || codelets.IsNull() || (codelets.IsMap() && codelets.size() == 0);
  if (m.runs_file_mind && mind != nullptr && no_codelets)
    d.error(arch.locate("codelets"),
            "the architecture has no codelets, and protocol '" + m.name + "' runs it",
            "codelets: the agent's codelets (a file without them is a part: leave out run:)");
  return config;
}

RunConfig resolve_run_config(const Architecture& arch, Mind& mind) {
  Diagnostics d;
  RunConfig config = check_run_section(arch, &mind, d);
  d.throw_if_any();
  return config;
}

// validate's pass: the framework calls this for the `run:` section.
ArchitectureSection run_section() {
  return {"run",
          "How the experiment runs: the protocol, its keys and its role bindings "
          "(docs/protocols.md)",
          [](const Architecture& arch, const Mind* mind, Diagnostics& d) {
            // A file without run: is checked as a part (a parent to extend, a fixture), not as
            // an experiment: its roles are checked when it is run (Experiment).
            const YAML::Node run = section_of(arch, "run");
            if (run && !run.IsNull()) check_run_section(arch, mind, d);
          }};
}

}  // namespace mindgraph::experiment
