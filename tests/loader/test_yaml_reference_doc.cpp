// docs/yaml-reference.md documents every key the loader accepts: its key table must list
// exactly the loader's schema (architecture_schema()), with the same type and default.
#include <catch2/catch.hpp>
#include <fstream>
#include <map>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/experiment/standard_library.hpp"

using namespace loader_test;

namespace {
std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {  // skip the leading '|'
    if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (row[i] == '|') {
      const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? std::string{} : cell.substr(b, e - b + 1));
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return cells;
}
}  // namespace

TEST_CASE("docs: yaml-reference.md lists every key the loader accepts", "[loader][docs]") {
  std::ifstream in(fs::path(MINDGRAPH_SOURCE_DIR) / "docs" / "yaml-reference.md");
  REQUIRE(in);
  std::map<std::string, std::vector<std::string>> documented;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const auto cells = cells_of(line);
    REQUIRE(cells.size() >= 4);
    const std::string key = cells[0].substr(1, cells[0].size() - 2);  // strip backticks
    CHECK(documented.emplace(key, cells).second);
  }
  const auto& schema = mindgraph::architecture_schema();
  // The sections of the layers above (run:, record:) are documented as `section` rows:
  // those of the standard library, as the CLI registers them (the test program's registry
  // holds the loader tests' own section too).
  mindgraph::experiment::StandardRegistry standard;
  const auto sections = mindgraph::architecture_sections();
  CHECK(documented.size() == schema.size() + sections.size());
  for (const auto& section : sections) {
    INFO("section " << section.key);
    auto it = documented.find(section.key);
    REQUIRE(it != documented.end());
    CHECK(it->second[1] == "section");
    CHECK(it->second[3] == section.doc);
  }
  for (const auto& key : schema) {
    INFO("schema key " << key.path);
    auto it = documented.find(key.path);
    REQUIRE(it != documented.end());
    CHECK(it->second[1] == key.type);
    CHECK(it->second[2] == key.default_value);
    CHECK_FALSE(it->second[3].empty());
  }
  for (const auto& entry : documented) {
    // Not a structured binding: clang 14 cannot capture one in a lambda.
    const std::string& key = entry.first;
    INFO("documented key " << key);
    CHECK((std::any_of(schema.begin(), schema.end(),
                       [&](const mindgraph::SchemaKey& k) { return k.path == key; }) ||
           mindgraph::is_architecture_section(key)));
  }
}

TEST_CASE("docs: every schema key is accepted and every other key refused", "[loader][docs]") {
  // One architecture using each fixed key of the schema once (placeholders filled in).
  const std::string dir = scratch_dir("schema_keys");
  const std::string file = write_file(dir, "all.yaml", R"(name: all
model: m
description: d
extends: parent.yaml
plugins: []
world: {type: test_world}
memories:
  a: {type: double, initial: 1, external: true, group: g, groups: [h]}
  c: {type: double, container: max}
  s: double
codelets:
  w: {type: test.source, params: {value: 1}, outputs: {out: c}}
  x:
    type: test.add
    params: {alpha: {memory: a, previous: true}}
    inputs: {a: {memory: a, previous: true}, b: c}
    outputs: {sum: s}
    broadcast: [a]
    group: g
    groups: [h]
    threshold: 0
    enabled: true
    run_mode: cycle
    time_step_ms: 1
run:
  protocol: test_episodic
  episodes: 1
  max_steps: 1
  test_episodes: 1
  test_max_steps: 1
  seed: 1
  checkpoint_every: 1
  bindings: {reward: a}
record: {values: [a, "s:min+max"], stride: 1, test_stride: 1}
)");
  write_file(dir, "parent.yaml", "memories: {p: double}\n");
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(ds.empty());
  // An unknown key is refused at every level the loader checks.
  for (const std::string& at :
       {std::string(""), std::string("memories.a."), std::string("codelets.x."),
        std::string("codelets.x.inputs.a."), std::string("codelets.x.params.alpha."),
        std::string("run."), std::string("record.")}) {
    INFO("level '" << at << "'");
    const auto bad = mindgraph::validate_architecture(file, {at + "bogus_key=1"});
    CHECK(find_problem(bad, "--set", 0, {"unknown key 'bogus_key'"}));
  }
}
