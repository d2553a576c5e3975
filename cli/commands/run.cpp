// mindgraph run ARCH: docs/model.md's protocol (training, then test) and the run folder.
// Checkpoints every --checkpoint-every episodes; --resume DIR continues an interrupted run;
// SIGINT/SIGTERM stop it cleanly (exit 130/143). docs/robustness.md.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "live_options.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/interrupt.hpp"
#include "mindgraph/experiment/run_flags.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "run_options.hpp"

namespace {
using namespace mindgraph;

const mindgraph::cli::CommandSetup run_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "run",
      "Train an architecture (docs/model.md's protocol), then test it; writes a run folder "
      "(docs/outputs.md)");
  auto request = std::make_shared<experiment::RunRequest>();
  auto quiet = std::make_shared<bool>(false);
  sub->add_option("ARCH", request->architecture,
                  "architecture file (YAML); optional with --resume (the checkpoint's)")
      ->check(CLI::ExistingFile);
  cli::add_run_options(*sub, *request);
  sub->add_option("--out", request->out_dir, "output folder (default: results/NAME/seedSEED)");
  sub->add_option("--resume", request->resume_dir,
                  "continue the interrupted run in this folder from its checkpoint; options "
                  "not given are the checkpoint's (docs/robustness.md)");
  sub->add_flag("--quiet", *quiet, "no progress bar");
  auto live = std::make_shared<cli::LiveRequest>();
  cli::add_live_options(*sub, *live);
  return cli::Action{sub, [sub, request, quiet, live] {
                       if (request->architecture.empty() && request->resume_dir.empty()) {
                         // Member by member: GCC 12 warns (-Wmaybe-uninitialized, a false positive)
                         // on a braced Diagnostic temporary thrown from this lambda.
                         Diagnostic d;
                         d.where.file = "ARCH";
                         d.message = "no architecture file given";
                         d.expected = "mindgraph run ARCH [options], or mindgraph run --resume DIR";
                         throw InputError(std::move(d));
                       }
                       experiment::refuse_set_and_flag(*request);
                       request->progress = !*quiet;
                       // SIGINT/SIGTERM: stop at the next episode boundary, checkpoint, write what
                       // is done.
                       const std::atomic<bool>& stop = experiment::install_interrupt_handlers();
                       const auto live_run = cli::LiveRun::start(*sub, *live, *request);
                       const auto summary = experiment::execute_run(*request, &stop);
                       std::cout << experiment::summary_line(summary) << '\n';
                       if (live_run) live_run->linger(*live, stop);
                       if (summary.completed) return 0;
                       return experiment::interrupted_exit_code();
                     }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_run_command(CLI::App& app) { return run_command(app); }
