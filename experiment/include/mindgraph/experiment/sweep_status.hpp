#pragma once
// Where a sweep stands (`mindgraph sweep --status OUT [--json]`), from its run folders and,
// when the sweep went to Slurm and squeue/sacct answer, from the cluster. Each run of
// sweep.json is one of:
//   complete     run.json says completed, with the planned config_hash
//   running      a live writer holds the folder's lock (or Slurm says the task runs)
//   interrupted  started, not complete, nobody writing: a signal, scancel, a kill, a lost
//                node; the same sweep command (or a resubmission) continues it
//   failed       the run recorded an error in run.json, the folder holds another
//                configuration, or Slurm says its task FAILED, TIMEOUT, OUT_OF_MEMORY,
//                NODE_FAIL, BOOT_FAIL or DEADLINE (and the folder is not complete)
//   pending      not started (queued on Slurm, or not submitted)
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mindgraph/experiment/slurm.hpp"

namespace mindgraph::experiment {

enum class RunState { Complete, Running, Interrupted, Failed, Pending };
const char* run_state_name(RunState state);

struct RunStatusLine {
  std::size_t index = 0;
  std::string folder;  // relative to the sweep folder
  RunState state = RunState::Pending;
  std::string detail;  // who runs it, why it failed, ...
  std::string slurm;   // its latest Slurm task's state, when known
};

struct SweepStatus {
  std::string out;
  std::string plan_hash;
  std::vector<RunStatusLine> runs;
  std::size_t complete = 0, running = 0, interrupted = 0, failed = 0, pending = 0;
  SlurmTaskStates slurm;
  std::size_t total() const { return runs.size(); }
};

/// `out` must hold a sweep.json (InputError naming it otherwise).
SweepStatus sweep_status(const std::string& out);

/// "results/sweep: 8 runs: 6 complete, 1 running, 0 interrupted, 1 failed, 0 pending" and a
/// line per run that is not complete.
std::string status_text(const SweepStatus& status);

/// {"out", "plan_hash", "total", "complete", "running", "interrupted", "failed", "pending",
///  "runs": [{"index", "folder", "state", "detail", "slurm"}],
///  "slurm": {"jobs", "queried", "states", "notes"}}
nlohmann::ordered_json status_json(const SweepStatus& status);

}  // namespace mindgraph::experiment
