// libFuzzer target: bytes -> the checkpoint reader (read_checkpoint, restore_mind,
// decode_train_record), as written and resealed (fuzz_entry.hpp). Its seed is a checkpoint
// of architectures/m1.yaml after two short episodes, made at start-up into the first
// corpus folder (a binary seed kept in git would go stale with every format change).
// Build and run: .ci/fuzz.sh, or docs/robustness.md ("Fuzzing").
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "fuzz_entry.hpp"
#include "mindgraph/experiment/standard_library.hpp"

namespace {
namespace fs = std::filesystem;
fs::path g_file;
std::optional<mindgraph::Architecture> g_arch;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  static mindgraph::experiment::StandardRegistry registry;  // the CLI's types
  const std::string arch_file = std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/m1.yaml";
  g_arch.emplace(mindgraph::load_architecture(arch_file));
  g_file = fs::temp_directory_path() / ("mindgraph-fuzz-checkpoint-" + std::to_string(::getpid()));
  const std::string seed = mindgraph::fuzz::checkpoint_seed(arch_file, 2, g_file);
  for (int i = 1; i < *argc; ++i) {
    const fs::path corpus = (*argv)[i];
    if ((*argv)[i][0] == '-' || !fs::is_directory(corpus)) continue;
    mindgraph::fuzz::write_bytes(corpus / "seed_m1_two_episodes.ckpt", seed);
    break;  // the first folder: the one the run writes to
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mindgraph::fuzz::checkpoint_one(std::string_view(reinterpret_cast<const char*>(data), size),
                                  g_file, *g_arch);
  return 0;
}
