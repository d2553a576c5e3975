// Numbers: no conversion out of range while parsing (a whole number too large for an
// integer is an error, never a wrapped or undefined value), and messages that show the
// value as written in the file, at its own line and column.
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/codelet_config.hpp"
#include "mindgraph/mind.hpp"

using namespace loader_test;

namespace {
// test.add: count is an int in [0, 100], alpha a number in [0, 1], weights numbers in
// [-10, 10] (tests/plugins/test_types.inc).
std::string with_params(const std::string& params) {
  return R"(name: numbers
memories:
  a: {type: double, initial: 1}
  b: {type: double, initial: 2}
  s: double
codelets:
  add:
    type: test.add
    inputs: {a: a, b: b}
    outputs: {sum: s}
    params:
)" + params;
}
}  // namespace

TEST_CASE("numbers: an integer parameter out of int64's range is an error, as written",
          "[loader][numbers]") {
  const std::string dir = scratch_dir("numbers_int");
  struct Case {
    std::string written;
    std::string found;
  };
  for (const Case& c : std::vector<Case>{{"1e30", "found 1e30"},
                                         {"-1e30", "found -1e30"},
                                         {"99999999999999999999", "found 99999999999999999999"},
                                         {"9223372036854775808", "found 9223372036854775808"},
                                         {"1.0e19", "found 1.0e19"},
                                         {"101", "found 101"},
                                         {"2.50", "found 2.50"}}) {
    INFO(c.written);
    const std::string file =
        write_file(dir, "a.yaml", with_params("      count: " + c.written + "\n"));
    const auto ds = mindgraph::validate_architecture(file);
    INFO(all_text(ds));
    REQUIRE(ds.size() == 1);
    CHECK(find_problem(ds, file, 12, {"parameter 'count'", "an int in [0, 100]", c.found}));
    CHECK(ds[0].where.column == 14);
  }
  // In range, written as a double: fine.
  CHECK(mindgraph::validate_architecture(write_file(dir, "ok.yaml", with_params("      count: 1e1\n")))
            .empty());
}

TEST_CASE("numbers: doubles and list items are shown as written, at the item",
          "[loader][numbers]") {
  const std::string dir = scratch_dir("numbers_double");
  auto file = write_file(dir, "a.yaml", with_params("      alpha: 1.50e0\n"));
  auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 12, {"parameter 'alpha'", "[0, 1]", "found 1.50e0"}));
  // The bad item of a list: its own column, its index, its text.
  file = write_file(dir, "b.yaml", with_params("      weights: [1, 2.5e1, 3]\n"));
  ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  REQUIRE(ds.size() == 1);
  CHECK(find_problem(ds, file, 12, {"parameter 'weights'", "item 1", "[-10, 10]", "found 2.5e1"}));
  CHECK(ds[0].where.column == 20);  // "      weights: [1, 2.5e1": 2.5e1 starts at column 20
  CHECK(ds[0].where.yaml_path == "codelets.add.params.weights[1]");
  file = write_file(dir, "c.yaml", with_params("      weights: [1, .nan]\n"));
  ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 12, {"item 1", "finite", "found .nan"}));
  // A string where a number is expected: quoted as written.
  file = write_file(dir, "d.yaml", with_params("      alpha: 0.5x\n"));
  ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 12, {"parameter 'alpha'", "found '0.5x'"}));
}

TEST_CASE("numbers: an int64 parameter beyond an int is refused by the codelet, not wrapped",
          "[loader][numbers]") {
  // CodeletConfig::param<int> of a value the manifest does not bound.
  mindgraph::Manifest manifest("test.number.int", "");
  manifest.param_int("n", 0, "unbounded");
  mindgraph::Mind mind(1);
  mindgraph::CodeletConfig config(mind, "c", manifest);
  config.params_["n"] = std::int64_t{5000000000};
  try {
    (void)config.param<int>("n");
    FAIL("expected std::out_of_range");
  } catch (const std::out_of_range& e) {
    CHECK(std::string(e.what()) ==
          "parameter 'n' is 5000000000, beyond what this codelet takes (an int in "
          "[-2147483648, 2147483647])");
  }
  config.params_["n"] = std::int64_t{-7};
  CHECK(config.param<int>("n") == -7);
}

TEST_CASE("numbers: the grid world refuses need ranges it cannot draw integers from",
          "[loader][numbers]") {
  const std::string dir = scratch_dir("numbers_world");
  const std::string file = write_file(dir, "w.yaml", R"(name: w
world:
  type: grid
  needs:
    - {name: energy, max: 1e300, min: 0, homeostasis: 30, decay: slow}
)");
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 5, {"initial", "1e300"}));
}
