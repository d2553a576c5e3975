// An agent's `extends` that leads back to the experiment file (the file itself, or two
// experiment files whose agents extend each other, or an agent file whose own extends:
// brings the experiment's agents: back) is an extends cycle: exit 2 at the agents entry
// with file:line:col and the cycle, from validate, graph and run alike, and an InputError
// from load_architecture (Python's mg.load calls it). Before, each load checked agents: by
// loading the agents' files again, until the stack overflowed (exit 139).
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "../robustness/robustness_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/diagnostics.hpp"
#include "multi_agent_helpers.hpp"

using namespace mindgraph;
namespace fs = std::filesystem;

namespace {
bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const char* const kRun = "run: {protocol: multi_agent, episodes: 0, test_episodes: 1}\n";

/// validate, graph and run of `file`: each exit 2 with `message` in its output.
void check_commands(const fs::path& dir, const fs::path& file, const std::string& message) {
  const std::vector<std::vector<std::string>> commands = {
      {"validate", file.string()},
      {"graph", file.string()},
      {"run", file.string(), "--out", (dir / "out").string(), "--quiet"}};
  for (const auto& args : commands) {
    const auto r = robustness::run_mindgraph(args, dir / "log.txt");
    INFO(args[0] << ": " << r.output);
    CHECK(r.code == 2);
    CHECK(has(r.output, message));
  }
  CHECK_FALSE(fs::exists(dir / "out" / "run.json"));
}
}  // namespace

TEST_CASE("multi-agent extends cycle: an agent that extends its own file", "[multi_agent][fault]") {
  const auto dir = testing::ma_scratch("ma_cycle_self");
  const auto file = dir / "self.yaml";
  testing::write_file(
      file, std::string("name: SELF\nagents:\n  - {name: a, extends: self.yaml}\n") + kRun);
  check_commands(dir, file,
                 file.string() +
                     ":3:24: error: at 'agents[0].extends': extends cycle through agents: "
                     "agent 'a' extends 'self.yaml', which lists it (or leads back to it): "
                     "self.yaml -> self.yaml");
  try {
    (void)load_architecture(file.string());
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(has(e.what(), "self.yaml -> self.yaml"));
  }
}

TEST_CASE("multi-agent extends cycle: two experiment files whose agents extend each other",
          "[multi_agent][fault]") {
  const auto dir = testing::ma_scratch("ma_cycle_pair");
  testing::write_stand_agent(dir);
  testing::write_file(dir / "a.yaml", std::string("name: A\nagents:\n  - {name: x, extends: "
                                                  "stand.yaml}\n  - {name: y, extends: b.yaml}\n") +
                                          kRun);
  testing::write_file(dir / "b.yaml",
                      std::string("name: B\nagents:\n  - {name: z, extends: a.yaml}\n") + kRun);
  check_commands(dir, dir / "a.yaml", "a.yaml -> b.yaml -> a.yaml");
  const auto r = robustness::run_mindgraph({"validate", (dir / "a.yaml").string()}, dir / "v.txt");
  // Where: b.yaml's entry that closes the cycle, reached through a.yaml's entry y (line 4).
  CHECK(has(r.output, (dir / "b.yaml").string() + ":3:24: error:"));
  CHECK(has(r.output, "agent 'y' (" + (dir / "a.yaml").string() + ":4)"));
}

TEST_CASE("multi-agent extends cycle: an agent file whose extends: is the experiment",
          "[multi_agent][fault]") {
  // m.yaml extends the experiment (a plain extends, no cycle for the loader), so it inherits
  // agents: [{extends: m.yaml}] and names itself as its own agent.
  const auto dir = testing::ma_scratch("ma_cycle_parent");
  testing::write_file(dir / "exp.yaml",
                      std::string("name: EXP\nagents:\n  - {name: a, extends: m.yaml}\n") + kRun);
  testing::write_file(dir / "m.yaml", "extends: exp.yaml\nname: M\n");
  check_commands(dir, dir / "exp.yaml", "exp.yaml -> m.yaml -> m.yaml");
}
