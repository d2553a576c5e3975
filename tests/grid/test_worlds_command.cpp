// `mindgraph worlds`: the registered world types with their manifests (text, --json for
// tools, --markdown for the catalogue); docs/worlds.md is that catalogue.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../loader/loader_helpers.hpp"

using namespace loader_test;
using Catch::Matchers::Contains;

#ifdef MINDGRAPH_CLI
TEST_CASE("worlds: the command lists the world types, their keys and services",
          "[grid][world_manifest][cli]") {
  const std::string dir = scratch_dir("worlds_cli");
  auto r = run_command(quote(MINDGRAPH_CLI) + " worlds", dir);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("grid\n") && Contains("world.stations[].closed[].period: int") &&
                        Contains("world.metabolism: number or name") &&
                        Contains("service grid world: mindgraph::grid::GridWorldConfig") &&
                        Contains("used by:"));
  r = run_command(quote(MINDGRAPH_CLI) + " worlds --json grid", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j.size() == 1);
  CHECK(j[0]["name"] == "grid");
  CHECK(j[0]["checked"] == true);
  const auto& keys = j[0]["keys"];
  const auto key = [&](const std::string& name) {
    for (const auto& k : keys)
      if (k["name"] == name) return k;
    return nlohmann::json();
  };
  CHECK(key("slip_probability")["min"] == 0);
  CHECK(key("slip_probability")["max"] == 1);
  CHECK(key("size")["default"] == nlohmann::json::array({20, 20}));
  CHECK(key("metabolism")["names"]["slow"] == 0.1);
  CHECK(key("needs")["max_items"] == 4);
  CHECK(key("stations")["keys"][1]["name"] == "corner");
  CHECK(key("stations")["keys"][1]["required"] == true);
  CHECK(j[0]["services"][0]["cpp_type"] == "mindgraph::grid::GridWorldConfig");
  CHECK_FALSE(j[0]["services"][0]["used_by"].empty());
  r = run_command(quote(MINDGRAPH_CLI) + " worlds gird", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("unknown world type 'gird'") && Contains("did you mean 'grid'?"));
  const std::string md = dir + "/worlds.md";
  r = run_command(quote(MINDGRAPH_CLI) + " worlds --markdown -o " + quote(md), dir);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(md, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  CHECK_THAT(text.str(), Contains("## `grid`") && Contains("#### `world.stations[].closed[]`") &&
                             Contains("| `corner` | list of int | required |"));
}

TEST_CASE("worlds: docs/worlds.md is the catalogue the program's manifests give",
          "[grid][world_manifest][docs]") {
  // Regenerate with: mindgraph worlds --markdown -o docs/worlds.md. (The program's, not
  // this test program's: the loader tests register a world type of their own.)
  const std::string dir = scratch_dir("worlds_doc");
  const auto r = run_command(quote(MINDGRAPH_CLI) + " worlds --markdown", dir);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(std::string(MINDGRAPH_SOURCE_DIR) + "/docs/worlds.md", std::ios::binary);
  std::stringstream committed;
  committed << in.rdbuf();
  CHECK(committed.str() == r.out);
}
#endif
