// Bad `world: {type: arena}` sections: each problem reported at its file:line:col with the
// reason (the manifest's checks: negative or NaN speeds and rates, rays of zero range; the
// world's own: a resource or the start inside an obstacle or outside the walls, obstacles
// that leave no room), and the CLI's exit 2 with nothing written. A need no resource feeds
// is a warning at its `fed_by`, naming the need and the kind: validate says ok (exit 0) and
// the run goes on, the need falling to the robot's death.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../agent/agent_helpers.hpp"
#include "../loader/loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/diagnostics.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;

namespace {

/// A file extending the arena base with `world` (YAML lines after `world:`), in a scratch
/// folder; the world section starts on line 3.
std::string arena_bad_file(const std::string& name, const std::string& world) {
  const fs::path dir = mindgraph::testing::scratch_dir("arena_bad_" + name);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "extends: "
                      << mindgraph::testing::source_path("architectures/arena/base.yaml")
                      << "\nworld:\n"
                      << world;
  return file.string();
}

/// Every diagnostic of the file, one per line.
std::string arena_problems(const std::string& file) {
  std::string all;
  for (const auto& d : mindgraph::validate_architecture(file)) all += d.str() + "\n";
  return all;
}

/// The warnings of the file's validation, one per line; `problems`: its errors' count.
std::string arena_warnings(const std::string& file, std::size_t& problems) {
  std::vector<mindgraph::Diagnostic> warnings;
  problems = mindgraph::validate_architecture(file, {}, {}, &warnings).size();
  std::string all;
  for (const auto& d : warnings) all += d.warning_str() + "\n";
  return all;
}

/// The world section of the unfed-needs cases: `hydration` is fed by `water`, which no
/// resource is (the base has two food patches), and `water`'s `fed_by` is its own name.
const char* const kUnfedNeeds =
    "  needs:\n"                                                                       // line 3
    "    - {name: energy, fed_by: food}\n"                                             // line 4
    "    - {name: hydration, fed_by: water, metabolism: 0.01, initial: [0.5, 0.5]}\n"  // 5
    "    - {name: water, initial: [0.9, 0.9]}\n";                                      // line 6

const char* const kHydrationWarning =
    "unfed.yaml:5:33: warning: at 'world.needs[1].fed_by': need 'hydration' has no resource "
    "that feeds it: no resource is of kind 'water' (its level only falls: the robot can only "
    "die of it); expected `fed_by` naming a resource kind: food";

}  // namespace

TEST_CASE("arena bad input: speeds, rates and ranges out of range, at their line and column",
          "[arena][bad-input]") {
  const std::string file =
      arena_bad_file("ranges",
                     "  robot: {speed: -0.1, turn_speed: .nan}\n"                // line 3
                     "  rays: {count: 8, range: 0}\n"                            // line 4
                     "  resources:\n"                                            // line 5
                     "    - {kind: food, at: [0.5, 0.5], rate: -1}\n"            // line 6
                     "  needs:\n"                                                // line 7
                     "    - {name: energy, fed_by: food, metabolism: -0.5}\n");  // line 8
  const std::string p = arena_problems(file);
  INFO(p);
  CHECK_THAT(p, Contains("ranges.yaml:3:18: error: at 'world.robot.speed': found -0.1; expected a "
                         "finite number >= 0"));
  CHECK_THAT(p, Contains("ranges.yaml:3:36: error: at 'world.robot.turn_speed': found '.nan'; "
                         "expected a finite number >= 0"));
  CHECK_THAT(
      p,
      Contains(
          "ranges.yaml:4:27: error: at 'world.rays.range': found 0; expected a positive number"));
  CHECK_THAT(p, Contains("ranges.yaml:6:42: error: at 'world.resources[0].rate': found -1"));
  CHECK_THAT(p, Contains("ranges.yaml:8:48: error: at 'world.needs[0].metabolism': found -0.5"));
}

TEST_CASE("arena bad input: resources and the start inside obstacles or outside the walls",
          "[arena][bad-input]") {
  const std::string file =
      arena_bad_file("places",
                     "  obstacles:\n"                                            // line 3
                     "    - {min: [0.4, 0.4], max: [0.6, 0.6]}\n"                // line 4
                     "    - {shape: circle, center: [0.2, 0.8], radius: 0.1}\n"  // line 5
                     "  robot: {start: [0.5, 0.55]}\n"                           // line 6
                     "  resources:\n"                                            // line 7
                     "    - {kind: food, at: [0.5, 0.5]}\n"                      // line 8
                     "    - {kind: food, at: [1.5, 0.5]}\n"                      // line 9
                     "    - {kind: food, at: [0.21, 0.79]}\n");                  // line 10
  const std::string p = arena_problems(file);
  INFO(p);
  CHECK_THAT(p, Contains("places.yaml:8:24: error: at 'world.resources[0].at': the resource "
                         "'food0' at [0.5, 0.5] is inside an obstacle"));
  CHECK_THAT(p, Contains("places.yaml:9:24: error: at 'world.resources[1].at': the resource "
                         "'food1' at [1.5, 0.5] is outside the walls [0, 1] x [0, 1]"));
  CHECK_THAT(p, Contains("places.yaml:10:24: error: at 'world.resources[2].at': the resource "
                         "'food2' at [0.21, 0.79] is inside an obstacle"));
  CHECK_THAT(p, Contains("places.yaml:6:18: error: at 'world.robot.start': the start [0.5, "
                         "0.55] is inside an obstacle"));
}

TEST_CASE("arena bad input: no free space, a bad rectangle (and an unfed need is no error)",
          "[arena][bad-input]") {
  const std::string file = arena_bad_file("room",
                                          "  obstacles:\n"                              // line 3
                                          "    - {min: [0, 0], max: [1, 0.5]}\n"        // line 4
                                          "    - {min: [0, 0.49], max: [1, 1]}\n"       // line 5
                                          "    - {min: [0.3, 0.3], max: [0.2, 0.4]}\n"  // line 6
                                          "  needs:\n"                                  // line 7
                                          "    - {name: energy, fed_by: food}\n"        // line 8
                                          "    - {name: hydration, fed_by: water}\n");  // line 9
  const std::string p = arena_problems(file);
  INFO(p);
  CHECK_THAT(p, Contains("room.yaml:4:5: error: at 'world.obstacles': the obstacles leave no "
                         "free space for the robot (radius 0.02) in the 1 x 1 arena"));
  CHECK_THAT(p, Contains("room.yaml:6:30: error: at 'world.obstacles[2].max': the rectangle's "
                         "max [0.2, 0.4] is not above its min [0.3, 0.3]"));
  // The need no resource feeds is a warning, not among the errors.
  CHECK_THAT(p, !Contains("hydration"));
  std::size_t errors = 0;
  CHECK_THAT(arena_warnings(file, errors),
             Contains("room.yaml:9:33: warning: at 'world.needs[1].fed_by': need 'hydration' "
                      "has no resource that feeds it: no resource is of kind 'water'"));
  CHECK(errors == 4);  // the two above, and the base's two food patches inside obstacles
}

TEST_CASE("arena: a need no resource feeds is a warning naming it, the kind and its place",
          "[arena][bad-input]") {
  const std::string file = arena_bad_file("unfed", kUnfedNeeds);
  std::size_t errors = 1;
  const std::string w = arena_warnings(file, errors);
  INFO(w);
  CHECK(errors == 0);  // the file is good
  CHECK_THAT(w, Contains(kHydrationWarning));
  // Without `fed_by` the kind is the need's name: the warning stands at the need.
  CHECK_THAT(w, Contains("unfed.yaml:6:7: warning: at 'world.needs[2]': need 'water' has no "
                         "resource that feeds it: no resource is of kind 'water'"));
  CHECK(std::count(w.begin(), w.end(), '\n') == 2);
  // It builds and runs: the unfed need's level only falls.
  const auto arch = mindgraph::load_architecture(file);
  std::vector<mindgraph::Diagnostic> warnings;
  const auto mind = mindgraph::build_mind(arch, 7, nullptr, warnings);
  REQUIRE(mind);
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0].where.line == 5);
  CHECK(warnings[0].where.column == 33);
  CHECK_THAT(warnings[0].warning_str(), EndsWith(kHydrationWarning));
}

#ifdef MINDGRAPH_CLI
TEST_CASE("arena bad input: the CLI exits 2 with the reason and writes nothing",
          "[arena][bad-input][cli]") {
  const std::string file = arena_bad_file("cli", "  rays: {range: 0}\n");
  const std::string dir = fs::path(file).parent_path().string();
  const std::string out = dir + "/out";
  const auto r = loader_test::run_command(loader_test::quote(MINDGRAPH_CLI) + " run " +
                                              loader_test::quote(file) + " --quiet --out " +
                                              loader_test::quote(out),
                                          dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(
      r.err,
      Contains("cli.yaml:3:17: error: at 'world.rays.range': found 0; expected a positive number"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("arena: validate and run print the unfed need's warning, exit 0, and the run goes on",
          "[arena][bad-input][cli]") {
  const std::string file = arena_bad_file("unfed", kUnfedNeeds);
  const std::string dir = fs::path(file).parent_path().string();
  const std::string cli = loader_test::quote(MINDGRAPH_CLI);
  const auto v = loader_test::run_command(cli + " validate " + loader_test::quote(file), dir);
  INFO(v.err);
  CHECK(v.exit_code == 0);
  CHECK(v.out == file + ": ok (2 warnings)\n");
  CHECK_THAT(v.err, Contains(kHydrationWarning));
  CHECK_THAT(v.err, Contains("unfed.yaml:6:7: warning: at 'world.needs[2]': need 'water'"));
  CHECK_THAT(v.err, !Contains("error"));

  const std::string out = dir + "/out";
  const auto r = loader_test::run_command(cli + " run " + loader_test::quote(file) +
                                              " --episodes 5 --test-episodes 2 --quiet --out " +
                                              loader_test::quote(out),
                                          dir);
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Contains(kHydrationWarning));
  CHECK_THAT(r.out, Contains("unfed seed 42: 250 train steps"));  // 5 episodes of 50 steps
  const std::string run_json = mindgraph::testing::read_text(fs::path(out) / "run.json");
  CHECK_THAT(run_json, Contains("\"completed\": true"));
  // Every episode ends in the death the unfed need brings: hydration falls 0.01 a step from
  // 0.5, so each lasts 50 steps (energy and water would last 150 and more).
  std::ifstream train(fs::path(out) / "train.csv");
  std::string header, row;
  REQUIRE(std::getline(train, header));
  CHECK(header.rfind("episode,steps,reward,discounted_reward,epsilon,died,truncated,", 0) == 0);
  int rows = 0;
  while (std::getline(train, row)) {
    ++rows;
    std::vector<std::string> cells;
    std::stringstream line(row);
    for (std::string c; std::getline(line, c, ',');) cells.push_back(c);
    REQUIRE(cells.size() > 6);
    INFO(row);
    CHECK(cells[1] == "50");
    CHECK(cells[5] == "1");  // died
  }
  CHECK(rows == 5);
}
#endif
