#include "mindgraph/world.hpp"

#include <stdexcept>

namespace mindgraph {

const std::vector<std::string>& World::places() const {
  static const std::vector<std::string> none;
  return none;
}

const std::vector<WorldTraceField>& World::trace_fields() const {
  static const std::vector<WorldTraceField> none;
  return none;
}

void World::reset_to_test_start(std::size_t index) {
  throw std::logic_error("this world has no test starts (asked for start " + std::to_string(index) +
                         ")");
}

const char* world_interface_doc() {
  // The catalogue's section on the World interface (docs/worlds.md), kept beside it.
  return R"md(## Any world: the World interface and the `episodic` protocol

The grid is one world among any number. A world type whose `install()` provides a
`mindgraph::World` (framework/include/mindgraph/world.hpp) to the mind can be driven by the
generic protocol `episodic` (docs/protocols.md) and learned on by the domain-general
codelets, whether it comes from the tree or from a plugin (examples/plugin_world, the
corridor):

| the world says | `World` method | who asks |
|---|---|---|
| how many actions it executes | `action_count()` | `motor.world` (a learner with more actions is a load error) |
| what it shows | `observation_size()`, `observation()` | `sensing.observation` |
| its needs (name, min, max, homeostasis) and their levels | `needs()`, `need_levels()` | `sensing.need`, `drive.world_need`, the protocol (mean and final level per episode) |
| its named places (stations, patches) | `places()`, `place()` | the protocol (steps in each place per episode) |
| an episode's start | `reset(rng)`; `test_start_count()`, `reset_to_test_start(i)` | the protocol (training draws; tests use the fixed starts, cycled) |
| one step | `step(action)`, `steps()` | `motor.world`, inside the cycle |
| the end | `terminated()`, `died()`, `truncated()` | the protocol |
| its reward, if it has one (Gymnasium's) | `reward()` | motivational architectures compute theirs from the needs |
| its picture and state beyond the needs (optional: the arena's geometry, pose, rays) | `picture_json()`, `trace_fields()`, `trace_state(out)` | the live page (docs/live.md), `test_world.csv` (docs/outputs.md), the report |

The protocol's `world` role is an int memory (declared `external: true`), the world's step
counter: `motor.world` writes it after each step and the protocol at each reset, and the
world's sensors read it, so they run (and settle at an episode's start) after the world
changed. architectures/generic/m1_vector.yaml is M1 over any such world: observation ->
`learning.rbf_features` -> `learning.linear_q` / `action.epsilon_greedy`, and
need -> `drive.world_need` -> `reward.drive`. A world plugin registers its type with
`registry.add_world_type(...)` in its `MINDGRAPH_PLUGIN` function; the run folder, the
checkpoints and `--resume`, `--record`, `sweep` and `report` work for it as for the grid
(docs/outputs.md, "Any world").
)md";
}

}  // namespace mindgraph
