// The command line as a new user meets it (issue 15, point 7): an unknown command is named
// and the commands listed; `codelets TYPE` shows one manifest; the help gives the defaults
// a run would use and says that a file's run: value wins; checkpoint_every has one default
// in code, help and docs; a mistyped --set key gets a did-you-mean wherever it is.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "../loader/loader_helpers.hpp"
#include "mindgraph/experiment/checkpoint.hpp"

using namespace loader_test;

#ifdef MINDGRAPH_CLI
namespace {
std::string cli() { return quote(MINDGRAPH_CLI); }
std::string m1() { return quote(std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/m1.yaml"); }
bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}
}  // namespace

TEST_CASE("cli: an unknown command is named and the commands are listed", "[cli][usability]") {
  const std::string dir = scratch_dir("cli_unknown_command");
  const CommandResult r = run_command(cli() + " frob", dir);
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK(has(r.err, "mindgraph: unknown command 'frob'\ncommands:\n"));
  for (const char* name : {"validate", "graph", "run", "evaluate", "sweep", "codelets", "report"})
    CHECK(has(r.err, std::string("\n  ") + name + " "));
  CHECK_FALSE(has(r.err, "were not expected"));

  const CommandResult typo = run_command(cli() + " valdate " + m1(), dir);
  CHECK(typo.exit_code == 2);
  CHECK(has(typo.err, "unknown command 'valdate'; did you mean 'validate'?"));

  // Known commands and flags are untouched.
  CHECK(run_command(cli() + " --version", dir).exit_code == 0);
  CHECK(run_command(cli() + " validate " + m1(), dir).exit_code == 0);
}

TEST_CASE("cli: codelets TYPE prints that manifest only, an unknown type is an error",
          "[cli][usability]") {
  const std::string dir = scratch_dir("cli_codelets_one");
  const CommandResult one = run_command(cli() + " codelets learning.linear_q", dir);
  INFO(one.err);
  CHECK(one.exit_code == 0);
  CHECK(one.out.rfind("learning.linear_q", 0) == 0);
  CHECK(has(one.out, "param alpha"));
  CHECK_FALSE(has(one.out, "motor.grid"));
  CHECK_FALSE(has(one.out, "sensing.battery"));

  const CommandResult json = run_command(cli() + " codelets --json motor.grid", dir);
  CHECK(json.exit_code == 0);
  CHECK(has(json.out, "\"type\": \"motor.grid\""));
  CHECK_FALSE(has(json.out, "learning.linear_q"));

  const CommandResult bad = run_command(cli() + " codelets learning.linear_qq", dir);
  CHECK(bad.exit_code == 2);
  CHECK(has(bad.err, "no codelet type 'learning.linear_qq'"));
  CHECK(has(bad.err, "did you mean 'learning.linear_q'?"));
  CHECK(bad.out.empty());
}

TEST_CASE("cli: help shows the defaults a run uses and that the file's run: wins",
          "[cli][usability]") {
  const std::string dir = scratch_dir("cli_help_defaults");
  const CommandResult run = run_command(cli() + " run --help", dir);
  CHECK(run.exit_code == 0);
  CHECK(has(run.out, "training episodes (default: the file's run.episodes, else 25000)"));
  CHECK(has(run.out, "(default: the file's run.max_steps, else 5000)"));
  CHECK(has(run.out, "(default: the file's run.test_episodes, else 50)"));
  CHECK(has(run.out, "(default: the file's run.test_max_steps, else 8000)"));
  CHECK(has(run.out, "(default: the file's run.seed, else 42)"));
  const CommandResult evaluate = run_command(cli() + " evaluate --help", dir);
  CHECK(has(evaluate.out, "(default: the file's run.test_episodes, else 50)"));
  const CommandResult sweep = run_command(cli() + " sweep --help", dir);
  CHECK(has(sweep.out, "training episodes (default: the file's run.episodes, else 25000)"));
}

TEST_CASE("cli: checkpoint_every has one default in code, help and docs", "[cli][usability]") {
  const std::string def = std::to_string(mindgraph::experiment::kDefaultCheckpointEvery);
  const std::string dir = scratch_dir("cli_checkpoint_default");
  const CommandResult run = run_command(cli() + " run --help", dir);
  CHECK(has(run.out, "run.checkpoint_every, else " + def + "; 0: none"));
  const std::string src = MINDGRAPH_SOURCE_DIR;
  CHECK(has(slurp(src + "/docs/robustness.md"), "`--checkpoint-every K` (default **" + def + "**"));
  CHECK(has(slurp(src + "/docs/protocols.md"), "| `checkpoint_every` | int >= 0 | " + def + " |"));

  // A file's run.checkpoint_every is the run's (it was ignored for the CLI's default): a
  // negative one is refused at its line like any other run: value.
  const std::string arch = write_file(dir, "a.yaml",
                                      "extends: " + std::string(MINDGRAPH_SOURCE_DIR) +
                                          "/architectures/m1.yaml\nrun:\n  checkpoint_every: -3\n");
  const CommandResult bad = run_command(cli() + " validate " + quote(arch), dir);
  INFO(bad.err);
  CHECK(bad.exit_code == 2);
  CHECK(has(bad.err, "a.yaml:3:"));
  CHECK(has(bad.err, "checkpoint_every"));
}

TEST_CASE("cli: a mistyped --set key gets a did-you-mean wherever it is", "[cli][usability]") {
  const std::string dir = scratch_dir("cli_set_typos");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"nmae=x", "did you mean 'name'?"},
      {"codelets.lerner.params.alpha=0.1", "did you mean 'learner'?"},
      {"codelets.learner.params.alfa=0.1", "did you mean 'alpha'?"},
      {"codelets.learner.paramz.alpha=0.1", "did you mean 'params'?"},
      {"memories.wieghts.type=matrix", "did you mean 'weights'?"},
      {"run.episode=5", "did you mean 'episodes'?"},
      {"world.widht=5", "did you mean 'width'?"},
  };
  for (const auto& [set, hint] : cases) {
    INFO("--set " << set);
    const CommandResult r = run_command(cli() + " validate " + m1() + " --set " + quote(set), dir);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(has(r.err, "--set"));
    CHECK(has(r.err, hint));
    CHECK_FALSE(has(r.err, "internal error"));
  }
}
#endif
