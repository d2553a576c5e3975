// The `run:` section and its bindings, checked with locations (file, line, YAML path).
#include <yaml-cpp/yaml.h>

#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"

namespace mindgraph::experiment {
namespace {

void read_count(const Architecture& arch, const char* key, std::int64_t& out, Diagnostics& d) {
  const YAML::Node node = arch.run ? arch.run[key] : YAML::Node();
  if (!node || node.IsNull()) return;
  std::int64_t v = 0;
  if (!node.IsScalar() || !YAML::convert<std::int64_t>::decode(node, v) || v < 0) {
    d.error(arch.locate(std::string("run.") + key),
            "run." + std::string(key) + " is '" + (node.IsScalar() ? node.Scalar() : "?") + "'",
            "a whole number >= 0");
    return;
  }
  out = v;
}

template <class T>
MemoryOf<T>* bind(Mind& mind, const Architecture& arch, const std::string& role, bool required,
                  Diagnostics& d) {
  std::string name = role;
  const std::string path = "run.bindings." + role;
  if (arch.run && arch.run["bindings"] && arch.run["bindings"][role])
    name = arch.run["bindings"][role].as<std::string>();
  Memory* m = mind.find_memory(name);
  if (m == nullptr) {
    if (required)
      d.error(arch.locate(arch.run && arch.run["bindings"] && arch.run["bindings"][role]
                              ? path
                              : std::string("run")),
              "the run protocol needs a memory for role '" + role + "' (memory '" + name +
                  "' does not exist)",
              "run: {bindings: {" + role + ": MEMORY}} naming a memory of type " +
                  TypeRegistry::global().name_of(typeid(T)));
    return nullptr;
  }
  if (m->is_container() || m->type().index != std::type_index(typeid(T))) {
    d.error(arch.locate(path),
            "memory '" + name + "' bound to role '" + role + "' holds " + m->type().name +
                (m->is_container() ? " (a container)" : ""),
            "a plain memory of type " + TypeRegistry::global().name_of(typeid(T)));
    return nullptr;
  }
  return static_cast<MemoryOf<T>*>(m);
}

/// The learner's gamma: the `gamma` parameter (resolved, its default filled in) of the
/// codelet that writes the weights. A learner without one discounts nothing (gamma 1):
/// the discounted reward is then the plain sum.
double learner_gamma(const Mind& mind, const Memory* weights) {
  const CodeletNode* learner = weights != nullptr ? mind.writer_of(*weights) : nullptr;
  if (learner == nullptr || !learner->has_param("gamma")) return 1.0;
  return learner->param<double>("gamma");
}

}  // namespace

ProtocolSettings settings_from(const Architecture& arch) {
  ProtocolSettings s;
  Diagnostics d;
  read_count(arch, "episodes", s.episodes, d);
  read_count(arch, "max_steps", s.max_steps, d);
  read_count(arch, "test_episodes", s.test_episodes, d);
  read_count(arch, "test_max_steps", s.test_max_steps, d);
  std::int64_t seed = static_cast<std::int64_t>(s.seed);
  read_count(arch, "seed", seed, d);
  s.seed = static_cast<std::uint64_t>(seed);
  d.throw_if_any();
  return s;
}

Bindings resolve_bindings(Mind& mind, const Architecture& arch) {
  Diagnostics d;
  Bindings b;
  b.world = bind<grid::GridState>(mind, arch, "world", true, d);
  b.reward = bind<double>(mind, arch, "reward", true, d);
  b.reward_want = bind<double>(mind, arch, "reward_want", false, d);
  b.reward_like = bind<double>(mind, arch, "reward_like", false, d);
  b.drive = bind<double>(mind, arch, "drive", true, d);
  b.action = bind<std::int64_t>(mind, arch, "action", true, d);
  b.epsilon = bind<double>(mind, arch, "epsilon", false, d);
  b.weights = bind<Matrix>(mind, arch, "weights", true, d);
  d.throw_if_any();
  b.gamma = learner_gamma(mind, b.weights);
  return b;
}

}  // namespace mindgraph::experiment
