// The architecture's picture (issue 30, item 2), shared by `mindgraph graph` and the live
// page: a codelet whose type a child file swaps stays in its parent's group (M2's reward
// codelet, not "(no group)"); a parameter bound to a memory (`alpha: {memory:
// learning_rate}`) is an edge, its memory no "unread output"; the page's layout comes from
// Graphviz's dot with every node placed and no two nodes overlapping.
#include <catch2/catch.hpp>

#include "../agent/agent_helpers.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/live/describe.hpp"
#include "mindgraph/live/graph_dot.hpp"
#include "mindgraph/mind.hpp"

namespace ex = mindgraph::experiment;
namespace live = mindgraph::live;

namespace {
ex::ExperimentOptions layout_run() {
  ex::ExperimentOptions o;
  o.run_values = {{"episodes", "1"}, {"max_steps", "10"}};
  return o;
}
}  // namespace

TEST_CASE("a codelet whose type a child file swaps keeps its parent's group in the pictures",
          "[live][graph]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"), layout_run());
  const auto& nodes = exp.mind().nodes();
  const auto reward = std::find_if(nodes.begin(), nodes.end(), [](const mindgraph::CodeletNode& n) {
    return n.codelet->name() == "reward";
  });
  REQUIRE(reward != nodes.end());
  CHECK(reward->wiring.groups.empty());  // the mind as loaded: the swap replaced it whole
  CHECK(live::display_groups(exp.architecture(), *reward) == std::vector<std::string>{"reward"});
  const std::string dot = live::readable_dot(exp.mind(), exp.architecture(), "");
  const auto cluster = dot.find("subgraph \"cluster_reward\"");
  REQUIRE(cluster != std::string::npos);
  CHECK(dot.find("\"c:reward\" [label=\"10. reward", cluster) < dot.find("  }\n", cluster));
  const nlohmann::ordered_json arch = live::describe(exp, false);
  bool found = false;
  for (const auto& c : arch["codelets"])
    if (c["name"] == "reward") {
      found = true;
      CHECK(c["role"] == "reward");
    }
  CHECK(found);
  for (const auto& r : arch["roles"]) CHECK(r["role"] != "");
}

TEST_CASE("a parameter bound to a memory is an edge of the picture", "[live][graph]") {
  ex::Experiment exp(
      mindgraph::testing::source_path("architectures/extensions/m2_distress_learning.yaml"),
      layout_run());
  const std::string dot = live::readable_dot(exp.mind(), exp.architecture(), "");
  CHECK_THAT(dot,
             Catch::Contains("\"m:learning_rate\" -> \"c:learner\" [label=\"alpha (parameter)\""));
  const auto node = dot.find("\"m:learning_rate\" [label=");
  REQUIRE(node != std::string::npos);
  const std::string line = dot.substr(node, dot.find('\n', node) - node);
  CHECK_THAT(line, !Catch::Contains("unread output"));
  CHECK_THAT(dot, Catch::Contains("purple, a parameter fed by a memory"));
}

TEST_CASE("the page's graph is laid out by dot: every node placed, none over another",
          "[live][graph]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"), layout_run());
  const nlohmann::ordered_json arch = live::describe(exp);
  // Graphviz is installed where the page is tested (.ci/install-deps.sh): no layout is a
  // failure here, with dot's reason.
  INFO(arch.value("layout_error", std::string()));
  REQUIRE(arch["layout"].is_object());
  const auto& layout = arch["layout"];
  const auto& nodes = layout["nodes"];
  for (const auto& c : arch["codelets"]) CHECK(nodes.contains("c:" + c["name"].get<std::string>()));
  for (const auto& m : arch["memories"]) CHECK(nodes.contains("m:" + m["name"].get<std::string>()));
  std::vector<std::array<double, 4>> boxes;
  for (auto it = nodes.begin(); it != nodes.end(); ++it) {
    const auto& n = it.value();
    const double x = n["x"], y = n["y"], w = n["w"], h = n["h"];
    CHECK(x >= -1);
    CHECK(y >= -1);
    CHECK(x + w <= layout["width"].get<double>() + 1);
    CHECK(y + h <= layout["height"].get<double>() + 1);
    boxes.push_back({x, y, x + w, y + h});
  }
  int overlaps = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t k = i + 1; k < boxes.size(); ++k)
      if (boxes[i][0] < boxes[k][2] - 1 && boxes[k][0] < boxes[i][2] - 1 &&
          boxes[i][1] < boxes[k][3] - 1 && boxes[k][1] < boxes[i][3] - 1)
        ++overlaps;
  CHECK(overlaps == 0);
  CHECK(layout["edges"].size() == arch["edges"].size());
  CHECK(layout["clusters"].size() >= 8);  // action ... liking, reward
  for (const auto& e : layout["edges"]) {
    CHECK_THAT(e["path"].get<std::string>(), Catch::StartsWith("M"));
    CHECK(nodes.contains(e["from"].get<std::string>()));
    CHECK(nodes.contains(e["to"].get<std::string>()));
  }
}
