// Boltzmann (softmax) action selection (action.boltzmann, learning::boltzmann): the draws
// follow exp(Q / temperature), one random number per choice; a temperature that is not above
// 0 is refused with its value; the selection trains M1 (architectures/cst/m1_boltzmann.yaml),
// the same seed gives the same weights, and its temperature can be fed by a memory.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/learning/exploration.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/random.hpp"

namespace {

std::string boltzmann_file() {
  return std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/cst/m1_boltzmann.yaml";
}

mindgraph::Matrix boltzmann_weights(std::vector<std::string> overrides = {}) {
  mindgraph::experiment::ExperimentOptions o;
  o.run_values = {
      {"episodes", "40"}, {"max_steps", "400"}, {"test_episodes", "2"}, {"test_max_steps", "300"}};
  o.overrides = std::move(overrides);
  mindgraph::experiment::Experiment e(boltzmann_file(), o);
  e.run();
  return dynamic_cast<mindgraph::experiment::GridProtocol&>(e.protocol()).bindings().weights->value;
}

}  // namespace

TEST_CASE("boltzmann: the draws follow exp(Q / temperature)", "[learning][boltzmann]") {
  const double q[3] = {0.0, 1.0, 2.0};
  for (const double temperature : {1.0, 0.5, 4.0}) {
    INFO("temperature " << temperature);
    mindgraph::Rng rng(11);
    int counts[3] = {0, 0, 0};
    constexpr int kDraws = 200000;
    for (int i = 0; i < kDraws; ++i)
      ++counts[mindgraph::learning::boltzmann(q, 3, temperature, rng)];
    double z = 0;
    for (const double v : q) z += std::exp(v / temperature);
    for (int a = 0; a < 3; ++a) {
      const double expected = std::exp(q[a] / temperature) / z;
      CHECK(std::fabs(static_cast<double>(counts[a]) / kDraws - expected) < 0.005);
    }
  }
}

TEST_CASE("boltzmann: one random number per choice, near-greedy when cold",
          "[learning][boltzmann]") {
  const double q[5] = {-3.0, 7.0, 2.0, 7.0 - 1e-3, 0.0};
  mindgraph::Rng a(5), b(5);
  for (int i = 0; i < 1000; ++i) {
    const int choice = mindgraph::learning::boltzmann(q, 5, 1e-6, a);
    CHECK(choice == 1);  // 1e-3 / 1e-6 apart: the second best has weight exp(-1000)
    (void)b.uniform();
  }
  CHECK(a.state() == b.state());
  // Huge values do not overflow: the maximum is subtracted first.
  const double big[2] = {1e300, -1e300};
  mindgraph::Rng c(1);
  CHECK(mindgraph::learning::boltzmann(big, 2, 1.0, c) == 0);
}

TEST_CASE("boltzmann: a temperature not above 0 is refused with its value",
          "[learning][boltzmann]") {
  const double q[2] = {0.0, 1.0};
  mindgraph::Rng rng(1);
  CHECK_THROWS_WITH(mindgraph::learning::boltzmann(q, 2, 0.0, rng),
                    Catch::Contains("temperature is 0") && Catch::Contains("above 0"));
  CHECK_THROWS_WITH(mindgraph::learning::boltzmann(q, 2, -1.0, rng),
                    Catch::Contains("temperature is -1"));
  // In a file (here an override), the parameter's range says so at load.
  const auto problems =
      mindgraph::validate_architecture(boltzmann_file(), {"codelets.select.params.temperature=0"});
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].where.file == "--set");
  CHECK_THAT(problems[0].str(),
             Catch::Contains("parameter 'temperature': expected a number >= 1e-09, found 0"));
}

TEST_CASE("boltzmann: M1 with softmax selection trains, same seed same weights",
          "[learning][boltzmann]") {
  const mindgraph::Matrix first = boltzmann_weights();
  CHECK(first == boltzmann_weights());
  // Another temperature is another run: the temperature is read.
  CHECK_FALSE(first == boltzmann_weights({"codelets.select.params.temperature=5"}));
  // Fed by a memory holding the same value: the same bits.
  CHECK(first == boltzmann_weights({"memories.temperature={type: double, initial: 0.5}",
                                    "codelets.select.params.temperature={memory: temperature}"}));
}
