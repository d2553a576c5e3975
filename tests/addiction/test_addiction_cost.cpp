// The addiction-at-a-cost experiment (docs/extensions.md section 7): in
// m2_addiction_cost.yaml the drug station A feeds nothing (each step in it costs the whole
// decay) while its liking sensitises and the other stations' pleasure falls; its control,
// m2_addiction_cost_control.yaml, is the same world and file with kappa held at 1. These
// are the premises the measured comparison rests on, checked on the built minds.
#include <catch2/catch.hpp>
#include <cmath>

#include "../agent/agent_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

using namespace mindgraph;

namespace {

// A mind from the file, its action written by the test: no selection, learning or
// exploration.
struct Driven {
  std::unique_ptr<Mind> mind;
  const grid::GridWorldConfig* world = nullptr;
  grid::GridState* state = nullptr;
  explicit Driven(const std::string& file) {
    mind = build_mind(load_architecture(testing::source_path(file)), 1);
    world = mind->find_service<grid::GridWorldConfig>();
    state = &mind->memory("world").mutable_ref<grid::GridState>();
    mind->codelet("select").set_enabled(false);
    mind->context().learning = false;
    mind->context().exploring = false;
  }
  void start_in(const char* station, double energy) {
    for (const auto& s : world->stations)
      if (s.name == station) {
        mind->begin_episode();
        grid::place(*world, *state, s.x0, s.y0, {energy, 0, 0, 0});
        mind->memory("world").touch();
        mind->settle(mind->memory("world"));
        return;
      }
    FAIL("no station " << station);
  }
  void stop() {
    mind->memory("action").mutable_ref<std::int64_t>() = 0;
    mind->step();
  }
  double liking() const { return mind->memory("liking").get<double>(); }
};

}  // namespace

TEST_CASE("addiction cost: the drug station feeds nothing, so staying there drains energy",
          "[addiction]") {
  for (const char* file : {"architectures/extensions/m2_addiction_cost.yaml",
                           "architectures/extensions/m2_addiction_cost_control.yaml"}) {
    INFO(file);
    Driven d(file);
    REQUIRE(d.world->stations.size() == 4);
    CHECK(d.world->stations[0].name == "A");
    CHECK(d.world->stations[0].recharge == 0.0);
    CHECK(d.world->stations[0].pleasure == 1.0);
    CHECK(d.world->stations[1].recharge == 4.0);  // B, the food, one empty cell right of A
    CHECK(d.world->stations[1].x0 == d.world->stations[0].x0 + 3);
    CHECK(d.world->stations[1].y0 == d.world->stations[0].y0);
    d.start_in("A", 30);
    for (int k = 0; k < 10; ++k) d.stop();
    CHECK(d.state->station == 0);
    CHECK(d.state->level[0] == Approx(20.0));  // 10 steps of decay 1, nothing back
  }
}

TEST_CASE("addiction cost: the sensitised agent's drug grows and B's pleasure falls, the "
    "control's stay fixed",
    "[addiction]") {
  Driven drug("architectures/extensions/m2_addiction_cost.yaml");
  drug.start_in("A", 50);
  drug.stop();
  CHECK(drug.liking() == 1.0);  // kappa 1 before the first consumption
  for (int k = 0; k < 40; ++k) drug.stop();
  const double kappa = drug.mind->memory("kappa").get<double>();
  CHECK(kappa == Approx(8.0 - 7.0 * std::pow(1.0 - 0.005, 41)));
  // L_A x kappa before the 41st step's update: 40 steps of sensitisation.
  CHECK(drug.liking() == Approx(8.0 - 7.0 * std::pow(1.0 - 0.005, 40)));
  CHECK(kappa > 1.1);
  drug.start_in("B", 40);  // a new episode: reset: never, the sensitisation stays
  drug.stop();
  CHECK(drug.liking() == Approx(2.0 - (kappa - 1.0)));  // withdrawal in the food station

  Driven control("architectures/extensions/m2_addiction_cost_control.yaml");
  control.start_in("A", 50);
  for (int k = 0; k < 41; ++k) control.stop();
  CHECK(control.liking() == 1.0);
  CHECK(control.mind->memory("kappa").get<double>() == 1.0);
  control.start_in("B", 40);
  control.stop();
  CHECK(control.liking() == 2.0);
}
