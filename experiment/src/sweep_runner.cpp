#include "mindgraph/experiment/sweep_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/interrupt.hpp"
#include "mindgraph/experiment/run_job.hpp"

namespace mindgraph::experiment {

int run_sweep(const SweepPlan& plan, unsigned jobs, std::ostream& out, std::ostream& err) {
  for (const auto& r : plan.runs)
    if (r.complete)
      out << fmt::format("{} seed {}{}: complete in {}, skipped\n", r.experiment, r.seed,
                         r.variant.empty() ? "" : " (" + r.variant + ")", r.request.out_dir);
  std::vector<RunRequest> requests;
  int resumed = 0;
  for (const std::size_t i : plan.pending()) {
    requests.push_back(execution_request(plan.runs[i]));
    if (!requests.back().resume_dir.empty()) ++resumed;
  }
  const std::size_t skipped = plan.runs.size() - requests.size();
  if (!requests.empty())
    err << fmt::format("sweep: {} runs, {} (all runs, one worker)\n", requests.size(),
                       describe(plan.total));
  const unsigned workers = std::max(
      1u, std::min<unsigned>(jobs ? jobs : std::max(1u, std::thread::hardware_concurrency()),
                             static_cast<unsigned>(std::max<std::size_t>(1, requests.size()))));
  if (resumed > 0)
    out << fmt::format("sweep: {} interrupted runs continue from their checkpoints\n", resumed);
  out.flush();
  // SIGINT/SIGTERM: every worker stops its run at the next episode boundary (checkpoint,
  // outputs so far); runs not started yet are not started. Exit 130/143.
  const std::atomic<bool>& stop = install_interrupt_handlers();
  std::atomic<std::size_t> next{0};
  std::mutex print_mutex;
  std::exception_ptr first_error;
  int failed = 0;
  std::atomic<int> interrupted{0};
  std::atomic<int> done{0};
  std::atomic<int> skipped_later{0};  // completed by another writer since the plan
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < requests.size(); i = next++) {
        if (stop.load()) break;
        try {
          const auto summary = execute_run(requests[i], &stop);
          if (summary.interrupted)
            ++interrupted;
          else if (summary.skipped)
            ++skipped_later;
          else
            ++done;
          std::lock_guard lock(print_mutex);
          out << summary_line(summary) << std::endl;
        } catch (...) {
          std::lock_guard lock(print_mutex);
          ++failed;
          if (!first_error) first_error = std::current_exception();
          std::string why = "an exception that is not a std::exception";
          try {
            throw;
          } catch (const std::exception& e) {
            why = e.what();
          } catch (...) {
            // (why says it)
          }
          err << "run " << requests[i].out_dir << " failed: " << why << std::endl;
        }
      }
    });
  }
  for (auto& t : pool) t.join();
  const std::size_t not_started =
      requests.size() -
      static_cast<std::size_t>(done.load() + skipped_later.load() + interrupted.load() + failed);
  out << fmt::format("sweep: {} runs done, {} skipped (complete), {} failed; {} workers\n",
                     done.load(), skipped + static_cast<std::size_t>(skipped_later.load()), failed,
                     workers);
  if (stop.load()) {
    out << fmt::format(
        "sweep: interrupted ({} runs stopped at a checkpoint, {} not started); run the same "
        "sweep command again to continue\n",
        interrupted.load(), not_started);
    out.flush();
    if (first_error) std::rethrow_exception(first_error);
    return interrupted_exit_code();
  }
  out.flush();
  if (first_error) std::rethrow_exception(first_error);
  return 0;
}

int run_sweep_task(const std::string& out, std::size_t index, const std::string& plan_hash,
                   std::ostream& out_stream, std::ostream& err) {
  const SweepPlan plan = read_sweep_index(out);
  const std::string file = out + "/" + kSweepIndexFile;
  const auto refuse = [&](const std::string& what, const std::string& expected) {
    Diagnostic d;
    d.where.file = file;
    d.message = what;
    d.expected = expected;
    return InputError(std::move(d));
  };
  if (!plan_hash.empty() && plan_hash != plan.plan_hash)
    throw refuse(fmt::format("this task was submitted for plan {}, but sweep.json now holds plan "
                             "{} (another sweep was planned into this folder since)",
                             plan_hash, plan.plan_hash),
                 "the sweep submitted again (mindgraph sweep ... --slurm)");
  if (index >= plan.runs.size())
    throw refuse(fmt::format("--task {}: the plan has {} runs (0..{})", index, plan.runs.size(),
                             plan.runs.size() - 1),
                 "a run index of sweep.json");
  // A run complete in its folder is skipped by execute_run (a resubmitted array, a task run
  // twice); an interrupted one continues from its checkpoint.
  const RunRequest r = execution_request(plan.runs[index]);
  const std::atomic<bool>& stop = install_interrupt_handlers();
  err << fmt::format("sweep task {}: {} -> {}{}\n", index, r.architecture, r.out_dir,
                     r.resume_dir.empty() ? "" : " (continues from its checkpoint)");
  const auto summary = execute_run(r, &stop);
  out_stream << summary_line(summary) << std::endl;
  if (summary.interrupted) return interrupted_exit_code();
  return 0;
}

}  // namespace mindgraph::experiment
