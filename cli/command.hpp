#pragma once
// A subcommand lives in its own file under commands/, which defines its add_*_command
// function; main.cpp calls each, in the order of --help:
//
//   mindgraph::cli::Action mindgraph::cli::add_validate_command(CLI::App& app) {
//     auto* sub = app.add_subcommand("validate", "Check architecture files");
//     auto files = std::make_shared<std::vector<std::string>>();
//     sub->add_option("FILE", *files, "...")->required();
//     return mindgraph::cli::Action{sub, [files] { ...; return 0; }};
//   }
//
// Exit codes (main.cpp): 0 ok; 2 bad input (mindgraph::InputError, CLI parse errors),
// with the messages on stderr; 1 internal error.
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace mindgraph::cli {

struct Action {
  CLI::App* subcommand;
  std::function<int()> run;
};

using CommandSetup = std::function<Action(CLI::App&)>;

// The subcommands, in the order of --help (main.cpp's list).
Action add_validate_command(CLI::App& app);
Action add_graph_command(CLI::App& app);
Action add_run_command(CLI::App& app);
Action add_codelets_command(CLI::App& app);
Action add_evaluate_command(CLI::App& app);
Action add_protocols_command(CLI::App& app);
Action add_view_command(CLI::App& app);
Action add_worlds_command(CLI::App& app);
Action add_sweep_command(CLI::App& app);
Action add_report_command(CLI::App& app);
Action add_results_command(CLI::App& app);
Action add_bench_command(CLI::App& app);

}  // namespace mindgraph::cli
