// libFuzzer target: bytes -> read_weights (the authors' weight-file format).
// Build and run: .ci/fuzz.sh, or docs/robustness.md ("Fuzzing").
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_entry.hpp"
#include "mindgraph/experiment/standard_library.hpp"

namespace {
std::filesystem::path g_file;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static mindgraph::experiment::StandardRegistry registry;  // the CLI's types
  g_file = std::filesystem::temp_directory_path() /
           ("mindgraph-fuzz-weights-" + std::to_string(::getpid()) + ".csv");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mindgraph::fuzz::weights_one(std::string_view(reinterpret_cast<const char*>(data), size), g_file);
  return 0;
}
