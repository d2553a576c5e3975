// The protocol `grid_episodic`: its manifest (run: keys and roles), its registration, and
// the typed views of a resolved `run:` section (settings, bindings).
#include <yaml-cpp/yaml.h>

#include "grid_builtin_parts.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/count_key.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"

namespace mindgraph::experiment {

const ProtocolManifest& grid_episodic_manifest() {
  static const ProtocolManifest m = [] {
    ProtocolManifest p;
    p.name = "grid_episodic";
    p.doc =
        "The paper's protocol (docs/model.md section 9): a training phase of episodes from "
        "random starts (epsilon-greedy, learning), then a test phase from the 50 fixed starts "
        "at homeostasis (greedy, no learning). Writes train.csv, train_visits.csv, "
        "train_station_visits.csv, test.csv, test_trace.csv and the weights "
        "(docs/outputs.md).";
    p.world = "grid";
    add_settings_keys(p, ProtocolSettings{},
                      {{"test_episodes", "test episodes (the 50 fixed starts, cycled beyond 50)"}});
    p.add_key(count_key("checkpoint_every", kDefaultCheckpointEvery,
                        "training episodes between two checkpoints (0: none; "
                        "docs/robustness.md)"));
    p.add_role<grid::GridState>("world",
                                "the grid world's state: reset by the protocol at "
                                "each episode's start (declare it external: true)")
        .add_role<double>("reward", "the reward of each step (summed per episode)")
        .add_role<double>("reward_want", "M2: the drive-reduction part of the reward", false)
        .add_role<double>("reward_like", "M2: the liking part of the reward", false)
        .add_role<double>("drive", "the drive (mean test drive, test_trace.csv)")
        .add_role<std::int64_t>("action", "the action executed (test_trace.csv)")
        .add_role<double>("epsilon", "the exploration rate (train.csv)", false)
        .add_role<Matrix>("weights",
                          "the learner's weights (weights_last.csv, weights_best.csv; "
                          "evaluate loads them here); its writer's gamma discounts the reward");
    // In the order of grid_protocol.cpp's TrainMeasure and TestMeasure.
    p.train_measures = {
        {"discounted_reward", "the sum of gamma^t r_t over the episode (the learner's gamma)"},
        {"reward_want", "the drive-reduction part of the reward, summed (M1: the reward)"},
        {"reward_like", "M2: the liking part of the reward, summed (0 when unbound)"},
        {"epsilon", "the exploration rate at the episode's start"}};
    p.test_measures = {{"mean_drive", "the drive averaged over the test's steps"},
                       {"final_energy", "need 0's level at the test's end"}};
    return p;
  }();
  return m;
}

Bindings bindings_from(const Mind& mind, const RunConfig& c) {
  Bindings b;
  b.world = c.bound<grid::GridState>("world");
  b.reward = c.bound<double>("reward");
  b.reward_want = c.bound<double>("reward_want");
  b.reward_like = c.bound<double>("reward_like");
  b.drive = c.bound<double>("drive");
  b.action = c.bound<std::int64_t>("action");
  b.epsilon = c.bound<double>("epsilon");
  b.weights = c.bound<Matrix>("weights");
  b.gamma = learner_gamma(mind, b.weights);
  return b;
}

Bindings resolve_bindings(Mind& mind, const Architecture& arch) {
  return bindings_from(mind, resolve_run_config(arch, mind));
}

ProtocolType grid_episodic_protocol_type() {
  return ProtocolType{
      grid_episodic_manifest(), true,
      [](Mind& mind, const RunConfig& config) -> std::unique_ptr<Protocol> {
        const auto* world = mind.find_service<grid::GridWorldConfig>();
        if (world == nullptr)
          throw std::logic_error("protocol grid_episodic: the mind has no grid world");
        return std::make_unique<GridProtocol>(mind, *world, bindings_from(mind, config),
                                              settings_from(config));
      }};
}

}  // namespace mindgraph::experiment
