// Consent for native code on the command line: every command that loads architectures
// (validate, graph, run, evaluate, sweep, bench) refuses a plugin the file lists by path
// unless --allow-plugins is given — exit 2, at the entry's file:line, saying how to allow
// it, before anything is loaded or written — and loads a plugin listed by name from
// MINDGRAPH_PLUGIN_PATH without it.
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"

using namespace loader_test;

#ifdef MINDGRAPH_CLI
namespace {
std::string cli() { return quote(MINDGRAPH_CLI); }

/// M1 plus a plugin (the good test plugin: its types are not used, loading it is enough).
std::string m1_with_plugin(const std::string& entry) {
  return "extends: " + (fs::path(MINDGRAPH_SOURCE_DIR) / "architectures" / "m1.yaml").string() +
         "\nname: consent\nplugins:\n  - " + entry + "\n";
}
}  // namespace

TEST_CASE("cli consent: every loading command refuses a plugin path without --allow-plugins",
          "[loader][cli][plugins][security]") {
  const std::string dir = scratch_dir("cli_consent");
  const std::string arch = write_file(dir, "a.yaml", m1_with_plugin(MINDGRAPH_TEST_PLUGIN_GOOD));
  const std::string weights = write_file(dir, "w.csv", "0\n");
  const std::string out = dir + "/out";
  const std::string run_args = " --episodes 1 --max-steps 5 --test-episodes 1 --test-max-steps 5";
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"validate", "validate " + quote(arch)},
      {"graph", "graph " + quote(arch)},
      {"run", "run " + quote(arch) + run_args + " --quiet --out " + quote(out)},
      {"evaluate", "evaluate " + quote(arch) + " --weights " + quote(weights) + " --out " + quote(out)},
      {"sweep", "sweep " + quote(arch) + " --seeds 1" + run_args + " --out " + quote(out)},
      {"bench", "bench --m1 " + quote(arch) + " --episodes 1 --repetitions 1"},
  };
  for (const auto& [name, args] : commands) {
    INFO(name);
    const CommandResult r = run_command(cli() + " " + args, dir);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(arch + ":4:5: error: at 'plugins[0]'") != std::string::npos);
    CHECK(r.err.find("is a path to native code, which is loaded only with your consent") !=
          std::string::npos);
    CHECK(r.err.find("--allow-plugins") != std::string::npos);
    CHECK(r.err.find("internal error") == std::string::npos);
    CHECK_FALSE(fs::exists(out));  // nothing written
    // Each of them has the flag.
    const CommandResult help = run_command(cli() + " " + name + " --help", dir);
    CHECK(help.out.find("--allow-plugins") != std::string::npos);
  }
  // With consent: the plugin loads and the command goes on.
  CommandResult r = run_command(cli() + " validate --allow-plugins " + quote(arch), dir);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  r = run_command(cli() + " run --allow-plugins " + quote(arch) + run_args + " --quiet --out " +
                      quote(out),
                  dir);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK(fs::exists(fs::path(out) / "run.json"));
}

TEST_CASE("cli consent: a plugin named in the file is found in MINDGRAPH_PLUGIN_PATH",
          "[loader][cli][plugins][security]") {
  const std::string dir = scratch_dir("cli_consent_path");
  const std::string arch = write_file(dir, "a.yaml", m1_with_plugin("mindgraph_test_plugin"));
  // Not in the search path: refused, naming where it looked.
  CommandResult r =
      run_command("env -u MINDGRAPH_PLUGIN_PATH " + cli() + " validate " + quote(arch), dir);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(arch + ":4:") != std::string::npos);
  CHECK(r.err.find("plugin 'mindgraph_test_plugin' is not in the plugin search path") !=
        std::string::npos);
  CHECK(r.err.find("mindgraph/plugins") != std::string::npos);  // the installed folder
  // In it: loaded without --allow-plugins.
  r = run_command("MINDGRAPH_PLUGIN_PATH=" + quote(std::string("/nowhere:") + MINDGRAPH_TEST_PLUGIN_DIR) +
                      " " + cli() + " validate " + quote(arch),
                  dir);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out == arch + ": ok\n");
}
#endif
