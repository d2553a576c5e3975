// Every input in tests/fuzz/regression/ (inputs that once crashed, hung or tripped a
// sanitizer in a fuzzer, fixed since) replayed through the fuzzed entry points: the
// architecture loader (with a short run of what loads), the weight-file parser and, for
// regression/checkpoint/, the checkpoint reader.
#include <catch2/catch.hpp>

#include "../fuzz/fuzz_entry.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "robustness_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::robustness;

TEST_CASE("fuzz regression inputs are handled cleanly by both entry points", "[robustness][fuzz]") {
  const auto scratch = scratch_dir("fuzz_regressions");
  const auto archs = fuzz::scratch_architectures(MINDGRAPH_SOURCE_DIR, scratch / "arch");
  std::vector<fs::path> inputs;
  for (const char* sub : {"architecture", "weights"}) {
    const auto dir = source_path("tests/fuzz/regression") / sub;
    if (!fs::exists(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file() && entry.path().filename() != "README.md")
        inputs.push_back(entry.path());
  }
  std::sort(inputs.begin(), inputs.end());
  CHECK(inputs.size() > 0);
  for (const auto& input : inputs) {
    INFO(input.string());
    const std::string bytes = read_text(input);
    REQUIRE_NOTHROW(fuzz::architecture_one(bytes, archs));
    REQUIRE_NOTHROW(fuzz::weights_one(bytes, scratch / "weights.csv"));
  }
}

TEST_CASE("fuzz regression checkpoints are handled cleanly by the checkpoint reader",
          "[robustness][fuzz]") {
  const auto scratch = scratch_dir("fuzz_regressions_checkpoint");
  const Architecture arch = load_architecture(source_path("architectures/m1.yaml").string());
  std::size_t inputs = 0;
  for (const auto& entry : fs::directory_iterator(source_path("tests/fuzz/regression/checkpoint"))) {
    INFO(entry.path().string());
    REQUIRE_NOTHROW(fuzz::checkpoint_one(read_text(entry.path()), scratch / "input.ckpt", arch));
    ++inputs;
  }
  CHECK(inputs > 0);
}
