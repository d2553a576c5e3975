// mindgraph evaluate ARCH --weights FILE: the test phase only, with weights in the authors'
// format (for example their published weights, with the architectures/published/ files).
#include <iostream>
#include <memory>

#include "command.hpp"
#include "live_options.hpp"
#include "mindgraph/experiment/interrupt.hpp"
#include "mindgraph/experiment/run_flags.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "plugin_options.hpp"
#include "run_options.hpp"

namespace {
using namespace mindgraph;

const mindgraph::cli::CommandSetup evaluate_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "evaluate", "Test given weights (authors' format) with docs/model.md's test phase");
  auto request = std::make_shared<experiment::RunRequest>();
  sub->add_option("ARCH", request->architecture, "architecture file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--weights", request->weights_file,
                  "weight file: 5 lines (Stop, Up, Down, Left, Right), comma-separated")
      ->required();
  sub->add_option("--out", request->out_dir, "output folder (default: results/NAME/seedSEED)");
  sub->add_option("--test-episodes", request->test_episodes,
                  cli::run_key_help("test episodes", "test_episodes"))
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--test-max-steps", request->test_max_steps,
                  cli::run_key_help("steps per test episode", "test_max_steps"))
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--set", request->overrides, "override: path=value (repeatable)");
  cli::add_allow_plugins(*sub, request->allow_plugins);
  sub->add_option("--record", request->record,
                  "record these memories per test step: NAME[,NAME...] (docs/outputs.md)");
  sub->add_flag("--force", request->force,
                "replace the run in --out when it is of another configuration, a training "
                "run among them (docs/sweeps.md, identity)");
  auto live = std::make_shared<cli::LiveRequest>();
  cli::add_live_options(*sub, *live);
  return cli::Action{sub, [sub, request, live] {
                       experiment::refuse_set_and_flag(*request);
                       const auto live_run = cli::LiveRun::start(*sub, *live, *request);
                       const auto summary = experiment::execute_run(*request);
                       std::cout << experiment::summary_line(summary) << '\n';
                       if (live_run)
                         live_run->linger(*live, experiment::install_interrupt_handlers());
                       return 0;
                     }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_evaluate_command(CLI::App& app) {
  return evaluate_command(app);
}
