// Plugins: a good one (types usable from YAML, loading twice is fine), and the bad ones:
// missing file, not a library, no entry symbol, a duplicate type name (which the registry
// throws from a static initialiser: it must be reported, not end the program).
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/registry.hpp"

using namespace loader_test;

TEST_CASE("plugins: a good plugin registers its types, once", "[loader][plugins]") {
  const std::string path = MINDGRAPH_TEST_PLUGIN_GOOD;
  const mindgraph::PluginInfo& info = mindgraph::load_plugin(path);
  CHECK(info.name == "test_plugin");
  CHECK(info.path == fs::canonical(path).string());
  const auto* type = mindgraph::CodeletRegistry::global().find("test.plugin.scale");
  REQUIRE(type != nullptr);
  CHECK(type->origin == info.path);
  CHECK(mindgraph::TypeRegistry::global().find("test_plugin_point") != nullptr);
  // Types registered by the program itself keep their origin.
  CHECK(mindgraph::CodeletRegistry::global().find("test.source")->origin == "builtin");
  // Again, and under another spelling of the same path: no error, same result.
  const fs::path p(path);
  const std::string other = (p.parent_path() / ".." / p.parent_path().filename() / p.filename()).string();
  CHECK(&mindgraph::load_plugin(other) == &info);
  CHECK(&mindgraph::load_plugin(path) == &info);
  bool listed = false;
  for (const auto& l : mindgraph::loaded_plugins()) listed = listed || l.path == info.path;
  CHECK(listed);
}

TEST_CASE("plugins: listed in an architecture, relative to the file", "[loader][plugins]") {
  const std::string dir = scratch_dir("plugins_yaml");
  const std::string rel = fs::relative(MINDGRAPH_TEST_PLUGIN_GOOD, fs::path(dir) / "sub").string();
  const std::string text = "plugins: [" + rel + R"(]
memories:
  in: {type: double, initial: 3}
  out: double
  point: test_plugin_point
codelets:
  scale: {type: test.plugin.scale, params: {factor: 4}, inputs: {in: in}, outputs: {out: out}}
  points: {type: test.plugin.point_writer, outputs: {point: point}}
)";
  const std::string a = write_file(dir, "sub/a.yaml", text);
  const std::string b = write_file(dir, "sub/b.yaml", text);  // a second architecture
  for (const auto& file : {a, b}) {
    INFO(file);
    const auto arch = mindgraph::load_architecture(file);
    auto mind = mindgraph::build_mind(arch, 1);
    mind->step();
    CHECK(mind->memory("out").get<double>() == 12.0);
  }
  // A child file inherits its parent's plugins (paths relative to the parent).
  const std::string child = write_file(dir, "child.yaml", "extends: sub/a.yaml\n");
  CHECK(mindgraph::validate_architecture(child).empty());
}

TEST_CASE("plugins: a missing file is an error at its line", "[loader][plugins]") {
  const std::string dir = scratch_dir("plugins_missing");
  const std::string file = write_file(dir, "a.yaml", R"(name: x
plugins:
  - no_such_plugin.so
codelets:
  c: {type: nowhere.codelet}
)");
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 3, {"plugin file", "no_such_plugin.so", "not found"}));
  CHECK(find_problem(ds, file, 5, {"unknown codelet type", "plugin"}));
  CHECK_THROWS_AS(mindgraph::load_plugin("/no/such/libplugin.so"), mindgraph::InputError);
}

TEST_CASE("plugins: a library without the entry symbol is refused", "[loader][plugins]") {
  const std::string dir = scratch_dir("plugins_noentry");
  const std::string file =
      write_file(dir, "a.yaml", std::string("plugins: [") + MINDGRAPH_TEST_PLUGIN_NOENTRY + "]\n");
  for (int attempt = 0; attempt < 2; ++attempt) {
    const auto ds = mindgraph::validate_architecture(file);
    INFO(all_text(ds));
    CHECK(find_problem(ds, file, 1, {"no entry symbol mindgraph_plugin_v1", "MINDGRAPH_PLUGIN"}));
  }
  // It was never loaded into this process: its type is not registered.
  CHECK(mindgraph::CodeletRegistry::global().find("test.noentry.codelet") == nullptr);
}

TEST_CASE("plugins: a duplicate type name is an error, not a crash", "[loader][plugins]") {
  const std::string dir = scratch_dir("plugins_duplicate");
  const std::string file = write_file(
      dir, "a.yaml", std::string("name: dup\nplugins:\n  - ") + MINDGRAPH_TEST_PLUGIN_DUPLICATE + "\n");
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 3, {"registering its types", "'test.source'", "registered twice"}));
  try {
    mindgraph::load_plugin(MINDGRAPH_TEST_PLUGIN_TYPES, {"x.yaml", 4, 5, "plugins[0]"});
    FAIL("expected an InputError");
  } catch (const mindgraph::InputError& e) {
    REQUIRE(e.diagnostics().size() == 1);
    CHECK(e.diagnostics()[0].where.line == 4);
    CHECK(std::string(e.what()).find("registered twice") != std::string::npos);
  }
  // The registry is unchanged and the program goes on.
  CHECK(mindgraph::CodeletRegistry::global().find("test.source")->origin == "builtin");
}

TEST_CASE("plugins: a file that is not a library is an error", "[loader][plugins]") {
  const std::string dir = scratch_dir("plugins_notelf");
  write_file(dir, "libfake.so", "this is text, not ELF\n");
  const std::string file = write_file(dir, "a.yaml", "plugins: [libfake.so]\n");
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 1, {"cannot load plugin", "libfake.so"}));
}
