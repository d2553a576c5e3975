// The built program's loader commands: validate, graph, codelets (and --help on each).
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"

using namespace loader_test;

#ifdef MINDGRAPH_CLI
namespace {
const std::string kGood = R"(name: CLI
memories:
  k: double
  x: double
  pool: {type: double, container: max}
codelets:
  src: {type: test.source, outputs: {out: k}}
  add:
    type: test.add
    inputs: {a: {memory: x, previous: true}, b: k}
    outputs: {sum: x}
  p1: {type: test.source, outputs: {out: pool}}
  p2: {type: test.source, outputs: {out: pool}}
)";

std::string cli() { return quote(MINDGRAPH_CLI); }
std::string with_types() { return " --plugin " + quote(MINDGRAPH_TEST_PLUGIN_TYPES); }
}  // namespace

TEST_CASE("cli validate: ok files, bad files, --set", "[loader][cli]") {
  const std::string dir = scratch_dir("cli_validate");
  const std::string good = write_file(dir, "good.yaml", kGood);
  const std::string bad = write_file(dir, "bad.yaml", "memories: {a: doubel}\n");

  auto r = run_command(cli() + " validate" + with_types() + " " + quote(good), dir);
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out == good + ": ok\n");

  r = run_command(cli() + " validate" + with_types() + " " + quote(good) + " " + quote(bad), dir);
  CHECK(r.exit_code == 2);
  CHECK(r.out.find(good + ": ok") != std::string::npos);
  CHECK(r.err.find(bad + ":1:") != std::string::npos);
  CHECK(r.err.find("did you mean 'double'?") != std::string::npos);
  CHECK(r.err.find(bad + ": 1 problem") != std::string::npos);

  // --set before and after the file, repeated.
  r = run_command(cli() + " validate --set codelets.add.params.alpha=0.25" + with_types() + " " +
                      quote(good) + " --set codelets.src.enabled=true",
                  dir);
  INFO(r.err);
  CHECK(r.exit_code == 0);
  r = run_command(cli() + " validate" + with_types() + " " + quote(good) +
                      " --set codelets.ad.params.alpha=0.25",
                  dir);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("did you mean 'add'?") != std::string::npos);

  // A missing file is bad input, not an internal error.
  r = run_command(cli() + " validate " + quote(dir + "/nothing.yaml"), dir);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("not found") != std::string::npos);
}

TEST_CASE("cli graph: DOT that graphviz renders", "[loader][cli]") {
  const std::string dir = scratch_dir("cli_graph");
  const std::string good = write_file(dir, "good.yaml", kGood);
  const std::string out = dir + "/good.dot";
  auto r =
      run_command(cli() + " graph" + with_types() + " " + quote(good) + " -o " + quote(out), dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(out);
  std::stringstream dot;
  dot << in.rdbuf();
  CHECK(dot.str().find("digraph \"CLI\"") != std::string::npos);
  CHECK(dot.str().find("previous") != std::string::npos);
  r = run_command(cli() + " graph" + with_types() + " " + quote(good), dir);
  CHECK(r.out == dot.str());
  if (std::system("command -v dot >/dev/null 2>&1") == 0) {
    r = run_command("dot -Tsvg " + quote(out), dir);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("<svg") != std::string::npos);
  } else {
    WARN("graphviz 'dot' not installed: rendering not checked");
  }
  r = run_command(cli() + " graph" + with_types() + " " + quote(good) + " --set memories.k=vector",
                  dir);
  CHECK(r.exit_code == 2);
}

TEST_CASE("cli codelets: text, JSON and Markdown", "[loader][cli]") {
  const std::string dir = scratch_dir("cli_codelets");
  auto r = run_command(cli() + " codelets" + with_types(), dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("test.add") != std::string::npos);
  CHECK(r.out.find("param alpha: number in [0, 1] (modulable) = 0.5") != std::string::npos);
  CHECK(r.out.find("param count: int in [0, 100] = 1") != std::string::npos);

  r = run_command(cli() + " codelets --json" + with_types(), dir);
  REQUIRE(r.exit_code == 0);
  const YAML::Node json = YAML::Load(r.out);  // JSON is YAML
  REQUIRE(json.IsSequence());
  bool found = false;
  for (const auto& t : json) {
    if (t["type"].as<std::string>() != "test.add") continue;
    found = true;
    CHECK(t["role"].as<std::string>() == "test");
    CHECK(t["origin"].as<std::string>().find("mindgraph_test_types") != std::string::npos);
    CHECK(t["ports"].size() == 3);
    CHECK(t["ports"][0]["direction"].as<std::string>() == "input");
    CHECK(t["ports"][0]["type"].as<std::string>() == "double");
    CHECK(t["ports"][0]["required"].as<bool>());
    bool alpha = false;
    for (const auto& p : t["params"]) {
      if (p["name"].as<std::string>() != "alpha") continue;
      alpha = true;
      CHECK(p["default"].as<double>() == 0.5);
      CHECK(p["min"].as<double>() == 0.0);
      CHECK(p["max"].as<double>() == 1.0);
      CHECK(p["type"].as<std::string>() == "number");
      CHECK(p["modulable"].as<bool>());
    }
    CHECK(alpha);
  }
  CHECK(found);

  const std::string md = dir + "/codelets.md";
  r = run_command(cli() + " codelets --markdown" + with_types() + " -o " + quote(md), dir);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(md);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str().find("# Codelet catalogue") != std::string::npos);
  CHECK(text.str().find("### `test.add`") != std::string::npos);
  CHECK(text.str().find("| `mode` | string | `'signed'` | `signed` \\| `absolute` |") !=
        std::string::npos);

  r = run_command(cli() + " codelets --json --markdown", dir);
  CHECK(r.exit_code == 2);
}

TEST_CASE("cli: --help on the loader commands", "[loader][cli]") {
  const std::string dir = scratch_dir("cli_help");
  for (const char* command : {"validate", "graph", "codelets"}) {
    INFO(command);
    const auto r = run_command(cli() + " " + command + " --help", dir);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("--plugin") != std::string::npos);
  }
  CHECK(run_command(cli() + " validate --help", dir).out.find("--set") != std::string::npos);
}
#endif

TEST_CASE("cli: docs/codelets.md is the catalogue the built-in manifests give", "[loader][cli]") {
  // The page is generated (`mindgraph codelets --markdown -o docs/codelets.md`); a port or
  // parameter added without regenerating it fails here.
  const std::string dir = scratch_dir("codelets_doc");
  const std::string md = dir + "/codelets.md";
  const auto r = run_command(cli() + " codelets --markdown -o " + quote(md), dir);
  REQUIRE(r.exit_code == 0);
  const auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  const std::string committed = slurp(std::string(MINDGRAPH_SOURCE_DIR) + "/docs/codelets.md");
  REQUIRE_FALSE(committed.empty());
  CHECK(slurp(md) == committed);
}
