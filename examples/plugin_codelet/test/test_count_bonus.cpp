// The example plugin's own test, built against the installed mindgraph: loading the
// architecture loads the plugin (its `plugins: [curiosity]`, found in MINDGRAPH_PLUGIN_PATH,
// which CTest sets to the build's plugin folder); the codelet type is registered with the
// plugin as its origin; the bonus follows beta / sqrt(1 + n) as the agent stays in one cell.
// Usage: MINDGRAPH_PLUGIN_PATH=BUILD/plugins test_count_bonus path/to/curiosity.yaml
#include <cmath>
#include <cstdio>
#include <exception>
#include <mindgraph/architecture.hpp>
#include <mindgraph/experiment/protocol.hpp>
#include <mindgraph/experiment/standard_library.hpp>
#include <mindgraph/grid/world.hpp>
#include <mindgraph/plugin.hpp>
#include <mindgraph/registry.hpp>
#include <string>

namespace {
int failures = 0;
void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failures;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s curiosity.yaml\n", argv[0]);
    return 2;
  }
  try {
    // The program's registry: the standard library (built-in codelets, the grid, the
    // experiment library, which checks the file's run: section), in use from here on.
    mindgraph::experiment::StandardRegistry registry;
    check(mindgraph::CodeletRegistry::current().find("learning.linear_q") != nullptr,
          "builtin codelet types registered");
    check(mindgraph::experiment::ProtocolRegistry::current().find("grid_episodic") != nullptr,
          "the run protocols registered");

    // The default options refuse every plugin: the command line's policy finds named
    // plugins in the search path (and would need allow_any for a path).
    bool refused = false;
    try {
      (void)mindgraph::load_architecture(argv[1]);
    } catch (const mindgraph::InputError&) {
      refused = true;
    }
    check(refused, "without a plugin policy the plugin is refused");
    const mindgraph::Architecture arch = mindgraph::load_architecture(
        argv[1], {}, mindgraph::LoadOptions{mindgraph::PluginPolicy::from_environment()});
    const auto* type = mindgraph::CodeletRegistry::current().find("curiosity.count_bonus");
    check(type != nullptr, "the plugin registered curiosity.count_bonus");
    if (type == nullptr) return 1;
    check(type->origin.find("libcuriosity.so") != std::string::npos,
          "its origin is the plugin library (" + type->origin + ")");
    bool listed = false;
    for (const auto& p : mindgraph::loaded_plugins()) listed = listed || p.name == "curiosity";
    check(listed, "the plugin is listed as loaded, named 'curiosity'");

    auto mind = mindgraph::build_mind(arch, 42);
    check(mind->find_codelet("curiosity") != nullptr, "the architecture's codelet exists");
    // Stand still in one cell: the select codelet is switched off and the action is Stop.
    mind->codelet("select").set_enabled(false);
    mind->memory("action").mutable_ref<std::int64_t>() = 0;
    const auto& world = *mind->find_service<mindgraph::grid::GridWorldConfig>();
    auto& state = mind->memory("world").mutable_ref<mindgraph::grid::GridState>();
    mind->begin_episode();
    mindgraph::grid::place_at_homeostasis(world, state, 10, 10);  // outside every station
    mind->memory("world").touch();
    mind->settle(mind->memory("world"));
    const double beta = 0.5;
    check(mind->memory("bonus").get<double>() == beta, "a new cell gives beta before any step");
    bool follows = true;
    for (int n = 0; n < 10; ++n) {
      mind->step();
      const double expected = beta / std::sqrt(1.0 + n);
      follows = follows && std::fabs(mind->memory("bonus").get<double>() - expected) < 1e-12;
      const double r1 = mind->memory("reward_want").get<double>();
      follows =
          follows && std::fabs(mind->memory("reward").get<double>() - (r1 + expected)) < 1e-12;
    }
    check(follows, "bonus = beta / sqrt(1 + n) and reward = R1 + bonus over 10 steps in a cell");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  if (failures) std::printf("%d check(s) failed\n", failures);
  return failures ? 1 : 0;
}
