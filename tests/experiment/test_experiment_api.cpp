// The experiment as a library: an Experiment advances by a cycle, an episode or a phase,
// tells its observers after each cycle, at each episode's end and each phase's end, stops
// cooperatively at an episode boundary and continues; every way of driving it gives the
// same bits.
#include <catch2/catch.hpp>

#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"

namespace ex = mindgraph::experiment;

namespace {
std::string exp_path(const char* name) {
  return std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/experiments/" + name;
}

ex::ExperimentOptions short_run() {
  ex::ExperimentOptions o;
  o.run_values = {{"episodes", "30"}, {"max_steps", "300"}, {"test_episodes", "3"},
                  {"test_max_steps", "400"}};
  return o;
}

const mindgraph::Matrix& weights_of(ex::Experiment& e) {
  return dynamic_cast<ex::GridProtocol&>(e.protocol()).bindings().weights->value;
}

struct Outcome {
  mindgraph::Matrix weights;
  std::vector<std::int64_t> train_steps, test_steps;
};

Outcome outcome_of(ex::Experiment& e) {
  auto& p = dynamic_cast<ex::GridProtocol&>(e.protocol());
  Outcome o;
  o.weights = weights_of(e);
  for (const auto& row : p.train_record().episodes) o.train_steps.push_back(row.steps);
  for (const auto& row : p.test_record().tests) o.test_steps.push_back(row.steps);
  return o;
}
}  // namespace

TEST_CASE("experiment: run(), run_episode() and step() give the same bits",
          "[experiment][api]") {
  for (const char* file : {"exp04.yaml", "exp10.yaml"}) {
    INFO(file);
    ex::Experiment whole(exp_path(file), short_run());
    REQUIRE(whole.run());
    CHECK(whole.done());

    ex::Experiment by_episode(exp_path(file), short_run());
    int episodes = 0;
    while (by_episode.run_episode()) ++episodes;
    CHECK(episodes == 33);

    ex::Experiment by_cycle(exp_path(file), short_run());
    std::int64_t steps = 0;
    while (!by_cycle.done()) {
      by_cycle.step();
      ++steps;
    }
    const Outcome a = outcome_of(whole), b = outcome_of(by_episode), c = outcome_of(by_cycle);
    CHECK(a.train_steps.size() == 30);
    CHECK(a.test_steps.size() == 3);
    CHECK(a.train_steps == b.train_steps);
    CHECK(a.train_steps == c.train_steps);
    CHECK(a.test_steps == c.test_steps);
    CHECK(a.weights == b.weights);  // exact: the same bits
    CHECK(a.weights == c.weights);
    std::int64_t total = 0;
    for (auto s : a.train_steps) total += s;
    for (auto s : a.test_steps) total += s;
    CHECK(steps == total);  // one cycle per step() (no empty phase here)
  }
}

TEST_CASE("experiment: observers see every cycle, episode and phase end, in order",
          "[experiment][api]") {
  ex::Experiment e(exp_path("exp06.yaml"), short_run());
  std::int64_t cycles = 0, episode_steps = 0;
  std::vector<ex::Phase> episode_phases, phases;
  std::vector<std::int64_t> indices;
  e.on_cycle([&](const mindgraph::Mind&) { ++cycles; });
  e.on_episode_end([&](const ex::EpisodeStats& s) {
    episode_steps += s.steps;
    episode_phases.push_back(s.phase);
    indices.push_back(s.episode);
  });
  e.on_phase_end([&](ex::Phase p) { phases.push_back(p); });
  CHECK(e.phase() == ex::Phase::Train);
  REQUIRE(e.run());
  CHECK(cycles == episode_steps);
  REQUIRE(episode_phases.size() == 33);
  CHECK(std::count(episode_phases.begin(), episode_phases.end(), ex::Phase::Train) == 30);
  CHECK(episode_phases.back() == ex::Phase::Test);
  CHECK(indices[0] == 0);
  CHECK(indices[29] == 29);
  CHECK(indices[30] == 0);  // test episodes count from 0
  CHECK(phases == std::vector<ex::Phase>{ex::Phase::Train, ex::Phase::Test});
  CHECK(e.phase() == ex::Phase::Done);
  CHECK_FALSE(e.run_episode());
  CHECK(e.step(10) == 0);
}

TEST_CASE("experiment: a stop asked by an observer takes effect at the episode boundary and "
          "the experiment continues where it stopped",
          "[experiment][api]") {
  ex::Experiment uninterrupted(exp_path("exp04.yaml"), short_run());
  REQUIRE(uninterrupted.run());

  ex::Experiment e(exp_path("exp04.yaml"), short_run());
  int seen = 0;
  e.on_episode_end([&](const ex::EpisodeStats&) {
    if (++seen == 7) e.request_stop();
  });
  CHECK_FALSE(e.run());
  CHECK(e.stop_requested());
  CHECK(e.phase() == ex::Phase::Train);
  CHECK(e.protocol().episodes_done() == 7);
  CHECK_FALSE(e.protocol().in_episode());
  CHECK_FALSE(e.run_phase());  // still stopped
  CHECK(e.protocol().episodes_done() == 7);
  e.clear_stop();
  REQUIRE(e.run());
  CHECK(outcome_of(e).weights == outcome_of(uninterrupted).weights);
  CHECK(outcome_of(e).test_steps == outcome_of(uninterrupted).test_steps);

  std::atomic<bool> flag{true};
  ex::Experiment f(exp_path("exp04.yaml"), short_run());
  f.stop_when(&flag);
  CHECK_FALSE(f.run());
  CHECK(f.protocol().episodes_done() == 0);
}

TEST_CASE("experiment: by-cycle state between steps", "[experiment][api]") {
  ex::Experiment e(exp_path("exp04.yaml"), short_run());
  CHECK_FALSE(e.protocol().in_episode());
  CHECK(e.step(5) == 5);
  CHECK(e.protocol().in_episode());
  CHECK(e.protocol().episode_step() == 5);
  CHECK(e.protocol().episodes_done() == 0);
  CHECK(e.protocol().episodes_planned() == 30);
  REQUIRE(e.run_episode());  // finishes the episode it is in
  CHECK(e.protocol().episodes_done() == 1);
  CHECK_FALSE(e.protocol().in_episode());
  CHECK(e.seed() == 42);
  ex::ExperimentOptions other = short_run();
  other.seed = 7;
  ex::Experiment g(exp_path("exp04.yaml"), other);
  CHECK(g.seed() == 7);
  CHECK(g.run_config().integer("seed") == 7);
}
