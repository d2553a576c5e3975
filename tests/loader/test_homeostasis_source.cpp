// Homeostasis has one source, the world's need: the drive reads it from there (so `--set
// world.energy.homeostasis=25` moves the drive and the test phase's start together), and a
// `homeostasis` parameter on the drive is a check that must agree with it, else a load-time
// error at the parameter's file, line and column.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/fused_loop.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

using namespace mindgraph;
using namespace loader_test;

namespace {

const std::string kM1 = std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/m1.yaml";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// m1.yaml with `params: {homeostasis: VALUE}` on its drive; returns the file's path.
std::string m1_with_drive_param(const std::string& dir, const std::string& value,
                                std::string* text_out = nullptr) {
  std::string text = read_text(kM1);
  const std::string anchor = "    type: drive.homeostatic";
  const auto at = text.find(anchor);
  REQUIRE(at != std::string::npos);
  const auto eol = text.find('\n', at);
  text.insert(eol + 1, "    params: {homeostasis: " + value + "}\n");
  if (text_out) *text_out = text;
  return write_file(dir, "m1_drive.yaml", text);
}

double drive_at(Mind& mind, double energy) {
  auto& state = mind.memory("world").mutable_ref<grid::GridState>();
  const auto& world = *mind.find_service<grid::GridWorldConfig>();
  grid::place(world, state, 3, 3, {energy, 0, 0, 0});
  mind.memory("world").touch();
  mind.settle(mind.memory("world"));
  return mind.memory("drive").get<double>();
}

}  // namespace

TEST_CASE("homeostasis: the drive takes the world's need's", "[loader][homeostasis]") {
  auto mind = build_mind(load_architecture(kM1), 1);
  CHECK(drive_at(*mind, 40) == 10);

  const Architecture moved = load_architecture(kM1, {"world.energy.homeostasis=25"});
  auto m25 = build_mind(moved, 1);
  CHECK(drive_at(*m25, 40) == 15);
  // The test phase starts "at homeostasis" from the same need, and so does the fused loop.
  const auto& world = *m25->find_service<grid::GridWorldConfig>();
  grid::GridState s;
  grid::place_at_homeostasis(world, s, 0, 0);
  CHECK(s.energy() == 25);
  CHECK(experiment::fused_config_from(*m25).world.needs[0].homeostasis == 25);
}

TEST_CASE("homeostasis: a drive parameter that disagrees is a load error at its place",
          "[loader][homeostasis]") {
  const std::string dir = scratch_dir("homeostasis_disagrees");
  std::string text;
  const std::string file = m1_with_drive_param(dir, "25", &text);
  const auto problems = validate_architecture(file);
  const Diagnostic* d =
      find_problem(problems, file, line_of(text, "homeostasis: 25"),
                   {"survival_drive", "homeostasis", "25 disagrees", "'energy', 30"});
  INFO(all_text(problems));
  REQUIRE(d != nullptr);
  // The column of the value: "    params: {homeostasis: 25}" has it at 27 (1-based).
  CHECK(d->where.column == 27);
  CHECK_THROWS_AS(build_mind(load_architecture(file), 1), InputError);

  // Moved in the world too, both say the same again.
  CHECK(validate_architecture(file, {"world.energy.homeostasis=25"}).empty());
}

TEST_CASE("homeostasis: a drive parameter that agrees is accepted", "[loader][homeostasis]") {
  const std::string dir = scratch_dir("homeostasis_agrees");
  const std::string file = m1_with_drive_param(dir, "30");
  INFO(all_text(validate_architecture(file)));
  CHECK(validate_architecture(file).empty());
  auto mind = build_mind(load_architecture(file), 1);
  CHECK(drive_at(*mind, 31) == 1);
  // An optional parameter that was given is among the resolved ones; left out, it is not.
  const Memory& drive = mind->memory("drive");
  CHECK(mind->writer_of(drive)->param<double>("homeostasis") == 30);
  auto plain = build_mind(load_architecture(kM1), 1);
  CHECK_FALSE(plain->writer_of(plain->memory("drive"))->has_param("homeostasis"));
}
