// mindgraph results SECTION: a results section of docs/ regenerated from run folders
// (docs/figures.md, "How mindgraph reports results"). It runs what is missing with this
// very program, then cli/report/mindgraph_results.py computes the section's data
// (docs/results/SECTION.json) and writes its tables into the page; --check compares.
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "python_script.hpp"

namespace {
using namespace mindgraph;

const mindgraph::cli::CommandSetup results_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "results", "Regenerate a results section of docs/ (its runs, data and tables)");
  auto section = std::make_shared<std::string>();
  auto runs = std::make_shared<std::string>();
  auto seeds = std::make_shared<std::string>();
  auto page = std::make_shared<std::string>();
  auto data = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(2);
  auto episodes = std::make_shared<std::int64_t>(0);
  auto max_steps = std::make_shared<std::int64_t>(0);
  auto test_episodes = std::make_shared<std::int64_t>(0);
  auto test_max_steps = std::make_shared<std::int64_t>(0);
  auto check = std::make_shared<bool>(false);
  auto check_page = std::make_shared<bool>(false);
  sub->add_option("SECTION", *section, "the section (multi_agent)")->required();
  sub->add_option("--runs", *runs, "folder of the section's run folders (default results/SECTION)");
  sub->add_option("--seeds", *seeds, "seeds, comma-separated (default: the section's five)");
  sub->add_option("--episodes", *episodes, "a shortened training (then give --page and --data)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-steps", *max_steps, "shorter training episodes")
      ->check(CLI::PositiveNumber);
  sub->add_option("--test-episodes", *test_episodes, "a shortened test phase")
      ->check(CLI::PositiveNumber);
  sub->add_option("--test-max-steps", *test_max_steps, "shorter test episodes")
      ->check(CLI::PositiveNumber);
  sub->add_option("--page", *page, "the page to write the tables into (default: the section's)");
  sub->add_option("--data", *data, "the data file (default docs/results/SECTION.json)");
  sub->add_option("--jobs", *jobs, "runs at once (default 2)")->check(CLI::PositiveNumber);
  auto* c = sub->add_flag("--check", *check,
                          "recompute from the run folders and compare with the committed files "
                          "(exit 1 on a difference)");
  sub->add_flag("--check-page", *check_page,
                "compare the page's tables with the committed data, no runs")
      ->excludes(c);
  return cli::Action{sub, [=] {
                       std::vector<std::string> args{cli::kPython,
                                                     cli::report_script("mindgraph_results.py"),
                                                     *section, "--jobs", std::to_string(*jobs)};
                       const auto opt = [&](const char* flag, const std::string& v) {
                         if (!v.empty()) args.insert(args.end(), {flag, v});
                       };
                       opt("--runs", *runs);
                       opt("--seeds", *seeds);
                       opt("--page", *page);
                       opt("--data", *data);
                       if (*episodes > 0) opt("--episodes", std::to_string(*episodes));
                       if (*test_episodes > 0)
                         opt("--test-episodes", std::to_string(*test_episodes));
                       if (*check) args.emplace_back("--check");
                       if (*check_page) args.emplace_back("--check-page");
                       opt("--mindgraph", cli::self_executable());
                       return cli::run_python(args);
                     }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_results_command(CLI::App& app) {
  return results_command(app);
}
