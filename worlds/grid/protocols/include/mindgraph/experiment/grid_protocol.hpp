#pragma once
// The protocol `grid_episodic` (docs/model.md section 9) on a Mind built from an
// architecture: a training phase of episodes from random starts, then a test phase from the
// 50 fixed starts, greedy, without learning. The protocol only resets the world, steps the
// mind and reads memories; every piece of the model is a codelet of the architecture.
//
// It is a state machine (Protocol): advanced by a cycle (step), by an episode (run_episode,
// the fast path: one tight loop) or by a whole phase (train, test). Every form does the
// same per-step bookkeeping in the same order, so they give the same bits.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mindgraph/experiment/episodic_driver.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph {
struct Architecture;
}

namespace mindgraph::experiment {

class AtomicFile;

/// The protocol's manifest: its `run:` keys and roles.
const ProtocolManifest& grid_episodic_manifest();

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

/// The roles of a resolved `run:` section, typed.
Bindings bindings_from(const Mind& mind, const RunConfig& config);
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
  // The recorder's training rows so far (train_record.csv), kept here for checkpoints:
  // episode numbers, and values row-major (Recorder::train_columns() per row).
  std::vector<std::int64_t> recorded_episodes;
  std::vector<double> recorded_values;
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

/// What a checkpointed, interruptible training phase of the grid needs (episodic_driver.hpp).
using TrainHooks = PhaseHooks<TrainRecord>;

class GridProtocol final : public Protocol {
 public:
  GridProtocol(Mind& mind, const grid::GridWorldConfig& world, Bindings bindings,
               ProtocolSettings settings = {});

  // --- Protocol ---------------------------------------------------------------------------
  const ProtocolManifest& manifest() const override { return grid_episodic_manifest(); }
  Phase phase() const override { return phase_; }
  std::int64_t episodes_done() const override;
  std::int64_t episodes_planned() const override;
  bool in_episode() const override { return in_episode_; }
  std::int64_t episode_step() const override { return t_; }
  bool step() override;
  bool run_episode() override;
  void skip_training() override;
  void set_observers(const Observers* observers) override { observers_ = observers; }
  void set_recorder(Recorder* recorder) override { recorder_ = recorder; }
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;
  const ProtocolSettings& settings() const override { return s_; }
  std::int64_t train_steps() const override { return train_.total_steps; }
  RunSummary run_folder(FolderRun& run) override;  // grid_run_folder.cpp
  RunEstimate estimate(bool training, std::int64_t checkpoint_every) const override;
  nlohmann::ordered_json describe_world() const override;  // grid_live.cpp
  std::unique_ptr<WorldSnapshot> make_world_snapshot() const override;
  int current_place() const override { return b_.world->value.station; }

  // --- this protocol's own ----------------------------------------------------------------
  const Bindings& bindings() const { return b_; }
  const grid::GridWorldConfig& world() const { return world_; }
  const TrainRecord& train_record() const { return train_; }
  const TestRecord& test_record() const { return test_; }
  /// Streams test_trace.csv rows (header at the test phase's start) to `trace`.
  void set_trace(AtomicFile* trace) { trace_ = trace; }
  /// Continues this training record (the mind restored to the same episode boundary)
  /// instead of starting a new one; its episodes are not run again. Throws
  /// std::invalid_argument when it does not fit this run (episodes, stations, cells,
  /// weights).
  void resume_training(TrainRecord record);
  /// Puts the protocol at the start of `phase` (Train: a new record; Test: new tests).
  void restart(const ProtocolSettings& settings, Phase phase);

  // --- whole phases (what `run` does) -----------------------------------------------------
  /// The training phase. Stops early at an episode boundary when *stop becomes true.
  TrainRecord train(const ProtocolSettings& settings, const ProgressFn& progress = {},
                    const std::atomic<bool>* stop = nullptr);
  /// The same, with checkpoints and resume.
  TrainRecord train(const ProtocolSettings& settings, const ProgressFn& progress,
                    const TrainHooks& hooks);
  /// The test phase (docs/model.md section 9): the fixed starts (cycled if more than 50), energy at
  /// homeostasis, greedy, no learning. Streams test_trace.csv rows to `trace` if given. Stops
  /// between two test episodes when *stop becomes true (record.interrupted).
  TestRecord test(const ProtocolSettings& settings, AtomicFile* trace = nullptr,
                  const std::atomic<bool>* stop = nullptr);

 private:
  friend struct EpisodicDriver;
  void begin_phase();
  void begin_episode();
  /// One cycle and its bookkeeping; true when it ended the episode.
  bool cycle();
  void end_episode();
  /// Throws RunDiverged (run_errors.hpp) when a weight, the drive or the episode's reward
  /// is NaN or infinite.
  void check_finite(std::int64_t episode) const;
  void end_phase() { EpisodicDriver::end_phase(*this); }
  void set_test_wall_seconds(double seconds) { test_.wall_seconds = seconds; }
  void notify_cycle() const;
  void flush_trace();

  Mind& mind_;
  const grid::GridWorldConfig& world_;
  Bindings b_;
  ProtocolSettings s_;
  const Observers* observers_ = nullptr;
  Recorder* recorder_ = nullptr;
  AtomicFile* trace_ = nullptr;

  Phase phase_ = Phase::Train;
  bool phase_started_ = false;
  bool in_episode_ = false;
  bool resumed_ = false;
  std::int64_t t_ = 0;  // steps of the current episode
  TrainRecord train_;
  TestRecord test_;
  double wall_before_ = 0;  // training wall time of earlier sessions (a resumed run)
  std::int64_t phase_t0_ns_ = 0;
  // The current episode's accumulators.
  EpisodeRow row_;
  TestRow test_row_;
  std::int64_t* station_row_ = nullptr;
  double discount_ = 1.0;
  double drive_sum_ = 0;
  EpisodeStats last_;
  std::string trace_buffer_;
};

}  // namespace mindgraph::experiment
