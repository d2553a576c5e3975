// An index into the weights that comes from a memory is checked where it is used: the linear
// Q learner's `action` wired to an int memory of the file with a value outside the weights'
// rows (99, -1, 5 for 5 actions) is an input error (exit 2) naming the codelet, the port, the
// memory, the value and the cycle, never a write out of bounds (it was a SIGSEGV or a heap
// abort, issue 26 item 1).
#include <catch2/catch.hpp>
#include <fstream>

#include "robustness_helpers.hpp"

using namespace mindgraph::robustness;

TEST_CASE("action range: a learner's action outside the weights' rows is exit 2, not a crash",
          "[robustness][action_range][fault]") {
  for (const char* value : {"99", "-1", "5"}) {
    INFO("initial: " << value);
    const auto dir = scratch_dir(std::string("action_range_") + (value[0] == '-' ? "m1" : value));
    const auto file = dir / "stuck_action.yaml";
    std::ofstream(file) << "extends: " << source_path("architectures/m1.yaml").string()
                        << "\nmemories:\n  stuck: {type: int, initial: " << value
                        << "}\ncodelets:\n  learner:\n    inputs: {action: stuck}\n";
    const auto r =
        run_mindgraph({"run", file.string(), "--episodes", "2", "--max-steps", "20",
                       "--test-episodes", "0", "--out", (dir / "run").string(), "--quiet"},
                      dir / "log.txt");
    INFO(r.output);
    CHECK(r.code == 2);
    CHECK(r.output.find("codelet 'learner'") != std::string::npos);
    CHECK(r.output.find("input 'action' (memory 'stuck') is " + std::string(value)) !=
          std::string::npos);
    CHECK(r.output.find("cycle") != std::string::npos);
    CHECK(r.output.find("internal error") == std::string::npos);
  }
}
