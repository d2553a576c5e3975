#pragma once
// A sweep on a Slurm cluster (docs/sweeps.md): the plan (sweep.json) and a job-array
// script go into the sweep folder, and `sbatch` submits the script: one array task per run
// still to do, each running `mindgraph sweep --task I OUT` (sweep_runner.hpp), which writes
// the files a local sweep writes. Resubmitting plans again: complete runs are left out,
// interrupted ones continue from their checkpoints. What a cluster needs: OUT and the
// architecture files on a filesystem every node sees at the same path, and the mindgraph
// program at the same path on every node.
//
// Files: OUT/slurm/sweep.sbatch (the last script submitted), OUT/slurm/jobs.json (every
// job submitted: id, plan, tasks), OUT/slurm/logs/JOB_TASK.log (each task's output).
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "mindgraph/experiment/sweep_plan.hpp"

namespace mindgraph::experiment {

struct SlurmOptions {
  std::string partition;                 // --partition (empty: the cluster's default)
  std::string time;                      // --time limit per task (empty: the partition's)
  unsigned cpus_per_task = 1;            // a run uses one core
  unsigned max_parallel = 0;             // at most K tasks at once (0: no limit)
  std::vector<std::string> sbatch_args;  // more #SBATCH options, e.g. --qos=low
  std::string program;                   // the mindgraph program every node runs (absolute)
};

/// "0-3,5,7-8%2": the array of these run indices, at most `max_parallel` at once.
std::string slurm_array_spec(const std::vector<std::size_t>& indices, unsigned max_parallel);

/// The job-array script for the plan's runs `indices`. Bad options (a newline, an sbatch
/// argument that is not an option): InputError naming the flag.
std::string slurm_script(const SweepPlan& plan, const std::vector<std::size_t>& indices,
                         const SlurmOptions& options);

struct SlurmSubmission {
  std::string job_id;
  std::string script_file;
};

/// Writes the script into OUT/slurm/, submits it (sbatch --parsable) and records the job in
/// OUT/slurm/jobs.json. sbatch missing or refusing the job: InputError with its message.
SlurmSubmission submit_to_slurm(const SweepPlan& plan, const std::vector<std::size_t>& indices,
                                const SlurmOptions& options);

/// The jobs recorded in OUT/slurm/jobs.json, oldest first.
std::vector<std::string> slurm_jobs(const std::string& out);

struct SlurmTaskStates {
  std::vector<std::string> jobs;             // the sweep's jobs (jobs.json)
  std::map<std::size_t, std::string> state;  // run index -> the state of its latest task
  std::map<std::string, int> counts;         // state -> tasks (latest per run)
  std::vector<std::string> notes;            // what could not be asked (no squeue, no sacct)
  bool queried = false;                      // squeue or sacct answered
};

/// What squeue (tasks queued or running) and sacct (tasks that ended, when accounting is
/// on) say of the sweep's jobs. Never throws for a missing or failing Slurm: notes say it.
SlurmTaskStates slurm_task_states(const std::string& out);

}  // namespace mindgraph::experiment
