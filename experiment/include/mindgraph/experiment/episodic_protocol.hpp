#pragma once
// The protocol `episodic`: the paper's two phases over ANY world (mindgraph/world.hpp): a
// training phase of episodes from starts the world draws from the run's random stream
// (learning, exploring), then a test phase (greedy, no learning) from the world's fixed
// test starts when it has them, else from drawn starts. An episode ends when the world says
// so (terminated: death or a goal; truncated: its own time limit) or at the phase's step
// limit. The protocol resets the world, steps the mind (whose motor codelet steps the world)
// and reads the outcome: reward, death, the needs, the place the agent is in.
//
// What it measures, per episode, is a table of numbers (EpisodeTable): steps, reward,
// discounted reward, epsilon, died, truncated, each need's mean and final level, the steps
// spent in each of the world's places; its run folder holds them as train.csv and test.csv
// with test_trace.csv, the recorded memories, the weights and the checkpoint
// (docs/outputs.md, "Any world").
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "mindgraph/experiment/episodic_driver.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/world.hpp"

namespace mindgraph::experiment {

class AtomicFile;

/// The protocol's manifest: its `run:` keys, roles and measures.
const ProtocolManifest& episodic_manifest();

/// One phase's episodes as rows of numbers, one column per name (row-major).
struct EpisodeTable {
  std::vector<std::string> columns;
  std::vector<double> values;
  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  double at(std::size_t row, std::size_t column) const {
    return values[row * columns.size() + column];
  }
};

/// Everything the training phase keeps (and a checkpoint saves).
struct EpisodicTrainRecord {
  EpisodeTable episodes;
  std::int64_t total_steps = 0;
  double wall_seconds = 0;
  Matrix best_weights;  // the weights of the best reward per step (when `weights` is bound)
  double best_reward_per_step = -std::numeric_limits<double>::infinity();
  bool interrupted = false;
  std::vector<std::int64_t> recorded_episodes;  // the recorder's rows (train_record.csv)
  std::vector<double> recorded_values;
  /// train_world.csv's rows (episode, step, the world's trace_state()) of the sampled
  /// training episodes (the first, the middle and the last), when the world has fields.
  std::vector<double> world_rows;
};

/// The columns of the world's trace_state() in test_world.csv and train_world.csv: a
/// field's name, or NAME_0 .. NAME_{size-1} for a vector.
std::vector<std::string> world_trace_columns(const World& world);

class EpisodicProtocol final : public Protocol {
 public:
  /// `world` is the mind's World service. Roles are resolved from `config`.
  EpisodicProtocol(Mind& mind, World& world, const RunConfig& config);

  // --- Protocol ---------------------------------------------------------------------------
  const ProtocolManifest& manifest() const override { return episodic_manifest(); }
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
  RunSummary run_folder(FolderRun& run) override;  // episodic_run_folder.cpp
  RunEstimate estimate(bool training, std::int64_t checkpoint_every) const override;
  nlohmann::ordered_json describe_world() const override;
  /// Need levels, place, step and death for the live page.
  std::unique_ptr<WorldSnapshot> make_world_snapshot() const override;
  int current_place() const override { return world_.place(); }

  // --- this protocol's own ----------------------------------------------------------------
  World& world() const { return world_; }
  const EpisodicTrainRecord& train_record() const { return train_; }
  const EpisodeTable& test_table() const { return test_; }
  /// The learner's weights (null when the `weights` role is unbound).
  MemoryOf<Matrix>* weights() const { return weights_; }
  /// Streams test_trace.csv rows to `trace` during the test phase (null: none).
  void set_trace(AtomicFile* trace) { trace_ = trace; }
  /// Streams test_world.csv rows (the world's trace_fields(), at each test step and start)
  /// to `file` during the test phase (null: none; a world without fields writes nothing).
  void set_world_trace(AtomicFile* file) { world_trace_ = file; }
  /// Keeps the world's trace_state() at every step of three training episodes (the first,
  /// the middle, the last) in train_record().world_rows: train_world.csv.
  void set_train_world_sample(bool on) { sample_train_world_ = on; }
  /// Continues this training record (the mind restored to the same episode boundary).
  /// Throws std::invalid_argument when it does not fit this run.
  void resume_training(EpisodicTrainRecord record);

 private:
  friend struct EpisodicDriver;
  /// A training record as save_state writes it; a damaged one throws std::runtime_error.
  static EpisodicTrainRecord read_record(std::istream& in);
  void begin_phase();
  void begin_episode();
  bool cycle();  // one cycle and its bookkeeping; true when it ended the episode
  void end_episode();
  void end_phase() { EpisodicDriver::end_phase(*this); }
  void set_test_wall_seconds(double seconds) { test_wall_seconds_ = seconds; }
  void check_finite(std::int64_t episode) const;
  void flush_trace();

  Mind& mind_;
  World& world_;
  ProtocolSettings s_;
  MemoryOf<std::int64_t>* world_steps_ = nullptr;  // the `world` role
  const MemoryOf<double>* reward_ = nullptr;
  const MemoryOf<double>* epsilon_ = nullptr;       // optional
  const MemoryOf<double>* drive_ = nullptr;         // optional
  const MemoryOf<std::int64_t>* action_ = nullptr;  // optional
  MemoryOf<Matrix>* weights_ = nullptr;             // optional
  double gamma_ = 1.0;
  const Observers* observers_ = nullptr;
  Recorder* recorder_ = nullptr;
  AtomicFile* trace_ = nullptr;
  AtomicFile* world_trace_ = nullptr;  // test_world.csv
  bool sample_train_world_ = false;    // train_world.csv
  bool sampling_ = false;              // this training episode is one of them

  Phase phase_ = Phase::Train;
  bool phase_started_ = false;
  bool in_episode_ = false;
  bool resumed_ = false;
  std::int64_t t_ = 0;
  std::int64_t test_index_ = 0;
  EpisodicTrainRecord train_;
  EpisodeTable test_;
  double wall_before_ = 0;
  std::int64_t phase_t0_ns_ = 0;
  double test_wall_seconds_ = 0;
  // The current episode's accumulators, sized once.
  double reward_sum_ = 0, discounted_ = 0, discount_ = 1, epsilon0_ = 0, drive_sum_ = 0;
  std::vector<double> need_sums_;
  std::vector<double> place_steps_;
  std::vector<double> row_;  // the row being made (a phase's columns)
  EpisodeStats last_;
  std::string trace_buffer_;
  std::string world_buffer_;         // test_world.csv rows not yet written
  std::vector<double> world_state_;  // the world's trace_state(), sized once
  void world_trace_row();
  void world_sample_row();
};

}  // namespace mindgraph::experiment
