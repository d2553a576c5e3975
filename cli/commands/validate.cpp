// `mindgraph validate FILE... [--set path=value]... [--plugin LIB]... [--allow-plugins]`: loads and
// builds each architecture file and reports every problem (file:line:col, YAML path, what was found
// and expected). Prints "FILE: ok" per good file ("FILE: ok (1 warning)" when it has warnings,
// printed on stderr: input that runs, but probably not as meant); exit 2 when any file is bad.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/plugin.hpp"
#include "plugin_options.hpp"

namespace {

const mindgraph::cli::CommandSetup validate_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "validate",
      "Check architecture files: resolve extends and --set, check every key against the "
      "schema and the codelet manifests, build the mind; report all problems");
  auto files = std::make_shared<std::vector<std::string>>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto plugins = std::make_shared<std::vector<std::string>>();
  auto allow = std::make_shared<bool>(false);
  sub->add_option("FILE", *files, "Architecture files (YAML)")->required();
  sub->add_option("--set", *sets,
                  "Override a value before checking: path=value, value as YAML "
                  "(world.recharge=[1,2,3,4], codelets.learner.params.alpha=0.001, "
                  "world.stations[0].recharge=2); repeatable, applied to every FILE")
      ->allow_extra_args(false);
  sub->add_option("--plugin", *plugins, "Load this plugin library before checking (repeatable)")
      ->allow_extra_args(false);
  mindgraph::cli::add_allow_plugins(*sub, *allow);
  return mindgraph::cli::Action{
      sub, [files, sets, plugins, allow] {
        for (const auto& p : *plugins) mindgraph::load_plugin(p, {"--plugin", 0, 0, ""});
        int bad = 0;
        for (const auto& file : *files) {
          std::vector<mindgraph::Diagnostic> warnings;
          const auto problems = mindgraph::validate_architecture(
              file, *sets, mindgraph::cli::load_options(*allow), &warnings);
          // Warnings leave the file good (exit 0): printed first, then the errors, if any.
          for (const auto& w : warnings) std::cerr << w.warning_str() << '\n';
          if (problems.empty()) {
            std::cout << file << ": ok";
            if (!warnings.empty())
              std::cout << " (" << warnings.size()
                        << (warnings.size() == 1 ? " warning)" : " warnings)");
            std::cout << '\n';
            continue;
          }
          ++bad;
          for (const auto& d : problems) std::cerr << d.str() << '\n';
          std::cerr << file << ": " << problems.size()
                    << (problems.size() == 1 ? " problem\n" : " problems\n");
        }
        std::cout.flush();
        return bad == 0 ? 0 : 2;
      }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_validate_command(CLI::App& app) {
  return validate_command(app);
}
