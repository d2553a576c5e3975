#pragma once
// What RunJob (execute_run) hands a protocol to write its run folder (Protocol::run_folder):
// the request as resolved (a resume's options filled in from its checkpoint), the built
// experiment, the stop flag, the checkpoint a resume continues, and the folder's guard
// (its lock, and run.json as first written, where a failure is then recorded). The parts
// every folder shares (the lock, resume, the error record) stay in RunJob; what the folder
// holds is the protocol's (docs/outputs.md).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/experiment/run_lock.hpp"

namespace mindgraph::experiment {

class Experiment;

/// What a run holds while it writes its folder: the folder's lock, and run.json as first
/// written (a run that fails after that records its error there: docs/sweeps.md, status).
struct RunGuard {
  std::optional<RunLock> lock;
  std::string run_json;
  nlohmann::ordered_json info;
  /// Takes the folder's lock (once); a folder that cannot be written is an OutputError, a
  /// folder that is a symbolic link an InputError (refuse_linked_run_folder).
  void hold(const std::string& dir);
};

/// A run folder (`--out`, `--resume`) that is itself a symbolic link is refused, exit 2
/// naming the link and its target: a run never writes through a link (docs/robustness.md,
/// "Links"). The folders above it may be links (a results folder on a scratch disk).
void refuse_linked_run_folder(const std::string& dir);

struct FolderRun {
  const RunRequest& request;
  Experiment& experiment;
  const std::atomic<bool>* stop = nullptr;
  /// The checkpoint a resume continues (nullopt for a fresh run), and its path.
  std::optional<Checkpoint>& checkpoint;
  std::string checkpoint_file;
  RunGuard& guard;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  /// Seconds since the command started (this session).
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
};

/// "<file>.tmp" of each of `outputs`, left by a run killed while writing it, removed.
void remove_stale_temporaries(const std::string& dir, const std::vector<std::string>& outputs);
/// Removes `outputs` from `dir` (a folder of another configuration replaced with --force:
/// none of its files may stay behind to mix with the new run's).
void remove_run_files(const std::string& dir, const std::vector<std::string>& outputs);

struct RunIdentity;
class OutputError;

/// The folder's opening, before anything is written: takes its lock, checks the sweep's
/// expected config_hash, decides from the folder's run.json whether this run is there
/// complete (false: skip it, `summary` says so), to be continued, or another configuration
/// to replace (--force; `outputs` are removed), and refuses runs beyond the limits (the
/// protocol's estimate).
bool claim_run_folder(FolderRun& run, const std::vector<std::string>& outputs,
                      const RunIdentity& identity, RunSummary& summary);
/// Makes the folder (OutputError when it cannot), removes temporaries a killed run left,
/// and returns the checkpoint header of this run; a resume's mind is restored from its
/// checkpoint here.
CheckpointHeader prepare_run_folder(FolderRun& run, const std::vector<std::string>& outputs,
                                    const std::string& architecture_text, RunSummary& summary);
class RunDiverged;
/// A diverged run's record: run.json is `info` with the run's identity (config_hash, so
/// that a sweep knows the folder) and the `diverged` object; the checkpoint is removed (it
/// would resume into the same divergence). The training files are not written: their
/// numbers are meaningless past the divergence.
void record_divergence(FolderRun& run, nlohmann::ordered_json info, const RunIdentity& identity,
                       const RunDiverged& e, const std::string& out_dir);
/// How a protocol's run into its folder ended: what the tail every run folder shares
/// (finish_run_folder) reads.
struct RunEnd {
  std::int64_t train_steps = 0;
  double train_wall_seconds = 0;  // the training phase's wall clock (earlier sessions too)
  double test_wall_seconds = 0;
  std::int64_t episodes_done = 0;  // training episodes in the outputs
  bool interrupted = false;        // training or test stopped by the stop flag
};
/// The tail of a run folder: the summary's training figures, run.json's last fields
/// (completed, wall_time_s, train_wall_time_s, test_wall_time_s, train_steps,
/// steps_per_second, train_held_s; weights_file when evaluating) added to `info` and
/// written, and the checkpoint of a completed training run removed. steps_per_second
/// (and summary.train_seconds) count the training's wall time without the time the run
/// was held from outside in it (Experiment::held_seconds: the live page paused it, or
/// slowed it down); `wall_before` is a resume's earlier sessions' wall time. The test
/// figures (tests, tests_survived, mean_test_drive) are the protocol's own.
void finish_run_folder(FolderRun& run, const RunEnd& end, double wall_before,
                       const std::string& checkpoint_file, nlohmann::ordered_json& info,
                       RunSummary& summary);
/// An output fault's message with how to go on (--resume when a checkpoint exists).
OutputError with_resume_hint(const OutputError& e, bool evaluating, const std::string& out_dir,
                             const std::string& checkpoint_file);

}  // namespace mindgraph::experiment
