#pragma once
// The protocol of docs/model.md section 9 on a Mind built from an architecture: a training phase of
// episodes from random starts, then a test phase from the 50 fixed starts, greedy, without
// learning. The protocol only resets the world, steps the mind and reads memories; every
// piece of the model is a codelet of the architecture.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph {
struct Architecture;
}

namespace mindgraph::experiment {

class AtomicFile;

struct ProtocolSettings {
  std::int64_t episodes = 25000;
  std::int64_t max_steps = 5000;
  std::int64_t test_episodes = 50;
  std::int64_t test_max_steps = 8000;
  std::uint64_t seed = 42;
};

/// The `run:` section of an architecture (defaults above). Throws InputError naming the
/// file and line of a bad value.
ProtocolSettings settings_from(const Architecture& arch);

/// The memories the protocol reads and writes, named by the `run: bindings:` roles.
struct Bindings {
  MemoryOf<grid::GridState>* world = nullptr;
  const MemoryOf<double>* reward = nullptr;
  const MemoryOf<double>* reward_want = nullptr;  // optional
  const MemoryOf<double>* reward_like = nullptr;  // optional
  const MemoryOf<double>* drive = nullptr;
  const MemoryOf<std::int64_t>* action = nullptr;
  const MemoryOf<double>* epsilon = nullptr;  // optional
  MemoryOf<Matrix>* weights = nullptr;
  double gamma = 0.9;  // the learner's (the codelet writing `weights`), for discounted reward
};

/// Resolves the roles (defaults: the role's own name) against the mind; a missing memory or
/// a wrong type is an InputError naming the architecture file and the binding.
Bindings resolve_bindings(Mind& mind, const Architecture& arch);

struct EpisodeRow {
  std::int64_t steps = 0;
  double reward = 0;
  double discounted_reward = 0;
  double reward_want = 0;
  double reward_like = 0;
  double epsilon = 0;
  bool died = false;
};

struct TrainRecord {
  std::vector<EpisodeRow> episodes;
  std::size_t stations = 0;                  // the world's stations (columns below)
  std::vector<std::int64_t> station_visits;  // episodes x stations, row-major
  std::vector<std::int64_t> cell_visits;     // x-major: index x * height + y
  std::int64_t total_steps = 0;
  double wall_seconds = 0;
  Matrix best_weights;
  double best_reward_per_step = -std::numeric_limits<double>::infinity();
  bool interrupted = false;
};

struct TestRow {
  int test = 0;
  int start_x = 0;
  int start_y = 0;
  std::int64_t steps = 0;
  double mean_drive = 0;
  double final_energy = 0;
  std::vector<std::int64_t> station_visits;
};

struct TestRecord {
  std::vector<TestRow> tests;
  double wall_seconds = 0;
  bool interrupted = false;  // stopped between two test episodes (*stop became true)
};

/// Progress: (episodes done, episodes planned, steps so far).
using ProgressFn = std::function<void(std::int64_t, std::int64_t, std::int64_t)>;

/// What a checkpointed, interruptible training phase needs (docs/robustness.md). Every
/// hook runs at an episode boundary only: the per-step loop is untouched.
struct TrainHooks {
  /// Stops at the next episode boundary when *stop becomes true (record.interrupted).
  const std::atomic<bool>* stop = nullptr;
  /// Called with the record so far, the mind at an episode boundary: every
  /// `checkpoint_every` episodes (0: never), when stopped, and once training is complete
  /// (if this session ran at least one episode).
  std::int64_t checkpoint_every = 0;
  std::function<void(const TrainRecord&)> checkpoint;
  /// Continue this record (from a checkpoint, the mind restored to the same boundary)
  /// instead of starting a new one; its episodes are not run again. Moved from.
  TrainRecord* resume_from = nullptr;
};

class GridProtocol {
 public:
  GridProtocol(Mind& mind, const grid::GridWorldConfig& world, Bindings bindings);

  /// The training phase. Stops early at an episode boundary when *stop becomes true.
  TrainRecord train(const ProtocolSettings& settings, const ProgressFn& progress = {},
                    const std::atomic<bool>* stop = nullptr);
  /// The same, with checkpoints and resume.
  TrainRecord train(const ProtocolSettings& settings, const ProgressFn& progress,
                    const TrainHooks& hooks);
  /// The test phase (docs/model.md section 9): the fixed starts (cycled past 50), energy at
  /// homeostasis, greedy, no learning. Streams test_trace.csv rows to `trace` if given.
  /// Stops between two test episodes when *stop becomes true (record.interrupted).
  TestRecord test(const ProtocolSettings& settings, AtomicFile* trace = nullptr,
                  const std::atomic<bool>* stop = nullptr);

 private:
  Mind& mind_;
  const grid::GridWorldConfig& world_;
  Bindings b_;
};

}  // namespace mindgraph::experiment
