// The composed codelet graph (architectures from YAML) and the hand-fused loop compute the
// same mathematics in the same order with the same random draws: after the same training
// episodes their weights and step counts must agree bit for bit. This keeps `mindgraph
// bench` honest and checks that the graph implements docs/model.md's cycle exactly.
#include <catch2/catch.hpp>

#include "agent_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/fused_loop.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"

using namespace mindgraph;

namespace {
void check_same(const std::string& file, std::vector<std::string> overrides = {}) {
  const Architecture arch = load_architecture(testing::source_path(file), overrides);
  auto mind = build_mind(arch, 7);
  const experiment::FusedConfig cfg = experiment::fused_config_from(*mind);
  experiment::GridProtocol run(*mind, *mind->find_service<grid::GridWorldConfig>(),
                               experiment::resolve_bindings(*mind, arch));
  experiment::ProtocolSettings s;
  s.episodes = 150;
  s.max_steps = 400;
  const auto rec = run.train(s);
  const auto fused = experiment::run_fused(cfg, 7, s.episodes, s.max_steps, s.episodes);
  CHECK(rec.total_steps == fused.steps);
  const Matrix& composed = experiment::resolve_bindings(*mind, arch).weights->value;
  REQUIRE(composed.rows() == fused.weights.rows());
  REQUIRE(composed.cols() == fused.weights.cols());
  CHECK(composed == fused.weights);
  double reward = 0, discounted = 0;
  for (const auto& e : rec.episodes) {
    reward += e.reward;
    discounted += e.discounted_reward;
  }
  CHECK(reward == fused.reward);
  CHECK(discounted == fused.discounted_reward);
  CHECK(rec.cell_visits == fused.cell_visits);
  CHECK(rec.station_visits == fused.station_visits);
}
}  // namespace

TEST_CASE("composed M1 equals the fused loop bit for bit", "[agent]") {
  check_same("architectures/experiments/exp04.yaml");
  check_same("architectures/experiments/exp02.yaml");
}

TEST_CASE("composed M2 equals the fused loop bit for bit", "[agent]") {
  check_same("architectures/experiments/exp10.yaml");
}

TEST_CASE("the equality holds for the other readings too", "[agent]") {
  check_same("architectures/published/exp01.yaml");  // 46 features, code init
  check_same("architectures/experiments/exp09.yaml",
             {"world.distance=manhattan", "codelets.learner.params.terminal=proper",
              "codelets.features.params.drive_mode=absolute"});
}

// The fused loop takes each parameter from the codelet built with it: constants other than
// the defaults (the reward's weights, the liking's scale, the exploration scale, a decay
// length of its own) reach both sides, so the equality still holds. A loop that re-derived
// them, or ignored one, would train another model and fail here.
TEST_CASE("the equality holds with constants other than the defaults", "[agent]") {
  check_same("architectures/experiments/exp10.yaml",
             {"codelets.reward.params.want_weight=1.5", "codelets.reward.params.like_weight=0.25",
              "codelets.liking.params.scale=2", "codelets.select.params.epsilon_scale=0.5",
              "codelets.select.params.decay_episodes=60", "world.energy.homeostasis=25"});
  check_same("architectures/experiments/exp04.yaml",
             {"codelets.select.params.epsilon_scale=3", "codelets.learner.params.gamma=0.8",
              "codelets.learner.params.alpha=0.001"});
}

TEST_CASE("the fused loop refuses a graph it does not replicate, saying why", "[agent]") {
  const auto refuse = [](const std::string& file, std::vector<std::string> overrides,
                         const std::string& why) {
    const Architecture arch = load_architecture(testing::source_path(file), overrides);
    auto mind = build_mind(arch, 7);
    CHECK_THROWS_WITH(experiment::fused_config_from(*mind), Catch::Matchers::Contains(why));
  };
  refuse("architectures/experiments/exp04.yaml", {"codelets.learner.params.init=zero"},
         "no zero init");
  refuse("architectures/extensions/m2_distress_learning.yaml", {}, "no parameters fed by memories");
}
