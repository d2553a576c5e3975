// A protocol's run keys are declared once (protocol.hpp, add_settings_keys): every episodic
// protocol's manifest lists them in one order with its own defaults and wording, and
// settings_from fills each ProtocolSettings field from its own key, never a neighbour's.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "mindgraph/experiment/protocol.hpp"

namespace ex = mindgraph::experiment;

TEST_CASE("settings keys: each protocol lists them in order, with its own defaults",
          "[experiment][protocol]") {
  const auto& registry = ex::ProtocolRegistry::current();
  const std::vector<std::string> order{"episodes", "max_steps", "test_episodes", "test_max_steps",
                                       "seed"};
  for (const char* name : {"grid_episodic", "episodic", "multi_agent"}) {
    INFO(name);
    REQUIRE(registry.find(name) != nullptr);
    const ex::ProtocolManifest& m = registry.find(name)->manifest;
    REQUIRE(m.keys.size() >= order.size());
    for (std::size_t i = 0; i < order.size(); ++i) CHECK(m.keys[i].name == order[i]);
  }
  const auto default_of = [&](const char* protocol, const char* key) {
    return std::get<std::int64_t>(*registry.find(protocol)->manifest.key(key)->default_value);
  };
  CHECK(default_of("grid_episodic", "episodes") == 25000);
  CHECK(default_of("grid_episodic", "test_max_steps") == 8000);
  CHECK(default_of("episodic", "episodes") == 1000);
  CHECK(default_of("episodic", "test_episodes") == 10);
  CHECK(default_of("multi_agent", "seed") == 42);
  // Their own wording where it differs, the shared one elsewhere.
  const auto doc_of = [&](const char* protocol, const char* key) {
    return registry.find(protocol)->manifest.key(key)->doc;
  };
  CHECK(doc_of("grid_episodic", "test_episodes").find("50 fixed starts") != std::string::npos);
  CHECK(doc_of("episodic", "test_episodes").find("world's test starts") != std::string::npos);
  CHECK(doc_of("multi_agent", "seed").find("agent i's stream") != std::string::npos);
  CHECK(doc_of("episodic", "max_steps") == doc_of("grid_episodic", "max_steps"));
}

TEST_CASE("settings keys: settings_from fills each field from its own key",
          "[experiment][protocol]") {
  ex::RunConfig config;
  config.values = {{"episodes", mindgraph::ParamValue{std::int64_t{11}}},
                   {"max_steps", mindgraph::ParamValue{std::int64_t{22}}},
                   {"test_episodes", mindgraph::ParamValue{std::int64_t{33}}},
                   {"test_max_steps", mindgraph::ParamValue{std::int64_t{44}}},
                   {"seed", mindgraph::ParamValue{std::int64_t{55}}}};
  const ex::ProtocolSettings s = ex::settings_from(config);
  CHECK(s.episodes == 11);
  CHECK(s.max_steps == 22);
  CHECK(s.test_episodes == 33);
  CHECK(s.test_max_steps == 44);
  CHECK(s.seed == 55u);
}
