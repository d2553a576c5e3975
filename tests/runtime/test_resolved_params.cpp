// The parameters a codelet was built with (checked, defaults filled in) stay on its node
// and are read from there; the codelet that writes a memory is found from the memory.
#include <catch2/catch.hpp>

#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/mind.hpp"

using namespace mindgraph;

namespace {
const std::string kM1 = std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/m1.yaml";
}

TEST_CASE("resolved parameters: defaults filled in, read off the node", "[runtime][params]") {
  auto mind = build_mind(load_architecture(kM1), 1);
  const CodeletNode* learner = mind->writer_of(mind->memory("weights"));
  REQUIRE(learner != nullptr);
  CHECK(learner->codelet->name() == "learner");
  CHECK(learner->param<double>("gamma") == 0.9);
  CHECK(learner->param<int>("actions") == 5);  // not in m1.yaml: the manifest's default
  CHECK(learner->param<std::string>("init") == "paper");
  CHECK_THROWS_WITH(learner->param<double>("beta"),
                    Catch::Matchers::Contains("has no parameter 'beta'"));
  CHECK(learner->port("features") == &mind->memory("features"));
  CHECK(learner->port("td_error") == nullptr);
  const CodeletNode* select = mind->writer_of(mind->memory("action"));
  REQUIRE(select != nullptr);
  CHECK(select->param<int>("decay_episodes") == 0);
  CHECK(mind->node_of(*learner->codelet) == learner);
  CHECK(mind->writer_of(mind->memory("world")) != nullptr);  // the motor
}

TEST_CASE("resolved parameters: the protocol's gamma is the learner's", "[runtime][params]") {
  const Architecture half = load_architecture(kM1, {"codelets.learner.params.gamma=0.5"});
  auto mind = build_mind(half, 1);
  CHECK(experiment::resolve_bindings(*mind, half).gamma == 0.5);
  const Architecture plain = load_architecture(kM1);
  auto m = build_mind(plain, 1);
  CHECK(experiment::resolve_bindings(*m, plain).gamma == 0.9);
}
