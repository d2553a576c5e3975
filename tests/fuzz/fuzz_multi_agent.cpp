// libFuzzer target: multi-agent experiment text -> what `mindgraph validate` and `mindgraph
// run` do with it (validate_architecture; the Experiment: the file, its agents, their
// `extends:` files, every agent's mind; a few hundred steps of the run), fuzz_entry.hpp.
// The input is written into a copy of architectures/multi_agent/, beside the agent files
// the seeds extend. Build and run: .ci/fuzz.sh, or docs/robustness.md ("Fuzzing").
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_entry.hpp"
#include "mindgraph/experiment/standard_library.hpp"

namespace {
std::filesystem::path g_dir;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static mindgraph::experiment::StandardRegistry registry;  // the CLI's types
  const auto scratch = std::filesystem::temp_directory_path() /
                       ("mindgraph-fuzz-multi-agent-" + std::to_string(::getpid()));
  g_dir = mindgraph::fuzz::scratch_multi_agent(MINDGRAPH_SOURCE_DIR, scratch);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An uncaught FuzzViolation aborts: libFuzzer reports it with the input.
  mindgraph::fuzz::multi_agent_one(std::string_view(reinterpret_cast<const char*>(data), size),
                                   g_dir);
  return 0;
}
