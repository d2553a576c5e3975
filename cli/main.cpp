// mindgraph: the command-line program. Subcommands live in commands/, one file each.
#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "mindgraph/codelet.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/experiment/standard_library.hpp"

namespace mindgraph::cli {

namespace {
void print_nested(const std::exception& e, int depth) {
  std::cerr << std::string(static_cast<std::size_t>(depth) * 2, ' ') << e.what() << '\n';
  try {
    std::rethrow_if_nested(e);
  } catch (const std::exception& inner) {
    print_nested(inner, depth + 1);
  } catch (...) {
    std::cerr << "unknown nested exception\n";
  }
}
}  // namespace

bool refused_unknown_command(const CLI::App& app, int argc, char** argv, std::ostream& err) {
  if (argc < 2 || argv[1][0] == '-' || argv[1][0] == '\0') return false;
  const std::string word = argv[1];
  std::vector<std::string> names;
  std::size_t width = 0;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->check_name(word)) return false;
    names.push_back(sub->get_name());
    width = std::max(width, names.back().size());
  }
  // CLI11 alone would say "The following arguments were not expected: frob", which a new
  // user reads as a problem with the arguments, not with the command's name.
  const std::string hint = mindgraph::did_you_mean(word, names);
  err << "mindgraph: unknown command '" << word << "'" << (hint.empty() ? "" : "; " + hint)
      << "\ncommands:\n";
  for (const CLI::App* sub : app.get_subcommands({}))
    err << "  " << sub->get_name() << std::string(width + 2 - sub->get_name().size(), ' ')
        << sub->get_description() << '\n';
  err << "Run 'mindgraph COMMAND --help' for a command's options.\n";
  return true;
}

}  // namespace mindgraph::cli

int main(int argc, char** argv) {
  using namespace mindgraph::cli;
  // Every type an architecture file can name, in use for the whole program.
  mindgraph::experiment::StandardRegistry registry;
  CLI::App app{"mindgraph: cognitive architectures from YAML, run deterministically"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("mindgraph ") + MINDGRAPH_VERSION);
  std::vector<Action> actions;
  for (auto* add :
       {add_validate_command, add_graph_command, add_run_command, add_codelets_command,
        add_evaluate_command, add_protocols_command, add_view_command, add_worlds_command,
        add_sweep_command, add_report_command, add_results_command, add_bench_command})
    actions.push_back(add(app));
  if (refused_unknown_command(app, argc, argv, std::cerr)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    for (const auto& a : actions)
      if (a.subcommand->parsed()) return a.run();
    return 1;
  } catch (const mindgraph::InputError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const mindgraph::experiment::RunDiverged& e) {
    std::cerr << "mindgraph: " << e.what() << '\n';
    return mindgraph::experiment::kExitDiverged;
  } catch (const mindgraph::experiment::OutputError& e) {
    std::cerr << "mindgraph: " << e.what() << '\n';
    return mindgraph::experiment::kExitOutputError;
  } catch (const mindgraph::CodeletError& e) {
    // A codelet refusing its input (an index out of range from a memory): bad input, exit 2,
    // with the codelet and the cycle; anything else a codelet throws is a bug (exit 1).
    try {
      std::rethrow_if_nested(e);
    } catch (const mindgraph::InputError& input) {
      std::cerr << "mindgraph: " << e.what() << '\n' << input.what() << '\n';
      return 2;
    } catch (...) {
    }
    std::cerr << "mindgraph: internal error: ";
    print_nested(e, 0);
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // An I/O fault the command did not turn into an OutputError itself: still an output or
    // I/O fault (exit 5, docs/robustness.md), never "internal error".
    std::cerr << "mindgraph: " << e.what()
              << ". A file-system fault, not a bug: check that path (a folder of --out that is "
                 "a file, a read-only or pseudo file system, permissions, free space) and run "
                 "the command again\n";
    return mindgraph::experiment::kExitOutputError;
  } catch (const std::exception& e) {
    std::cerr << "mindgraph: internal error: ";
    print_nested(e, 0);
    return 1;
  }
}
