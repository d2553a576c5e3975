// The program's registry (mindgraph/program_registry.hpp): a test makes a registry of its
// own and installs it; what an architecture can name is what the registry in use holds;
// plugins add to the registry in use (codelets, worlds, protocols, sections), all or
// nothing; a library's static initialisers register nothing.
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/builtins.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/program_registry.hpp"

using namespace loader_test;
using Catch::Matchers::Contains;

namespace {

class Doubler final : public mindgraph::Codelet {
 public:
  static constexpr auto ports() {
    return mindgraph::port_list(mindgraph::input(&Doubler::x_, "x", "a number"),
                                mindgraph::output(&Doubler::y_, "y", "twice x"));
  }
  static mindgraph::Manifest manifest() {
    return mindgraph::Manifest("registry_test.doubler", "y = 2 x").ports(ports());
  }
  explicit Doubler(const mindgraph::CodeletConfig& c) { mindgraph::bind_ports(*this, c); }
  void proc() override { y_.set(2 * *x_); }

 private:
  mindgraph::Input<double> x_;
  mindgraph::Output<double> y_;
};

mindgraph::LoadOptions allow_plugins() {
  mindgraph::LoadOptions o;
  o.plugins.allow_any = true;
  return o;
}

const char* kDoublerFile = R"(name: doubling
memories:
  x: {type: double, initial: 2}
  y: {type: double}
codelets:
  twice: {type: registry_test.doubler, inputs: {x: x}, outputs: {y: y}}
)";

}  // namespace

TEST_CASE("registry: a test's own registry is the one in use while it lives",
          "[loader][registry]") {
  mindgraph::Registry& program = mindgraph::Registry::current();
  REQUIRE(program.codelets().find("learning.linear_q") != nullptr);
  {
    mindgraph::Registry own;
    mindgraph::register_builtins(own);
    own.add_codelet<Doubler>();
    mindgraph::RegistryScope in_use(own);
    CHECK(&mindgraph::Registry::current() == &own);
    CHECK(mindgraph::CodeletRegistry::current().find("registry_test.doubler") != nullptr);
    // Only what was registered: the framework's types, not the codelet library's.
    CHECK(mindgraph::CodeletRegistry::current().find("learning.linear_q") == nullptr);
    CHECK(mindgraph::TypeRegistry::current().find("double") != nullptr);
    CHECK(mindgraph::TypeRegistry::current().find("grid_state") == nullptr);
    CHECK(mindgraph::WorldRegistry::current().find("external") != nullptr);
    CHECK(mindgraph::WorldRegistry::current().find("grid") == nullptr);
    CHECK(mindgraph::architecture_sections().empty());
  }
  CHECK(&mindgraph::Registry::current() == &program);
  CHECK(program.codelets().find("registry_test.doubler") == nullptr);
}

TEST_CASE("registry: an architecture loads and builds against the registry in use",
          "[loader][registry]") {
  const std::string dir = scratch_dir("registry_load");
  const std::string file = write_file(dir, "doubling.yaml", kDoublerFile);
  {
    mindgraph::Registry own;
    mindgraph::register_builtins(own);
    own.add_codelet<Doubler>();
    mindgraph::RegistryScope in_use(own);
    const auto ds = mindgraph::validate_architecture(file);
    INFO(all_text(ds));
    CHECK(ds.empty());
    auto mind = mindgraph::build_mind(mindgraph::load_architecture(file), 1);
    mind->step();
    CHECK(mind->memory("y").get<double>() == 4.0);
  }
  // The program's registry has no such type: the same file is an error there.
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 6, {"unknown codelet type 'registry_test.doubler'"}));
}

TEST_CASE(
    "registry: a plugin adds codelets, a world, a protocol and a section to the "
    "registry in use, and to no other",
    "[loader][registry][plugins]") {
  const std::string dir = scratch_dir("registry_plugin");
  const std::string file =
      write_file(dir, "notes.yaml",
                 std::string("plugins: [") + MINDGRAPH_TEST_PLUGIN_GOOD + "]\ntest_notes: 3\n");
  for (int round = 0; round < 2; ++round) {
    // A registry as a program that links only the framework and the experiment library.
    mindgraph::Registry own;
    mindgraph::register_builtins(own);
    mindgraph::experiment::register_builtins(own);
    mindgraph::RegistryScope in_use(own);
    CHECK(mindgraph::loaded_plugins().empty());
    const mindgraph::PluginInfo& info = mindgraph::load_plugin(MINDGRAPH_TEST_PLUGIN_TYPES);
    // Loaded again into a fresh registry, the plugin registers again (round 1).
    CHECK(own.codelets().find("test.source") != nullptr);
    CHECK(own.codelets().find("test.source")->origin == info.path);
    CHECK(own.worlds().find("test_world") != nullptr);
    CHECK(mindgraph::experiment::ProtocolRegistry::in(own).find("test_episodic") != nullptr);
    CHECK(own.sections().contains("test_notes"));
    REQUIRE(mindgraph::loaded_plugins().size() == 1);
    // The plugin's section checks files in the same pass as everything else.
    const auto ds = mindgraph::validate_architecture(file, {}, allow_plugins());
    INFO(all_text(ds));
    CHECK(find_problem(ds, file, 2, {"test_notes is not a mapping"}));
  }
}

TEST_CASE("registry: a top-level key no registered section owns is an unknown key",
          "[loader][registry]") {
  const std::string dir = scratch_dir("registry_sections");
  const std::string file = write_file(dir, "notes.yaml", "name: notes\ntest_notes: 3\n");
  mindgraph::Registry own;
  mindgraph::register_builtins(own);
  mindgraph::RegistryScope in_use(own);
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  CHECK(find_problem(ds, file, 2, {"test_notes"}));
  CHECK_FALSE(find_problem(ds, file, 2, {"is not a mapping"}));
}

TEST_CASE("registry: merge adds all or nothing, naming every name that exists",
          "[loader][registry]") {
  mindgraph::Registry target;
  mindgraph::register_builtins(target);
  mindgraph::experiment::register_builtins(target);
  mindgraph::Registry incoming;
  incoming.add_codelet<Doubler>();
  incoming.add_section({"run", "a second run section", {}});
  mindgraph::experiment::ProtocolRegistry::in(incoming).add(
      mindgraph::experiment::ProtocolType{{}, false, {}});
  mindgraph::experiment::ProtocolManifest episodic;
  episodic.name = "episodic";
  mindgraph::experiment::ProtocolRegistry::in(incoming).add({episodic, false, {}});
  CHECK_THROWS_WITH(target.merge(incoming, "a test"),
                    Contains("a test registers names that exist already") &&
                        Contains("section 'run' (registered already)") &&
                        Contains("protocol 'episodic' (registered already)"));
  CHECK(target.codelets().find("registry_test.doubler") == nullptr);
  // Nothing taken from `incoming` either: it can be mended and merged.
  CHECK(incoming.codelets().find("registry_test.doubler") != nullptr);

  mindgraph::Registry fine;
  fine.add_codelet<Doubler>();
  target.merge(fine, "a test");
  CHECK(target.codelets().find("registry_test.doubler")->origin == "a test");
  CHECK(fine.empty());
}

TEST_CASE(
    "registry: a plugin that registers from a static initialiser is refused in any "
    "registry",
    "[loader][registry][plugins]") {
  for (int round = 0; round < 2; ++round) {
    mindgraph::Registry own;
    mindgraph::register_builtins(own);
    mindgraph::RegistryScope in_use(own);
    CHECK_THROWS_WITH(mindgraph::load_plugin(MINDGRAPH_TEST_PLUGIN_STATIC),
                      Contains("codelet type 'test.static.codelet' from static initialisers"));
    CHECK(own.codelets().find("test.static.codelet") == nullptr);
    CHECK(own.codelets().find("test.static.proper") == nullptr);
  }
  CHECK(mindgraph::CodeletRegistry::current().find("test.static.codelet") == nullptr);
}
