// mindgraph sweep ARCH... : every architecture x grid variant x seed as an independent run
// (docs/sweeps.md). The plan, the identity and lock rules, the worker pool, the Slurm
// script and the status live in the experiment library (sweep_plan.hpp, sweep_runner.hpp,
// slurm.hpp, sweep_status.hpp); this file maps the flags to them. Three forms:
//   sweep ARCH... [--grid KEY=V1,V2]... [--seeds ...] [--out OUT] [--slurm [...]] [--dry-run]
//   sweep --task I [--plan-hash H] OUT     (one run of OUT/sweep.json: a Slurm array task)
//   sweep --status OUT [--json]
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "command.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/experiment/run_lock.hpp"
#include "mindgraph/experiment/slurm.hpp"
#include "mindgraph/experiment/sweep_plan.hpp"
#include "mindgraph/experiment/sweep_runner.hpp"
#include "mindgraph/experiment/sweep_status.hpp"
#include "run_options.hpp"

namespace {
using namespace mindgraph;
namespace fs = std::filesystem;

struct SweepOptions {
  std::vector<std::string> positional;  // ARCH... or, with --task/--status, OUT
  std::string seeds = "42,11,37,59,17";
  unsigned jobs = 0;
  std::string out = "results";
  std::vector<std::string> grid;
  experiment::RunRequest base;
  bool slurm = false;
  bool dry_run = false;
  experiment::SlurmOptions slurm_options;
  std::optional<std::size_t> task;
  std::string plan_hash;
  bool status = false;
  bool json = false;
};

InputError usage(const std::string& flag, const std::string& message, const std::string& expected) {
  Diagnostic d;
  d.where.file = flag;
  d.message = message;
  d.expected = expected;
  return InputError(std::move(d));
}

const std::string& sweep_folder(const SweepOptions& o, const char* flag) {
  if (o.positional.size() != 1)
    throw usage(flag, fmt::format("{} takes one sweep folder, {} given", flag, o.positional.size()),
                fmt::format("mindgraph sweep {} OUT", flag));
  return o.positional[0];
}

int plan_and_run(const SweepOptions& o) {
  experiment::SweepSpec spec;
  spec.architectures = o.positional;
  spec.seeds = experiment::parse_seeds(o.seeds);
  for (const auto& g : o.grid) spec.grid.push_back(experiment::parse_grid_axis(g));
  spec.out = o.out;
  spec.base = o.base;
  const experiment::SweepPlan plan = experiment::plan_sweep(spec);
  for (const auto& w : plan.warnings) std::cerr << "warning: " << w << '\n';
  const auto pending = plan.pending();
  experiment::SlurmOptions slurm = o.slurm_options;
  if (o.slurm) {
    std::error_code ec;
    slurm.program = fs::read_symlink("/proc/self/exe", ec).string();
    if (ec) slurm.program = fs::absolute("mindgraph").string();
  }
  if (o.dry_run) {
    std::cout << experiment::plan_text(plan);
    if (o.slurm && !pending.empty())
      std::cout << "\n" << experiment::slurm_script(plan, pending, slurm);
    std::cout << "dry run: nothing written, nothing " << (o.slurm ? "submitted" : "run") << '\n';
    return 0;
  }
  // The script is checked before anything is written (a path sbatch cannot take, say).
  if (o.slurm && !pending.empty()) (void)experiment::slurm_script(plan, pending, slurm);
  // One sweep at a time per OUT: sweep.json is written, and the runs run (or are submitted),
  // under OUT's sweep lock. Two sweeps started together into one OUT would otherwise share
  // sweep.json.tmp (one failing with exit 5 on the rename) and split the runs between
  // them; now the second is refused with exit 2, naming the first.
  // A sweep folder that cannot be made or written (a part of --out is a file, /proc, a
  // read-only file system) is an output fault (exit 5) before any run starts.
  const auto before_any_run = [&](const experiment::OutputError& e) {
    return experiment::OutputError(std::string(e.what()) +
                                       ". No run was started: give --out a folder that can be "
                                       "created and written, and run the command again",
                                   e.path(), e.error_number());
  };
  std::optional<experiment::RunLock> sweep_lock;
  try {
    sweep_lock.emplace(o.out, experiment::kSweepLockFile);
  } catch (const experiment::OutputError& e) {
    throw before_any_run(e);
  }
  if (const auto& stale = sweep_lock->stale_owner())
    std::cerr << fmt::format("note: {} was locked by the sweep of {}, which has ended; lock "
                             "taken over\n",
                             o.out, stale->describe());
  try {
    experiment::write_sweep_index(plan);
  } catch (const experiment::OutputError& e) {
    throw before_any_run(e);
  }
  if (!o.slurm) return experiment::run_sweep(plan, o.jobs, std::cout, std::cerr);
  if (pending.empty()) {
    std::cout << fmt::format("sweep: all {} runs complete in {}; nothing to submit\n",
                             plan.runs.size(), o.out);
    return 0;
  }
  const auto job = experiment::submit_to_slurm(plan, pending, slurm);
  std::cout << fmt::format(
      "sweep: submitted Slurm job {}: {} array tasks of {} runs ({} complete); script {}; "
      "logs {}/slurm/logs/; mindgraph sweep --status {}\n",
      job.job_id, pending.size(), plan.runs.size(), plan.runs.size() - pending.size(),
      job.script_file, o.out, o.out);
  return 0;
}

const mindgraph::cli::CommandSetup sweep_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "sweep",
      "Run every architecture x grid variant x seed, locally on a pool of workers or as "
      "a Slurm job array (resumable; docs/sweeps.md)");
  auto o = std::make_shared<SweepOptions>();
  sub->add_option("ARCH", o->positional,
                  "architecture files (with --task or --status: the sweep folder)");
  sub->add_option("--seeds", o->seeds, "comma-separated seeds (default: the authors' five)");
  sub->add_option("--jobs", o->jobs, "workers (default: all cores)")->check(CLI::PositiveNumber);
  sub->add_option("--out", o->out,
                  "sweep folder: OUT/NAME[/VARIANT]/seedSEED per run, OUT/sweep.json (default "
                  "results)");
  sub->add_option("--grid", o->grid,
                  "KEY=V1,V2[,...]: a --set path and its values; repeatable, the cartesian "
                  "product of all (docs/sweeps.md)");
  cli::add_run_options(*sub, o->base);
  sub->remove_option(sub->get_option("--seed"));
  sub->get_option("--force")->description(
      "run even when the estimates are beyond the limits, and replace run folders of another "
      "configuration");
  auto* slurm = sub->add_flag("--slurm", o->slurm,
                              "submit the runs as a Slurm job array (sbatch) instead of running "
                              "them here");
  sub->add_option("--partition", o->slurm_options.partition, "Slurm partition")->needs(slurm);
  sub->add_option("--time", o->slurm_options.time, "Slurm time limit per run, e.g. 2:00:00")
      ->needs(slurm);
  sub->add_option("--cpus-per-task", o->slurm_options.cpus_per_task, "CPUs per run (default 1)")
      ->check(CLI::PositiveNumber)
      ->needs(slurm);
  sub->add_option("--max-parallel", o->slurm_options.max_parallel,
                  "at most K runs at once on the cluster")
      ->check(CLI::PositiveNumber)
      ->needs(slurm);
  sub->add_option("--sbatch-arg", o->slurm_options.sbatch_args,
                  "one more sbatch option, e.g. --sbatch-arg=--qos=low (repeatable)")
      ->needs(slurm);
  sub->add_flag("--dry-run", o->dry_run,
                "print the plan (and with --slurm the script); write, run and submit nothing");
  auto* task =
      sub->add_option("--task", o->task, "run I of OUT/sweep.json, as a Slurm array task does");
  sub->add_option("--plan-hash", o->plan_hash, "with --task: refuse unless sweep.json is this plan")
      ->needs(task);
  auto* status = sub->add_flag("--status", o->status,
                               "where the sweep in OUT stands: complete, running, interrupted, "
                               "failed, pending (also from squeue/sacct)");
  sub->add_flag("--json", o->json, "with --status: as one JSON object")->needs(status);
  task->excludes(status);
  slurm->excludes(task)->excludes(status);
  return cli::Action{sub, [o] {
                       if (o->status) {
                         const auto s = experiment::sweep_status(sweep_folder(*o, "--status"));
                         if (o->json)
                           std::cout << experiment::status_json(s).dump(2) << '\n';
                         else
                           std::cout << experiment::status_text(s);
                         return 0;
                       }
                       if (o->task)
                         return experiment::run_sweep_task(sweep_folder(*o, "--task"), *o->task,
                                                           o->plan_hash, std::cout, std::cerr);
                       if (o->positional.empty())
                         throw usage(
                             "ARCH", "no architecture file given",
                             "mindgraph sweep ARCH... [options], --task I OUT or --status OUT");
                       return plan_and_run(*o);
                     }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_sweep_command(CLI::App& app) {
  return sweep_command(app);
}
