// libFuzzer target: architecture text -> validated architecture (-> a Mind, a short run).
// Build and run: .ci/fuzz.sh, or docs/robustness.md ("Fuzzing").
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
                       ("mindgraph-fuzz-arch-" + std::to_string(::getpid()));
  g_dir = mindgraph::fuzz::scratch_architectures(MINDGRAPH_SOURCE_DIR, scratch);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An uncaught FuzzViolation aborts: libFuzzer reports it with the input.
  mindgraph::fuzz::architecture_one(std::string_view(reinterpret_cast<const char*>(data), size),
                                    g_dir);
  return 0;
}
