// mindgraph report RUN_DIR... : the paper's figures and findings per experiment and a summary
// across runs (an offline index.html). The plotting is matplotlib's
// (cli/report/mindgraph_report.py), run with Debian's /usr/bin/python3, which has
// python3-matplotlib. The script draws the architecture graphs with this very program
// (--mindgraph), so that it never picks another build's.
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "python_script.hpp"

namespace {
using namespace mindgraph;
using cli::kPython;

const mindgraph::cli::CommandSetup report_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "report", "The paper's figures and findings per experiment, and a summary page (index.html)");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("report");
  auto window = std::make_shared<int>(100);
  auto trace_test = std::make_shared<int>(0);
  auto formats = std::make_shared<std::string>("png,svg");
  auto heatmap_scale = std::make_shared<std::string>("linear");
  auto record_tests = std::make_shared<std::string>();
  auto per_run = std::make_shared<bool>(false);
  sub->add_option("RUN_DIR", *dirs, "run folders, or folders holding run folders (a sweep)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", *out, "output folder (default: report)");
  sub->add_option("--window", *window, "episodes per window of the training curves (default 100)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--trace-test", *trace_test, "test episode whose drive trace is plotted")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--formats", *formats, "figure formats, comma-separated (default png,svg)");
  sub->add_option("--heatmap-scale", *heatmap_scale,
                  "colour scale of each experiment's heat maps: linear or log (default linear)")
      ->check(CLI::IsMember({"linear", "log"}));
  sub->add_option("--record-tests", *record_tests,
                  "test episodes drawn from test_record.csv, comma-separated (default: first 3)");
  sub->add_flag("--per-run", *per_run, "also draw each run's own figures");
  return cli::Action{
      sub, [=] {
        std::vector<std::string> args{kPython, cli::report_script("mindgraph_report.py")};
        args.insert(args.end(), dirs->begin(), dirs->end());
        for (const std::string& a :
             {std::string("--out"), *out, std::string("--window"), std::to_string(*window),
              std::string("--trace-test"), std::to_string(*trace_test), std::string("--formats"),
              *formats, std::string("--heatmap-scale"), *heatmap_scale})
          args.push_back(a);
        if (!record_tests->empty()) args.insert(args.end(), {"--record-tests", *record_tests});
        if (*per_run) args.push_back("--per-run");
        if (const std::string self = cli::self_executable(); !self.empty())
          args.insert(args.end(), {"--mindgraph", self});
        return cli::run_python(args);
      }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_report_command(CLI::App& app) {
  return report_command(app);
}
