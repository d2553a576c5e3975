// mindgraph run ARCH: the spec's protocol (training, then test) and the run folder.
#include <csignal>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "protocol/run_job.hpp"
#include "protocol/run_options.hpp"

namespace {
using namespace mindgraph;

const cli::CommandRegistration run_command{30, [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "run", "Train an architecture with the spec's protocol, then test it; writes a run folder "
             "(docs/outputs.md)");
  auto request = std::make_shared<protocol::RunRequest>();
  auto quiet = std::make_shared<bool>(false);
  sub->add_option("ARCH", request->architecture, "architecture file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  protocol::add_run_options(*sub, *request);
  sub->add_option("--out", request->out_dir, "output folder (default: results/NAME/seedSEED)");
  sub->add_flag("--quiet", *quiet, "no progress bar");
  return cli::Action{sub, [request, quiet] {
    request->progress = !*quiet;
    const auto summary = protocol::execute_run(*request);
    std::cout << protocol::summary_line(summary) << '\n';
    return summary.completed ? 0 : 3;
  }};
}};

}  // namespace
