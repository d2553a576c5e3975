#pragma once
// One run of an architecture, start to finish: load, build, train (unless evaluating),
// test, and write the run folder of the output contract. `mindgraph run`, `evaluate` and
// `sweep` (one job per worker) all go through here, so a sweep's run is byte-identical to
// the same run done alone.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mindgraph {
class World;
}

namespace mindgraph::experiment {

struct EpisodeStats;
class Experiment;

struct RunRequest {
  std::string architecture;
  std::vector<std::string> overrides;  // --set path=value
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> episodes, max_steps, test_episodes, test_max_steps;
  std::string out_dir;                 // empty: results/<name>/seed<seed>
  std::string weights_file;            // evaluate: test these weights, no training
  std::string record;                  // --record: values to record, added to record:
  bool progress = false;               // progress bar and the run's estimate on stderr
  // Checkpoints and resume (docs/robustness.md).
  std::optional<std::int64_t> checkpoint_every;  // episodes; 0: none; default 1000 (or the
                                                 // checkpoint's, when resuming)
  std::string resume_dir;  // continue the interrupted run in this folder (from its
                           // checkpoint); options not given are the checkpoint's, options
                           // given must agree with it. ARCH may be empty then.
  bool force = false;      // run even when the estimate is beyond the limits, and over a
                           // folder of another configuration (run_identity.hpp)
  std::string expected_config_hash;  // a sweep's plan: refuse when the run's differs
  bool allow_plugins = false;  // --allow-plugins: consent to any plugin the file lists
  /// Told at each episode's end (both phases), on the running thread, at an episode
  /// boundary (it may set *stop). For front ends: Python's on_episode callback and its
  /// Ctrl-C check. Does not change what is written.
  std::function<void(const EpisodeStats&)> on_episode;
  /// Called with the experiment once it is built, before anything runs (the live page
  /// registers its observers), and with nullptr before the experiment is destroyed.
  std::function<void(Experiment*)> observe;
  /// A world the program provides (ExperimentOptions::world; Python's mg.GymWorld). Null:
  /// the file's world.
  std::shared_ptr<World> world;
};

struct RunSummary {
  std::string out_dir;
  std::string name;
  std::uint64_t seed = 0;
  std::int64_t train_steps = 0;
  double train_seconds = 0;  // training's wall time, less what the live page held
  double wall_seconds = 0;
  double steps_per_second = 0;  // train_steps / train_seconds
  int tests = 0;
  int tests_survived = 0;  // reached test_max_steps
  double mean_test_drive = 0;
  bool completed = false;
  bool interrupted = false;       // stopped by *stop (a signal): checkpoint and outputs so far
  bool resumed = false;           // continued from a checkpoint
  bool already_complete = false;  // --resume of a folder whose run had completed: nothing done
  bool skipped = false;           // the folder held this run, complete (same config_hash)
  std::int64_t episodes_done = 0; // training episodes in the outputs
};

/// The folder a request writes to (resolves the default; loads the architecture's name).
std::string default_out_dir(const std::string& name, std::uint64_t seed);

/// Runs (or continues, with resume_dir) one job, holding its folder's lock (run_lock.hpp)
/// throughout. A folder with this run complete is skipped; one with another configuration
/// is refused unless force (run_identity.hpp). With `stop`: when *stop becomes true the
/// run ends at the next episode boundary, writes a checkpoint and the outputs so far, and
/// returns with completed false and interrupted true.
RunSummary execute_run(const RunRequest& request, const std::atomic<bool>* stop = nullptr);

struct RunEstimate;
/// The estimate of a request's whole run (protocol/estimate.hpp), without running it: loads
/// the architecture and builds its mind (milliseconds). For `sweep`, before any run starts.
RunEstimate estimate_request(const RunRequest& request);

/// "EXP01 seed 42: 12,345,678 train steps in 3.2 s (3.9 M steps/s), 50/50 tests survived,
/// mean test drive -0.12 -> results/EXP01/seed42"
std::string summary_line(const RunSummary& s);

}  // namespace mindgraph::experiment
