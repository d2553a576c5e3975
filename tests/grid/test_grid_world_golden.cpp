// The grid world's reader moved onto the framework's manifest checker (world_yaml.cpp):
// shipped architecture files still load to exactly the GridWorldConfig they gave before.
// tests/grid/golden/worlds.txt holds each file's world as the hand-written reader built
// it (every field, doubles in hex, then to_yaml, which run.json's world is made from);
// a difference here is a change of what a shipped experiment runs.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "mindgraph/architecture.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/grid/world_yaml.hpp"

namespace {

// The same text as the dump the golden file was made with.
std::string golden_text(const mindgraph::grid::GridWorldConfig& c) {
  std::string s =
      fmt::format("w {} h {} fov {:a} dist {} slip {:a} name '{}'\n", c.width, c.height,
                  c.field_of_view, static_cast<int>(c.distance), c.slip_probability, c.world_name);
  for (const auto& n : c.needs)
    s += fmt::format("need '{}' max {:a} min {:a} h {:a} decay {:a} '{}' init {}..{}\n", n.name,
                     n.max, n.min, n.homeostasis, n.decay, n.decay_name, n.initial_min,
                     n.initial_max);
  for (const auto& st : c.stations) {
    s += fmt::format("station '{}' {} {} {} {} r {:a} p {:a} need {}", st.name, st.x0, st.y0,
                     st.width, st.height, st.recharge, st.pleasure, st.need);
    for (const auto& w : st.closed) s += fmt::format(" closed {} {} {}", w.from, w.to, w.period);
    s += "\n";
  }
  return s + YAML::Dump(mindgraph::grid::to_yaml(c)) + "\n";
}

}  // namespace

TEST_CASE("grid world golden: shipped files load to the worlds they gave before",
          "[grid][world_manifest][golden]") {
  const std::string src = MINDGRAPH_SOURCE_DIR;
  std::ifstream in(src + "/tests/grid/golden/worlds.txt", std::ios::binary);
  REQUIRE(in);
  std::stringstream golden;
  golden << in.rdbuf();
  // Reference presets (m1, exp04, exp10), a published file, explicit stations with closed
  // windows, two needs, a 30 x 30 grid, slips, an agent of a shared world.
  std::string got;
  for (const char* file :
       {"architectures/m1.yaml", "architectures/experiments/exp04.yaml",
        "architectures/experiments/exp10.yaml", "architectures/published/exp05.yaml",
        "architectures/extensions/closed_stations.yaml", "architectures/extensions/two_drives.yaml",
        "architectures/extensions/grid30.yaml", "architectures/extensions/slippery.yaml",
        "architectures/multi_agent/exp05_b_closes.yaml"}) {
    INFO(file);
    const auto arch = mindgraph::load_architecture(src + "/" + file);
    const auto mind = mindgraph::build_mind(arch, 1);
    const auto* cfg = mind->find_service<mindgraph::grid::GridWorldConfig>();
    REQUIRE(cfg != nullptr);
    got += std::string("=== ") + file + "\n" + golden_text(*cfg);
  }
  CHECK(got == golden.str());
}
