#pragma once
// An experiment: an architecture, the Mind built from it, the protocol its `run:` section
// names (checked against the protocol's manifest) and the recorder of its `record:`
// section. The in-process way to run what `mindgraph run` runs, for C++ programs and the
// front ends (Python, the live page):
//
//   mindgraph::experiment::Experiment exp("architectures/experiments/exp06.yaml",
//                                         {.run_values = {{"episodes", "200"}}});
//   exp.on_episode_end([&](const EpisodeStats& e) { ++episodes; });
//   exp.run();                       // training, then test
//
// It advances by a cycle (step), an episode (run_episode) or a phase (run_phase); observers
// are told after each cycle, at each episode's end and at each phase's end. request_stop()
// (from an observer, a signal handler's flag or another thread) stops run()/run_phase() at
// the next episode boundary; calling them again continues. Everything runs on the caller's
// thread. Files are written by RunJob (run_job.hpp), which runs an Experiment into a folder.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/experiment/recorder.hpp"

namespace mindgraph {
class World;
}

namespace mindgraph::experiment {

struct ExperimentOptions {
  std::vector<std::string> overrides;  // "path=value", as --set
  std::optional<std::uint64_t> seed;   // default: run.seed
  /// `run:` keys set from outside the file (the CLI's --episodes ...): (key, value as YAML),
  /// checked against the protocol's manifest like the file's own values.
  std::vector<std::pair<std::string, std::string>> run_values;
  std::string record;  // --record: comma-separated values, added to the file's record:
  LoadOptions load;    // which plugins the file may load (default: none; --allow-plugins)
  /// A world the program provides (Python's mg.GymWorld): given to the mind before its
  /// codelets are built (build_mind(arch, seed, world)); the file then has no `world:`
  /// section or `world: {type: external}`. Null: the file's world.
  std::shared_ptr<World> world;
};

class Experiment {
 public:
  /// Loads the architecture (with options.overrides), checks its `run:` and `record:`
  /// sections, builds the mind and the protocol. Bad input: InputError with every problem.
  explicit Experiment(const std::string& architecture_file, ExperimentOptions options = {});
  explicit Experiment(Architecture architecture, ExperimentOptions options = {});
  ~Experiment();
  Experiment(const Experiment&) = delete;
  Experiment& operator=(const Experiment&) = delete;

  const Architecture& architecture() const { return arch_; }
  Mind& mind() { return *mind_; }
  const Mind& mind() const { return *mind_; }
  Protocol& protocol() { return *protocol_; }
  const Protocol& protocol() const { return *protocol_; }
  const RunConfig& run_config() const { return config_; }
  std::uint64_t seed() const { return seed_; }
  Recorder& recorder() { return recorder_; }
  const Recorder& recorder() const { return recorder_; }

  /// The build's warnings (build_mind's, in file order): input that runs, but probably not
  /// as meant. RunJob prints them; the experiment runs as the file says.
  const std::vector<Diagnostic>& warnings() const { return warnings_; }

  Phase phase() const { return protocol_->phase(); }
  bool done() const { return phase() == Phase::Done; }

  /// One cycle (starting an episode or a phase first when between two). True when the
  /// cycle ended an episode.
  bool step();
  /// step() n times, or fewer when the experiment ends first; returns how many. (A step
  /// that only moves past an empty phase runs no cycle.)
  std::int64_t step(std::int64_t n);
  /// To the end of the current (or next) episode. False when nothing was left.
  bool run_episode();
  /// To the end of the current phase, or a stop. True when the phase ended.
  bool run_phase();
  /// Training then test, or until a stop. True when the experiment is done.
  bool run();

  /// Time the run was held from outside while in `phase` (the live page paused it, or
  /// slowed it down to watch), added by whoever held it; thread-safe. A run folder's
  /// steps_per_second counts the training's wall time without it (run.json's train_held_s).
  void add_held_seconds(Phase phase, double seconds);
  double held_seconds(Phase phase) const;

  /// Stops run()/run_phase() at the next episode boundary. Thread-safe.
  void request_stop() { stop_.store(true, std::memory_order_relaxed); }
  /// Also stop when *flag becomes true (a signal handler's flag).
  void stop_when(const std::atomic<bool>* flag) { external_stop_ = flag; }
  bool stop_requested() const;
  /// Clears a requested stop (to continue after one).
  void clear_stop() { stop_.store(false, std::memory_order_relaxed); }

  using CycleObserver = std::function<void(const Mind&)>;
  using EpisodeObserver = std::function<void(const EpisodeStats&)>;
  using PhaseObserver = std::function<void(Phase)>;
  void on_cycle(CycleObserver f) { observers_.cycle.push_back(std::move(f)); }
  void on_episode_end(EpisodeObserver f) { observers_.episode.push_back(std::move(f)); }
  void on_phase_end(PhaseObserver f) { observers_.phase.push_back(std::move(f)); }

 private:
  void build(ExperimentOptions options);

  Architecture arch_;
  std::unique_ptr<Mind> mind_;
  std::vector<Diagnostic> warnings_;
  RunConfig config_;
  std::uint64_t seed_ = 0;
  Recorder recorder_;
  std::unique_ptr<Protocol> protocol_;
  Observers observers_;
  std::atomic<bool> stop_{false};
  const std::atomic<bool>* external_stop_ = nullptr;
  std::array<std::atomic<double>, 3> held_{};  // seconds, per phase: Train, Test, Done
};

}  // namespace mindgraph::experiment
