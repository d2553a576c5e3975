// CST's codelet groups and memory groups.
#include <catch2/catch.hpp>

#include "mindgraph/mind.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;

TEST_CASE("codelets join groups from their wiring or later", "[groups]") {
  Mind mind;
  mind.create_memory<double>("a");
  mind.create_memory<double>("b");
  auto& c1 = mind.add<rt::Counter>("c1", Wiring{}.out("out", "a").group("sensing").group("all"));
  auto& c2 = mind.add<rt::Counter>("c2", Wiring{}.out("out", "b").group("all"));
  mind.add_to_group("motor", c2);
  mind.add_to_group("all", c1);  // already there: no duplicate
  CHECK(mind.codelet_group("sensing") == std::vector<Codelet*>{&c1});
  CHECK(mind.codelet_group("all") == std::vector<Codelet*>{&c1, &c2});
  CHECK(mind.codelet_group("motor") == std::vector<Codelet*>{&c2});
  CHECK(mind.codelet_group("none").empty());
  // A group is a handle for switching a part of the mind.
  for (Codelet* c : mind.codelet_group("all")) c->set_enabled(false);
  mind.step();
  CHECK(c1.run_count() == 0);
}

TEST_CASE("memories join groups", "[groups]") {
  Mind mind;
  auto& a = mind.create_memory<double>("a");
  auto& b = mind.create_memory<Vector>("b");
  mind.add_to_group("state", a);
  mind.add_to_group("state", b);
  mind.add_to_group("state", a);
  CHECK(mind.memory_group("state") == std::vector<Memory*>{&a, &b});
  CHECK(mind.memory_group("nothing").empty());
}
