// Protocols are registered like codelets: `run:` is checked against the manifest of the
// protocol it names, in validate's one pass, with file:line:col and did-you-mean; the
// catalogue docs/protocols.md is what the registered manifests give.
#include <catch2/catch.hpp>

#include "../loader/loader_helpers.hpp"
#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/experiment/protocol_catalogue.hpp"

using namespace loader_test;
namespace ex = mindgraph::experiment;

namespace {
std::string m1_path() { return std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/m1.yaml"; }

std::string child(const std::string& body) {
  return "extends: " + m1_path() + "\nname: CHILD\n" + body;
}
}  // namespace

TEST_CASE("protocols: grid_episodic is registered, the default, with its keys and roles",
          "[experiment][protocol]") {
  const auto& registry = ex::ProtocolRegistry::current();
  REQUIRE(registry.find("grid_episodic") != nullptr);
  CHECK(registry.default_name() == "grid_episodic");
  const ex::ProtocolManifest& m = registry.find("grid_episodic")->manifest;
  CHECK(m.world == "grid");
  for (const char* key :
       {"episodes", "max_steps", "test_episodes", "test_max_steps", "seed", "checkpoint_every"})
    CHECK(m.key(key) != nullptr);
  REQUIRE(m.role("weights") != nullptr);
  CHECK(m.role("weights")->type_name() == "matrix");
  CHECK_FALSE(m.role("epsilon")->required);
  CHECK(m.role("reward")->required);
  CHECK(mindgraph::is_architecture_section("run"));
  CHECK(mindgraph::is_architecture_section("record"));
}

TEST_CASE(
    "protocols: validate rejects unknown protocols, keys and roles, unbound roles and "
    "wrong role types, all in one pass",
    "[experiment][protocol]") {
  const std::string dir = scratch_dir("protocol_validate");
  SECTION("unknown protocol, with did-you-mean") {
    const std::string text = child("run: {protocol: grid_episodc}\n");
    const auto file = write_file(dir, "unknown.yaml", text);
    const auto ds = mindgraph::validate_architecture(file);
    CHECK(find_problem(ds, file, line_of(text, "grid_episodc"),
                       {"unknown protocol 'grid_episodc'", "did you mean 'grid_episodic'"}));
  }
  SECTION("unknown key, bad value, unknown role, unknown memory and wrong type together") {
    const std::string text = child(
        "run:\n"
        "  episods: 10\n"
        "  max_steps: -3\n"
        "  bindings:\n"
        "    rewrd: reward\n"
        "    drive: action\n"
        "    weights: wieghts\n");
    const auto file = write_file(dir, "many.yaml", text);
    const auto ds = mindgraph::validate_architecture(file);
    INFO(all_text(ds));
    CHECK(ds.size() == 5);
    CHECK(find_problem(ds, file, line_of(text, "episods"),
                       {"unknown key 'episods' in run", "did you mean 'episodes'"}));
    CHECK(find_problem(ds, file, line_of(text, "max_steps"), {"run.max_steps", "found -3"}));
    CHECK(find_problem(ds, file, line_of(text, "rewrd"),
                       {"protocol 'grid_episodic' has no role 'rewrd'", "did you mean 'reward'"}));
    CHECK(find_problem(
        ds, file, line_of(text, "drive: action"),
        {"memory 'action' bound to role 'drive'", "holds int", "a plain memory of type double"}));
    CHECK(find_problem(ds, file, line_of(text, "wieghts"),
                       {"names unknown memory 'wieghts'", "did you mean 'weights'"}));
  }
  SECTION("a renamed memory leaves its role unbound") {
    const std::string text = child(
        "memories: {reward: ~, pay: double}\n"
        "codelets: {reward: {outputs: {reward: pay}}}\n"
        "run: {bindings: {reward: ~}}\n");
    const auto file = write_file(dir, "renamed.yaml", text);
    const auto ds = mindgraph::validate_architecture(file);
    INFO(all_text(ds));
    CHECK(find_problem(ds, file, -1, {"needs a memory for role 'reward'", "unbound"}));
  }
  SECTION("a protocol for another world") {
    const std::string text = "name: NOWORLD\nmemories: {x: double}\nrun: {episodes: 1}\n";
    const auto file = write_file(dir, "noworld.yaml", text);
    const auto ds = mindgraph::validate_architecture(file);
    CHECK(find_problem(ds, file, -1, {"drives a grid world", "declares none"}));
  }
  SECTION("the good file passes") { CHECK(mindgraph::validate_architecture(m1_path()).empty()); }
}

TEST_CASE("protocols: what validate rejects, the Experiment (run) rejects with the same words",
          "[experiment][protocol]") {
  const std::string dir = scratch_dir("protocol_run");
  const std::string text = child("run: {bindings: {drive: action}}\n");
  const auto file = write_file(dir, "wrong_type.yaml", text);
  try {
    ex::Experiment exp(file);
    FAIL("no error");
  } catch (const mindgraph::InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("wrong_type.yaml:" +
                                         std::to_string(line_of(text, "drive: action"))));
    CHECK_THAT(e.what(), Catch::Contains("memory 'action' bound to role 'drive'"));
  }
  ex::ExperimentOptions flags;
  flags.run_values = {{"episode", "3"}, {"max_steps", "-1"}};
  try {
    ex::Experiment exp(m1_path(), flags);
    FAIL("no error");
  } catch (const mindgraph::InputError& e) {
    CHECK_THAT(e.what(),
               Catch::Contains("--episode") && Catch::Contains("did you mean 'episodes'"));
    // Named as the flag is typed (--max-steps), whatever the key's spelling in run_values.
    CHECK_THAT(e.what(), Catch::Contains("--max-steps") && Catch::Contains("found -1"));
  }
}

TEST_CASE("protocols: the catalogue as JSON and text", "[experiment][protocol]") {
  const std::string json = ex::protocol_catalogue_json("grid_episodic");
  CHECK_THAT(json, Catch::Contains("\"name\": \"grid_episodic\"") &&
                       Catch::Contains("\"type\": \"matrix\""));
  CHECK_THAT(ex::protocol_catalogue_markdown(), Catch::Contains("## `grid_episodic` (default)"));
  CHECK_THROWS_AS(ex::protocol_catalogue_text("bogus"), mindgraph::InputError);
}

#ifdef MINDGRAPH_CLI
TEST_CASE("protocols: the CLI validates with exit 2 and lists the protocols",
          "[experiment][protocol][cli]") {
  const std::string dir = scratch_dir("protocol_cli");
  const std::string text = child("run: {protocol: banana}\n");
  const auto file = write_file(dir, "banana.yaml", text);
  auto r = run_command(quote(MINDGRAPH_CLI) + " validate " + quote(file), dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err,
             Catch::Contains("banana.yaml:" + std::to_string(line_of(text, "banana")) + ":") &&
                 Catch::Contains("unknown protocol 'banana'"));
  r = run_command(quote(MINDGRAPH_CLI) + " run " + quote(file) + " --episodes 1", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown protocol 'banana'"));
  r = run_command(quote(MINDGRAPH_CLI) + " protocols --json", dir);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("\"grid_episodic\""));
  r = run_command(quote(MINDGRAPH_CLI) + " protocols nope", dir);
  CHECK(r.exit_code == 2);
}

TEST_CASE("protocols: docs/protocols.md is the catalogue the program's manifests give",
          "[experiment][protocol][docs]") {
  // Regenerate with: mindgraph protocols --markdown -o docs/protocols.md. (The program's,
  // not this test program's: the loader tests register a protocol of their own.)
  const std::string dir = scratch_dir("protocol_doc");
  const auto r = run_command(quote(MINDGRAPH_CLI) + " protocols --markdown", dir);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(std::string(MINDGRAPH_SOURCE_DIR) + "/docs/protocols.md", std::ios::binary);
  std::stringstream committed;
  committed << in.rdbuf();
  CHECK(committed.str() == r.out);
}
#endif
