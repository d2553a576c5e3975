// Names that become paths or CSV headers are safe names (mindgraph/safe_name.hpp), checked
// when the file is loaded: the architecture's `name:` (the results folder results/NAME),
// or the file's stem when there is none; station and need names (CSV columns). Each
// refusal names the file, the line and what is wrong with the name.
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/safe_name.hpp"

using namespace loader_test;

TEST_CASE("safe names: the rule and its messages", "[loader][names]") {
  for (const char* ok : {"EXP10", "m1", "a.b", "my-run_2", "x"})
    CHECK(mindgraph::is_safe_name(ok));
  CHECK(mindgraph::is_safe_name(std::string(64, 'a')));
  CHECK(mindgraph::safe_name_problem("") == "is empty");
  CHECK(mindgraph::safe_name_problem(std::string(65, 'a')) ==
        "is 65 characters long (at most 64)");
  CHECK(mindgraph::safe_name_problem(".hidden") == "starts with '.'");
  CHECK(mindgraph::safe_name_problem("../../x") == "starts with '.'");
  CHECK(mindgraph::safe_name_problem("a/b") == "contains '/' (character 2)");
  CHECK(mindgraph::safe_name_problem("a,b") == "contains ',' (character 2)");
  CHECK(mindgraph::safe_name_problem("a b") == "contains a space (character 2)");
  CHECK(mindgraph::safe_name_problem("ab\n") == "contains byte 0x0a (character 3)");
  CHECK(mindgraph::safe_name_problem("caf\xc3\xa9") == "contains byte 0xc3 (character 4)");
  CHECK(mindgraph::quoted_name("a\nb") == "'a\\x0ab'");
  CHECK(mindgraph::quoted_name(std::string(100, 'x')) == "'" + std::string(80, 'x') + "...'");
}

TEST_CASE("safe names: an architecture's name: that would be a path is refused",
          "[loader][names]") {
  const std::string dir = scratch_dir("names_arch");
  struct Case {
    std::string yaml;
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {"../../x", {"name '../../x' starts with '.'", "results folder", "1 to 64 letters"}},
      {"a/b", {"name 'a/b' contains '/' (character 2)"}},
      {"\"two\\nlines\"", {"name 'two\\x0alines' contains byte 0x0a (character 4)"}},
      {std::string(300, 'n'), {"is 300 characters long (at most 64)"}},
      {"\"a,b\"", {"contains ',' (character 2)"}},
      {"\"\"", {"name '' is empty"}},
  };
  for (const Case& c : cases) {
    INFO(c.yaml);
    const std::string file = write_file(dir, "a.yaml", "model: M\nname: " + c.yaml + "\n");
    const auto ds = mindgraph::validate_architecture(file);
    INFO(all_text(ds));
    CHECK(find_problem(ds, file, 2, c.words));
    CHECK_THROWS_AS(mindgraph::load_architecture(file), mindgraph::InputError);
  }
  // Through --set: at the command line.
  const std::string good = write_file(dir, "good.yaml", "name: fine\n");
  CHECK(mindgraph::validate_architecture(good).empty());
  const auto ds = mindgraph::validate_architecture(good, {"name=../escape"});
  INFO(all_text(ds));
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].where.file == "--set");
  CHECK(ds[0].str().find("starts with '.'") != std::string::npos);
}

TEST_CASE("safe names: without name:, the file's stem must be a safe name",
          "[loader][names]") {
  const std::string dir = scratch_dir("names_stem");
  const std::string bad = write_file(dir, "my run.yaml", "model: M\n");
  const auto ds = mindgraph::validate_architecture(bad);
  INFO(all_text(ds));
  CHECK(find_problem(ds, bad, 0, {"no name:", "'my run'", "contains a space", "name: NAME"}));
  // A name: fixes it; a safe stem needs none.
  CHECK(mindgraph::validate_architecture(write_file(dir, "my run2.yaml", "name: ok\n")).empty());
  CHECK(mindgraph::validate_architecture(write_file(dir, "stem-ok.yaml", "model: M\n")).empty());
}

TEST_CASE("safe names: station and need names head CSV columns", "[loader][names]") {
  const std::string dir = scratch_dir("names_world");
  const std::string file = write_file(dir, "w.yaml", R"(name: w
world:
  type: grid
  needs:
    - {name: "energy,level", max: 50, min: 0, homeostasis: 30, decay: slow}
  stations:
    - {name: A, corner: [4, 2], recharge: 3}
    - {name: "B\nC", corner: [9, 5], recharge: 3}
    - {name: .dot, corner: [1, 9], recharge: 3}
)");
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 5, {"need name 'energy,level' contains ','", "CSV"}));
  CHECK(find_problem(ds, file, 8, {"station name 'B\\x0aC' contains byte 0x0a"}));
  CHECK(find_problem(ds, file, 9, {"station name '.dot' starts with '.'"}));
}
