#pragma once
// Checkpoints of a training run (docs/robustness.md). Taken only at episode boundaries,
// where the state of a run is small and well defined:
//  - the Mind: its random stream, the cycle context's counters, the value of every memory
//    of a serialisable type (built-ins and the grid types: the weights among them), each
//    codelet's own state (Codelet::save_state: epsilon_greedy's epsilon, ...) and the
//    scheduler's bookkeeping (Mind::save_runtime_state: versions, container picks, ...);
//  - the protocol: its own records so far, as its bytes (Protocol::save_state; the grid's
//    TrainRecord in grid_checkpoint.hpp: episode rows, visits, best weights, steps);
//  - the run's identity: the architecture file, the --set values, the fully resolved
//    architecture and the protocol settings (seed, episodes, ...), so that resuming with
//    another architecture or other settings is an error rather than a silently mixed run.
// A run resumed from a checkpoint continues exactly as if it had never stopped: the files
// it writes are byte for byte those of the uninterrupted run (except run.json's timings).
//
// File: "<run folder>/checkpoint.bin", written atomically (AtomicFile). Layout:
//   line 1   "mindgraph checkpoint 3\n"
//   u64      length of the header, then the header: JSON text (readable with `strings`)
//   u64      length of the payload, then the payload (binary, this machine's layout)
//   u64      FNV-1a 64 of header and payload: a damaged file is detected, not resumed
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::experiment {

inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr std::int64_t kDefaultCheckpointEvery = 1000;

/// Who the run is: everything a resume must agree with.
struct CheckpointHeader {
  std::string mindgraph_version;
  std::string architecture_file;       // as given on the command line
  std::string architecture_path;       // absolute, for a resume from another directory
  std::vector<std::string> overrides;  // --set values, in order
  std::string record;                  // --record values
  std::string architecture_json;       // the resolved architecture (JSON text)
  ProtocolSettings settings;
  std::int64_t checkpoint_every = kDefaultCheckpointEvery;
  std::int64_t episodes_done = 0;  // training episodes in the record
  double wall_seconds = 0;         // the command's wall time so far, all sessions
};

struct MemoryState {
  std::string name;
  std::string type;
  std::string bytes;
};

struct CodeletState {
  std::string name;
  std::string type;
  std::string bytes;
};

struct Checkpoint {
  CheckpointHeader header;
  std::array<std::uint64_t, 4> rng{};
  CycleContext context;
  std::vector<MemoryState> memories;
  std::vector<CodeletState> codelets;
  std::string runtime;  // Mind::save_runtime_state: versions, stamps, pick state, ...
  /// The protocol's records so far, in its own layout (Protocol::save_state).
  std::string protocol_state;
};

/// Throws the InputError of a damaged checkpoint: `path`, `what` is wrong with it, and what
/// was expected (a checkpoint of this version for this run; delete it to start again).
[[noreturn]] void checkpoint_damaged(const std::string& path, const std::string& what);

std::string checkpoint_path(const std::string& out_dir);

/// Captures the mind now, with the protocol's state (call at an episode boundary). Every
/// memory is saved by its type's codec (TypeInfo::save); a memory of a type without one is
/// an InputError naming it (a checkpoint never leaves a value out).
Checkpoint capture_checkpoint(const CheckpointHeader& header, const Mind& mind,
                              std::string protocol_state);

/// Writes atomically: a reader sees the previous checkpoint or this one, never a mix.
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);

/// Reads `path`; nothing when it does not exist. A damaged, truncated or foreign file is an
/// InputError naming it.
std::optional<Checkpoint> read_checkpoint(const std::string& path);

/// For the fuzzer and the damaged-checkpoint tests: `file_bytes` (a checkpoint file's
/// contents) with its checksum recomputed, so that a damaged header or payload reaches the
/// decoding behind the checksum; unchanged when the envelope (magic, two sections, sum)
/// does not parse.
std::string reseal_checkpoint(std::string_view file_bytes);

/// Puts the checkpoint's state into a mind freshly built from the same architecture and
/// seed. Memories or codelets that do not match (names, types, shapes) are an InputError
/// naming the checkpoint file.
void restore_mind(const Checkpoint& checkpoint, const std::string& path, Mind& mind);

/// Checks that a resume continues the same run: same resolved architecture, same settings
/// (seed, episodes, max_steps, test_episodes, test_max_steps). Throws InputError naming the
/// checkpoint, the architecture file and the first difference.
void check_same_run(const CheckpointHeader& saved, const std::string& path,
                    const std::string& architecture_file, const std::string& architecture_json,
                    const ProtocolSettings& settings);

}  // namespace mindgraph::experiment
