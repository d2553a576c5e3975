// Modulable parameters of the agent's codelets fed by memories: the learner's learning rate
// (learning.linear_q `alpha`), the exploration scale of the selection (action.epsilon_greedy
// `epsilon_scale`) and the weights of the reward parts. A memory holding the constant gives
// the constant's bits; a change of the memory changes the next cycle's step.
#include <algorithm>
#include <catch2/catch.hpp>

#include "agent_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/codelets/reward/reward.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/grid/world.hpp"

using namespace mindgraph;
using mindgraph::testing::source_path;

namespace {

/// A mind of the architecture, in training mode, at the start of an episode (as the run
/// protocol starts one: world reset, then settle).
struct Agent {
  Architecture arch;
  std::unique_ptr<Mind> mind;
  experiment::Bindings b;

  explicit Agent(const std::string& file, const std::vector<std::string>& overrides = {})
      : arch(load_architecture(source_path(file), overrides)), mind(build_mind(arch, 7)) {
    b = experiment::resolve_bindings(*mind, arch);
    CycleContext& ctx = mind->context();
    ctx.learning = ctx.exploring = true;
    ctx.episodes_planned = 100;
    new_episode();
  }
  void new_episode() {
    mind->begin_episode();
    grid::reset(*mind->find_service<grid::GridWorldConfig>(), b.world->value, mind->rng());
    b.world->touch();
    mind->settle(*b.world);
  }
  /// `cycles` steps, a new episode after each death.
  void run(int cycles) {
    for (int i = 0; i < cycles; ++i) {
      mind->step();
      if (b.world->value.dead) {
        mind->end_episode();
        new_episode();
      }
    }
  }
  MemoryOf<double>& number(const std::string& name) {
    return static_cast<MemoryOf<double>&>(mind->memory(name));
  }
  const Matrix& weights() const { return b.weights->value; }
};

const std::vector<std::string> kRateMemory = {
    "memories.learning_rate={type: double, external: true, initial: 0.0001}",
    "codelets.learner.params.alpha={memory: learning_rate}"};

}  // namespace

TEST_CASE("a learning rate held by a memory equal to the constant gives the constant's bits",
          "[agent][params]") {
  Agent constant("architectures/experiments/exp04.yaml");
  Agent bound("architectures/experiments/exp04.yaml", kRateMemory);
  constant.run(3000);
  bound.run(3000);
  CHECK(constant.weights() == bound.weights());
}

TEST_CASE("the learner's step follows the learning-rate memory", "[agent][params]") {
  Agent slow("architectures/experiments/exp04.yaml", kRateMemory);
  Agent fast("architectures/experiments/exp04.yaml", kRateMemory);
  const Matrix w0 = slow.weights();
  REQUIRE(fast.weights() == w0);  // same seed, same initial weights
  fast.number("learning_rate").value = 0.0002;
  // The first update: the same state, action, reward and TD error in both; only the step
  // size differs, so fast's change of the weights is twice slow's.
  slow.run(1);
  fast.run(1);
  const Matrix d_slow = slow.weights() - w0;
  const Matrix d_fast = fast.weights() - w0;
  REQUIRE(d_slow.cwiseAbs().maxCoeff() > 0.0);
  for (Eigen::Index i = 0; i < d_slow.size(); ++i)
    CHECK(d_fast.data()[i] == Approx(2.0 * d_slow.data()[i]).margin(1e-15));
  // Rate 0: the weights stay as they are, cycle after cycle, while the agent still acts.
  slow.number("learning_rate").value = 0.0;
  const Matrix frozen = slow.weights();
  slow.run(500);
  CHECK(slow.weights() == frozen);
  // And learning resumes when the memory says so.
  slow.number("learning_rate").value = 0.0001;
  slow.run(50);
  CHECK(slow.weights() != frozen);
}

TEST_CASE("an exploration scale of 0 from a memory makes the selection greedy", "[agent][params]") {
  Agent agent("architectures/experiments/exp04.yaml",
              {"memories.explore={type: double, external: true, initial: 0}",
               "codelets.select.params.epsilon_scale={memory: explore}"});
  const auto& q = static_cast<const MemoryOf<Vector>&>(agent.mind->memory("q_values"));
  int steps = 0;
  for (int i = 0; i < 300; ++i) {
    agent.run(1);
    const Vector& qs = q.value;
    Eigen::Index best = 0;
    for (Eigen::Index a = 1; a < qs.size(); ++a)
      if (qs[a] > qs[best]) best = a;  // ties: the lowest index, as the selection breaks them
    CHECK(agent.b.action->value == best);
    ++steps;
  }
  CHECK(steps == 300);
  // Scale 1 from a memory: the schedule alone, the same bits as the constant default.
  Agent constant("architectures/experiments/exp04.yaml");
  Agent scaled("architectures/experiments/exp04.yaml",
               {"memories.explore={type: double, external: true, initial: 1}",
                "codelets.select.params.epsilon_scale={memory: explore}"});
  constant.run(3000);
  scaled.run(3000);
  CHECK(constant.weights() == scaled.weights());
}

TEST_CASE("the weights of M2's reward parts can come from memories", "[agent][params]") {
  Agent agent("architectures/m2.yaml",
              {"memories.w_want={type: double, external: true, initial: 0.5}",
               "memories.w_like={type: double, external: true, initial: 2}",
               "codelets.reward.params.want_weight={memory: w_want}",
               "codelets.reward.params.like_weight={memory: w_like}"});
  const auto& drive = agent.number("drive");
  const auto& liking = agent.number("liking");
  bool liked = false;
  for (int i = 0; i < 2000; ++i) {
    agent.run(1);
    const double want = 0.5 * motivation::r1(drive.value);
    const double like = 2.0 * liking.value;
    CHECK(agent.number("reward_want").value == want);
    CHECK(agent.number("reward_like").value == like);
    CHECK(agent.number("reward").value == want + like);
    liked = liked || liking.value != 0.0;
  }
  CHECK(liked);  // the agent met a station: the liking part was exercised
}

TEST_CASE("m2_distress_learning: distress raises the learning rate", "[agent][params][emotion]") {
  Agent agent("architectures/extensions/m2_distress_learning.yaml");
  // The modulator runs after the distress and before the learner that reads its output.
  const auto& order = agent.mind->order();
  const auto at = [&](const char* name) {
    return std::find(order.begin(), order.end(), &agent.mind->codelet(name)) - order.begin();
  };
  CHECK(at("distress") < at("learning_rate"));
  CHECK(at("learning_rate") < at("learner"));
  double most = 0.0;
  for (int i = 0; i < 20000; ++i) {
    agent.run(1);
    const double e = agent.number("distress").value;
    CHECK(agent.number("learning_rate").value == std::clamp(0.0001 * (1.0 + 4.0 * e), 0.0, 0.001));
    most = std::max(most, e);
  }
  CHECK(most > 0.5);  // the untrained agent starves: distress was high at times
}
