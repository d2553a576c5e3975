#pragma once
// Running a sweep's plan (sweep_plan.hpp): locally on a pool of worker threads, or one run
// at a time as a Slurm array task does. Both run each run through execute_run with the
// request of the plan (execution_request: an interrupted run continues from its
// checkpoint), so a run's files do not depend on where or with how many workers it ran.
// SIGINT/SIGTERM stop every running run at an episode boundary (checkpoint, outputs so
// far); runs not started are not started (docs/robustness.md).
#include <cstddef>
#include <ostream>
#include <string>

#include "mindgraph/experiment/sweep_plan.hpp"

namespace mindgraph::experiment {

/// Runs the plan's pending runs on `jobs` workers (0: one per core), printing a line per
/// skipped run, each run's summary line and a final count to `out`, failures and the
/// estimate to `err`. Returns 0, or interrupted_exit_code() after a signal; a failed run's
/// exception is rethrown once every worker has ended (the first one).
int run_sweep(const SweepPlan& plan, unsigned jobs, std::ostream& out, std::ostream& err);

/// Run `index` of `out`/sweep.json (what array task `index` does). With a non-empty
/// `plan_hash`, sweep.json must still be that plan (a job submitted for another plan is
/// refused, not run on the wrong run). A complete run is skipped. Returns as run_sweep.
int run_sweep_task(const std::string& out, std::size_t index, const std::string& plan_hash,
                   std::ostream& out_stream, std::ostream& err);

}  // namespace mindgraph::experiment
