// Tabular Q-learning as linear Q over one-hot features (learning.one_hot_features +
// learning.linear_q): over a random walk of states, actions and rewards, the learner's
// weights are, bit for bit, the table a textbook Q-learning update keeps; a state outside
// the declared ones is an error naming the codelet, memory and value.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <random>
#include <string>

#include "../loader/loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/mind.hpp"

namespace {

constexpr int kTabularStates = 4;
constexpr int kTabularActions = 2;

const char* const kTabularFile = R"(name: tabular
memories:
  state: {type: int, external: true}
  reward: {type: double, external: true}
  action: {type: int, external: true}
  features: vector
  support: feature_support
  weights: matrix
codelets:
  encode:
    type: learning.one_hot_features
    params: {states: 4}
    inputs: {state: state}
    outputs: {features: features, support: support}
  learner:
    type: learning.linear_q
    params: {alpha: 0.5, gamma: 0.9, actions: 2, init: zero}
    inputs: {features: features, support: support, reward: reward, action: action}
    outputs: {weights: weights}
)";

template <class T>
void put(mindgraph::Mind& mind, const char* name, T value) {
  auto& m = static_cast<mindgraph::MemoryOf<T>&>(mind.memory(name));
  m.value = value;
  m.touch();
}

}  // namespace

TEST_CASE("tabular: linear Q over one-hot features is the Q-learning table, bit for bit",
          "[learning][tabular]") {
  const std::string dir = loader_test::scratch_dir("tabular_q");
  const auto arch =
      mindgraph::load_architecture(loader_test::write_file(dir, "tabular.yaml", kTabularFile));
  auto mind = mindgraph::build_mind(arch, 3);
  mindgraph::CycleContext& ctx = mind->context();
  ctx.learning = ctx.exploring = true;
  mind->begin_episode();

  std::array<std::array<double, kTabularStates>, kTabularActions> table{};
  const double alpha = 0.5, gamma = 0.9;
  std::mt19937 walk(17);
  int s = 0;
  put<std::int64_t>(*mind, "state", s);
  mind->step();  // the learner records f(s0)
  for (int t = 0; t < 500; ++t) {
    const int a = static_cast<int>(walk() % kTabularActions);
    const int next = static_cast<int>(walk() % kTabularStates);
    const double r = static_cast<double>(static_cast<int>(walk() % 7)) - 3.0;
    put<std::int64_t>(*mind, "action", a);
    put<double>(*mind, "reward", r);
    put<std::int64_t>(*mind, "state", next);
    mind->step();
    const double best = std::max(table[0][next], table[1][next]);
    table[a][s] += alpha * (r + gamma * best - table[a][s]);
    s = next;
  }
  const auto& w =
      static_cast<const mindgraph::MemoryOf<mindgraph::Matrix>&>(mind->memory("weights")).value;
  REQUIRE(w.rows() == kTabularActions);
  REQUIRE(w.cols() == kTabularStates);
  for (int a = 0; a < kTabularActions; ++a)
    for (int st = 0; st < kTabularStates; ++st) {
      INFO("Q[" << a << "][" << st << "]");
      CHECK(w(a, st) == table[a][st]);
    }
  // A state outside 0 .. states - 1 names the codelet, the memory and the value.
  put<std::int64_t>(*mind, "state", 4);
  CHECK_THROWS_WITH(mind->step(), Catch::Contains("codelet 'encode'") &&
                                      Catch::Contains("memory 'state'") &&
                                      Catch::Contains("is 4, outside 0 .. 3"));
}
