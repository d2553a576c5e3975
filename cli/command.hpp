#pragma once
// A subcommand registers itself from its own file:
//
//   static const mindgraph::cli::CommandRegistration validate_command{10, [](CLI::App& app) {
//     auto* sub = app.add_subcommand("validate", "Check architecture files");
//     auto files = std::make_shared<std::vector<std::string>>();
//     sub->add_option("FILE", *files, "...")->required();
//     return mindgraph::cli::Action{sub, [files] { ...; return 0; }};
//   }};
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

struct CommandRegistration {
  /// `order` sorts the subcommands in --help.
  CommandRegistration(int order, CommandSetup setup);
};

struct RegisteredCommand {
  int order;
  CommandSetup setup;
};
std::vector<RegisteredCommand>& registered_commands();

}  // namespace mindgraph::cli
