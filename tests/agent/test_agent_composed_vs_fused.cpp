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
