// Plugins: consent (a path needs PluginPolicy::allow_any / --allow-plugins, a name is found
// in the plugin search path; without either nothing is loaded, through extends and --set
// too), registration through the MINDGRAPH_PLUGIN function (a good plugin, loading twice),
// and the bad ones: missing file, not a library, no entry symbol, another plugin interface,
// static registration, a throwing registration function, a duplicate type name — each an
// InputError naming the plugin, never the end of the program.
//
// The test cases that check that nothing was loaded come first: loading is once per
// process, and they use plugins no other test case loads.
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/registry.hpp"

using namespace loader_test;

namespace {
mindgraph::LoadOptions allow_all() {
  mindgraph::LoadOptions o;
  o.plugins.allow_any = true;
  return o;
}
mindgraph::LoadOptions search_test_plugins(bool allow_any = false) {
  mindgraph::LoadOptions o;
  o.plugins.allow_any = allow_any;
  o.plugins.search_path = {"/no/such/folder", MINDGRAPH_TEST_PLUGIN_DIR};
  return o;
}
bool loaded(const std::string& path) {
  for (const auto& p : mindgraph::loaded_plugins())
    if (p.path == fs::canonical(path).string()) return true;
  return false;
}
}  // namespace

TEST_CASE("plugins: without consent nothing is loaded, and the entry says how to allow it",
          "[loader][plugins][security]") {
  const std::string dir = scratch_dir("plugins_consent");
  // A path, and a name that is in the search path: the path is refused, so neither loads.
  const std::string file =
      write_file(dir, "a.yaml",
                 std::string("name: consent\nplugins:\n  - ") + MINDGRAPH_TEST_PLUGIN_STATIC +
                     "\n  - mindgraph_test_plugin\n");
  for (const auto& options : {mindgraph::LoadOptions{}, search_test_plugins()}) {
    const auto ds = mindgraph::validate_architecture(file, {}, options);
    INFO(all_text(ds));
    // The refusal (and, with no search path, the name not found) alone: nothing else ran.
    CHECK(ds.size() == (options.plugins.search_path.empty() ? 2u : 1u));
    CHECK(find_problem(ds, file, 3,
                       {"is a path to native code", "loaded only with your consent",
                        "--allow-plugins", "MINDGRAPH_PLUGIN_PATH"}));
    try {
      (void)mindgraph::load_architecture(file, {}, options);
      FAIL("expected an InputError");
    } catch (const mindgraph::InputError& e) {
      CHECK(std::string(e.what()).find("a.yaml:3:5") != std::string::npos);
    }
  }
  CHECK_FALSE(loaded(MINDGRAPH_TEST_PLUGIN_STATIC));
  CHECK_FALSE(loaded(MINDGRAPH_TEST_PLUGIN_GOOD));
  CHECK(mindgraph::CodeletRegistry::current().find("test.plugin.scale") == nullptr);
  CHECK(mindgraph::CodeletRegistry::current().find("test.static.proper") == nullptr);

  // Through extends: the entry is reported in the parent that lists it.
  const std::string parent = write_file(
      dir, "parent.yaml", std::string("plugins: [") + MINDGRAPH_TEST_PLUGIN_THROWING + "]\n");
  const std::string child = write_file(dir, "child.yaml", "extends: parent.yaml\nname: child\n");
  auto ds = mindgraph::validate_architecture(child);
  INFO(all_text(ds));
  CHECK(find_problem(ds, parent, 1, {"native code", "--allow-plugins"}));
  // Through --set: reported at the command line.
  const std::string plain = write_file(dir, "plain.yaml", "name: plain\n");
  ds = mindgraph::validate_architecture(
      plain, {std::string("plugins=[") + MINDGRAPH_TEST_PLUGIN_THROWING + "]"});
  INFO(all_text(ds));
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].where.file == "--set");
  CHECK(ds[0].str().find("--allow-plugins") != std::string::npos);
  CHECK_FALSE(loaded(MINDGRAPH_TEST_PLUGIN_THROWING));
}

TEST_CASE("plugins: a name is found in the search path, a name not there is an error",
          "[loader][plugins][security]") {
  const std::string dir = scratch_dir("plugins_names");
  const std::string file = write_file(dir, "a.yaml", R"(name: named
plugins: [mindgraph_test_plugin]
memories:
  in: {type: double, initial: 3}
  out: double
codelets:
  scale: {type: test.plugin.scale, params: {factor: 4}, inputs: {in: in}, outputs: {out: out}}
)");
  // Not in the (default, empty) search path: not found, nothing loaded.
  auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 2,
                     {"plugin 'mindgraph_test_plugin' is not in the plugin search path",
                      "libmindgraph_test_plugin.so", "--allow-plugins"}));
  CHECK_FALSE(loaded(MINDGRAPH_TEST_PLUGIN_GOOD));
  // In the search path: loaded without allow_any (the user put it there).
  const auto arch = mindgraph::load_architecture(file, {}, search_test_plugins());
  REQUIRE(arch.plugin_files.size() == 1);
  CHECK(fs::equivalent(arch.plugin_files[0], MINDGRAPH_TEST_PLUGIN_GOOD));
  auto mind = mindgraph::build_mind(arch, 1);
  mind->step();
  CHECK(mind->memory("out").get<double>() == 12.0);
  // A name that is not a safe name is refused as such.
  const std::string odd = write_file(dir, "odd.yaml", "plugins: [\".hidden\"]\n");
  ds = mindgraph::validate_architecture(odd, {}, search_test_plugins(true));
  INFO(all_text(ds));
  CHECK(find_problem(ds, odd, 1, {"plugin name '.hidden'", "starts with '.'"}));
  // The environment's search path: MINDGRAPH_PLUGIN_PATH's folders, then the installed one.
  ::setenv("MINDGRAPH_PLUGIN_PATH", (std::string("/a::") + MINDGRAPH_TEST_PLUGIN_DIR).c_str(), 1);
  const auto env = mindgraph::PluginPolicy::from_environment();
  ::unsetenv("MINDGRAPH_PLUGIN_PATH");
  REQUIRE(env.search_path.size() == 3);
  CHECK(env.search_path[0] == "/a");
  CHECK(env.search_path[1] == MINDGRAPH_TEST_PLUGIN_DIR);
  CHECK(env.search_path[2] == mindgraph::installed_plugin_dir());
  CHECK(mindgraph::installed_plugin_dir().ends_with("/mindgraph/plugins"));
  CHECK_FALSE(env.allow_any);
  CHECK(mindgraph::is_plugin_path("build/libx.so"));
  CHECK(mindgraph::is_plugin_path("libx.so"));
  CHECK_FALSE(mindgraph::is_plugin_path("curiosity"));
}

TEST_CASE("plugins: a good plugin registers its types, once", "[loader][plugins]") {
  const std::string path = MINDGRAPH_TEST_PLUGIN_GOOD;
  const mindgraph::PluginInfo& info = mindgraph::load_plugin(path);
  CHECK(info.name == "mindgraph_test_plugin");
  CHECK(info.path == fs::canonical(path).string());
  const auto* type = mindgraph::CodeletRegistry::current().find("test.plugin.scale");
  REQUIRE(type != nullptr);
  CHECK(type->origin == info.path);
  CHECK(mindgraph::TypeRegistry::current().find("test_plugin_point") != nullptr);
  // Types registered by the program itself keep their origin.
  CHECK(mindgraph::CodeletRegistry::current().find("test.source")->origin == "builtin");
  // Again, and under another spelling of the same path: no error, same result.
  const fs::path p(path);
  const std::string other =
      (p.parent_path() / ".." / p.parent_path().filename() / p.filename()).string();
  CHECK(&mindgraph::load_plugin(other) == &info);
  CHECK(&mindgraph::load_plugin(path) == &info);
  CHECK(loaded(path));
}

TEST_CASE("plugins: with consent, a path listed in an architecture, relative to the file",
          "[loader][plugins]") {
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
    const auto arch = mindgraph::load_architecture(file, {}, allow_all());
    auto mind = mindgraph::build_mind(arch, 1);
    mind->step();
    CHECK(mind->memory("out").get<double>() == 12.0);
  }
  // A child file inherits its parent's plugins (paths relative to the parent).
  const std::string child = write_file(dir, "child.yaml", "extends: sub/a.yaml\n");
  CHECK(mindgraph::validate_architecture(child, {}, allow_all()).empty());
}

TEST_CASE("plugins: a missing file is an error at its line", "[loader][plugins]") {
  const std::string dir = scratch_dir("plugins_missing");
  const std::string file = write_file(dir, "a.yaml", R"(name: x
plugins:
  - no_such_plugin.so
codelets:
  c: {type: nowhere.codelet}
)");
  const auto ds = mindgraph::validate_architecture(file, {}, allow_all());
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
    const auto ds = mindgraph::validate_architecture(file, {}, allow_all());
    INFO(all_text(ds));
    CHECK(find_problem(ds, file, 1,
                       {"has no entry symbol mindgraph_register()", "MINDGRAPH_PLUGIN(registry)"}));
  }
  // Its type never reached the registry.
  CHECK(mindgraph::CodeletRegistry::current().find("test.noentry.codelet") == nullptr);
}

TEST_CASE("plugins: registration from a static initialiser is refused, naming the type",
          "[loader][plugins]") {
  try {
    mindgraph::load_plugin(MINDGRAPH_TEST_PLUGIN_STATIC, {"x.yaml", 2, 3, "plugins[0]"});
    FAIL("expected an InputError");
  } catch (const mindgraph::InputError& e) {
    REQUIRE(e.diagnostics().size() == 1);
    CHECK(e.diagnostics()[0].where.line == 2);
    const std::string text = e.what();
    CHECK(text.find("codelet type 'test.static.codelet' from static initialisers") !=
          std::string::npos);
    CHECK(text.find("MINDGRAPH_PLUGIN(registry)") != std::string::npos);
  }
  // Neither its static type nor the one of its entry point is registered.
  CHECK(mindgraph::CodeletRegistry::current().find("test.static.codelet") == nullptr);
  CHECK(mindgraph::CodeletRegistry::current().find("test.static.proper") == nullptr);
}

TEST_CASE("plugins: a duplicate type name is an InputError naming plugin and type",
          "[loader][plugins]") {
  const std::string dir = scratch_dir("plugins_duplicate");
  const std::string file =
      write_file(dir, "a.yaml",
                 std::string("name: dup\nplugins:\n  - ") + MINDGRAPH_TEST_PLUGIN_DUPLICATE + "\n");
  const auto ds = mindgraph::validate_architecture(file, {}, allow_all());
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 3,
                     {"libmindgraph_test_plugin_duplicate.so", "registers names that exist already",
                      "codelet type 'test.source' (registered by builtin)"}));
  // All or nothing: the plugin's other, new type is not registered either.
  CHECK(mindgraph::CodeletRegistry::current().find("test.duplicate.newcomer") == nullptr);
  try {
    mindgraph::load_plugin(MINDGRAPH_TEST_PLUGIN_TYPES, {"x.yaml", 4, 5, "plugins[0]"});
    FAIL("expected an InputError");
  } catch (const mindgraph::InputError& e) {
    REQUIRE(e.diagnostics().size() == 1);
    CHECK(e.diagnostics()[0].where.line == 4);
    const std::string text = e.what();
    CHECK(text.find("codelet type 'test.source'") != std::string::npos);
    CHECK(text.find("world type 'test_world'") != std::string::npos);
  }
  // The registry is unchanged and the program goes on.
  CHECK(mindgraph::CodeletRegistry::current().find("test.source")->origin == "builtin");
}

TEST_CASE("plugins: a registration function that throws, another plugin interface",
          "[loader][plugins]") {
  try {
    mindgraph::load_plugin(MINDGRAPH_TEST_PLUGIN_THROWING);
    FAIL("expected an InputError");
  } catch (const mindgraph::InputError& e) {
    const std::string text = e.what();
    CHECK(text.find("failed while registering its types") != std::string::npos);
    CHECK(text.find("the plugin's configuration file is missing") != std::string::npos);
  }
  CHECK(mindgraph::CodeletRegistry::current().find("test.throwing.early") == nullptr);
  try {
    mindgraph::load_plugin(MINDGRAPH_TEST_PLUGIN_OLD_ABI);  // its function would abort()
    FAIL("expected an InputError");
  } catch (const mindgraph::InputError& e) {
    const std::string text = e.what();
    CHECK(text.find("was built for plugin interface " + std::to_string(MINDGRAPH_PLUGIN_ABI + 1)) !=
          std::string::npos);
    CHECK(text.find("rebuilt against this mindgraph") != std::string::npos);
  }
}

TEST_CASE("plugins: a file that is not a library is an error", "[loader][plugins]") {
  const std::string dir = scratch_dir("plugins_notelf");
  write_file(dir, "libfake.so", "this is text, not ELF\n");
  const std::string file = write_file(dir, "a.yaml", "plugins: [libfake.so]\n");
  const auto ds = mindgraph::validate_architecture(file, {}, allow_all());
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 1, {"cannot load plugin", "libfake.so"}));
}

TEST_CASE("plugins: a registry merged into the one in use adds all or nothing",
          "[loader][plugins]") {
  mindgraph::Registry incoming;
  incoming.add_world_type({"test_world_2", "", {}, {}, {}});
  incoming.add_world_type({"test_world", "", {}, {}, {}});
  CHECK_THROWS_WITH(mindgraph::Registry::current().merge(incoming, "a test"),
                    Catch::Contains("a test registers names that exist already: world type "
                                    "'test_world'"));
  CHECK(mindgraph::WorldRegistry::current().find("test_world_2") == nullptr);
}
