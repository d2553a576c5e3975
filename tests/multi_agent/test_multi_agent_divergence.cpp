// A diverging agent stops a multi-agent run as a single-agent divergence does
// (tests/robustness/test_divergence.cpp): exit 4, a message naming the agent, its file, the
// episode, the quantity and the likely cause; run.json marked incomplete with the run's
// config_hash and a `diverged` object; no agent file (no weights of nan) left to pass for a
// result. Before, the run exited 0 with -nan in agents/<name>/weights_last.csv.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../robustness/robustness_helpers.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "multi_agent_helpers.hpp"

namespace fs = std::filesystem;
namespace rb = mindgraph::robustness;
namespace mt = mindgraph::testing;

namespace {
bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// Two M1 agents (EXP04); agent b's architecture is changed by `b_set` (a --set value).
fs::path write_diverging(const fs::path& dir, const std::string& b_set) {
  const std::string exp04 = rb::source_path("architectures/experiments/exp04.yaml").string();
  const auto file = dir / "diverging.yaml";
  mt::write_file(file, "name: MA_DIVERGING\nagents:\n  - {name: a, extends: " + exp04 +
                           "}\n  - {name: b, extends: " + exp04 + ", set: [\"" + b_set +
                           "\"]}\nrun: {protocol: multi_agent, episodes: 400, max_steps: 300, "
                           "test_episodes: 2, test_max_steps: 100}\n");
  return file;
}

const char* const kAgentFiles[] = {"train.csv", "train_visits.csv", "train_station_visits.csv",
                                   "test.csv",  "weights_last.csv", "weights_best.csv"};
}  // namespace

TEST_CASE("multi-agent divergence: a too large learning rate is exit 4 naming the agent",
          "[multi_agent][divergence][fault]") {
  const auto dir = mt::ma_scratch("ma_diverge_alpha");
  const auto file = write_diverging(dir, "codelets.learner.params.alpha=0.05");
  const auto out = dir / "run";
  const auto r =
      rb::run_mindgraph({"run", file.string(), "--out", out.string(), "--quiet"}, dir / "log.txt");
  INFO(r.output);
  CHECK(r.code == mindgraph::experiment::kExitDiverged);
  CHECK(contains(r.output, "mindgraph: the run diverged in train episode "));
  CHECK(contains(r.output, ": agent 'b' ("));
  CHECK(contains(r.output, "exp04.yaml): a weight is "));
  CHECK(contains(r.output, "learning rate"));
  CHECK_FALSE(contains(r.output, "agent 'a'"));
  REQUIRE(fs::exists(out / "run.json"));
  const auto info = nlohmann::json::parse(rb::read_text(out / "run.json"));
  CHECK(info["completed"] == false);
  CHECK(info["diverged"]["phase"] == "train");
  CHECK(info["diverged"]["quantity"] == "agent 'b': a weight");
  CHECK(info["diverged"]["episode"].get<int>() >= 0);
  CHECK(info["diverged"]["episode"].get<int>() < 400);
  // The folder keeps its identity: a sweep or a rerun knows it as this configuration's.
  REQUIRE(info.contains("config_hash"));
  CHECK(info["config_hash"].get<std::string>().size() == 16);
  CHECK(info["config"]["protocol"] == "multi_agent");
  CHECK(contains(info.value("error", std::string{}), "agent 'b'"));
  // Nothing of meaningless numbers: no agent files, no interactions.
  for (const char* agent : {"a", "b"})
    for (const char* f : kAgentFiles) {
      INFO(agent << "/" << f);
      CHECK_FALSE(fs::exists(out / "agents" / agent / f));
    }
  CHECK_FALSE(fs::exists(out / "interactions.csv"));

  // The same run again gets the same identity; files of an earlier good run in the folder
  // do not survive a divergence to pass for its results.
  fs::create_directories(out / "agents" / "b");
  rb::write_text(out / "agents" / "b" / "weights_last.csv", "1,2\n");
  rb::write_text(out / "interactions.csv", "phase\n");
  const auto again =
      rb::run_mindgraph({"run", file.string(), "--out", out.string(), "--quiet"}, dir / "log2.txt");
  CHECK(again.code == mindgraph::experiment::kExitDiverged);
  const auto info2 = nlohmann::json::parse(rb::read_text(out / "run.json"));
  CHECK(info2["config_hash"] == info["config_hash"]);
  CHECK_FALSE(fs::exists(out / "agents" / "b" / "weights_last.csv"));
  CHECK_FALSE(fs::exists(out / "interactions.csv"));
}

TEST_CASE("multi-agent divergence: a world whose numbers overflow blames the world",
          "[multi_agent][divergence][fault]") {
  const auto dir = mt::ma_scratch("ma_diverge_world");
  const auto file = write_diverging(dir, "world.metabolism=1e308");
  const auto out = dir / "run";
  const auto r =
      rb::run_mindgraph({"run", file.string(), "--out", out.string(), "--quiet"}, dir / "log.txt");
  INFO(r.output);
  // The agents must share a grid (only the needs may differ), so metabolism is allowed.
  CHECK(r.code == mindgraph::experiment::kExitDiverged);
  CHECK(contains(r.output, "the run diverged in train episode "));
  CHECK(contains(
      r.output,
      ": agent 'b' (" + rb::source_path("architectures/experiments/exp04.yaml").string() + "): "));
  CHECK(contains(r.output, "the world's numbers"));
  CHECK_FALSE(contains(r.output, "learning rate"));
  const auto info = nlohmann::json::parse(rb::read_text(out / "run.json"));
  CHECK(info["completed"] == false);
  CHECK(contains(info["diverged"]["quantity"].get<std::string>(), "agent 'b': "));
  CHECK_FALSE(fs::exists(out / "agents" / "b" / "weights_last.csv"));
  CHECK_FALSE(fs::exists(out / "agents" / "a" / "weights_last.csv"));
}

TEST_CASE("multi-agent divergence: a run that does not diverge still completes with its hash",
          "[multi_agent][divergence]") {
  const auto dir = mt::ma_scratch("ma_diverge_none");
  const auto file = write_diverging(dir, "codelets.learner.params.alpha=0.0001");
  const auto out = dir / "run";
  const auto r = rb::run_mindgraph(
      {"run", file.string(), "--out", out.string(), "--quiet", "--episodes", "5"}, dir / "log.txt");
  INFO(r.output);
  CHECK(r.code == 0);
  const auto info = nlohmann::json::parse(rb::read_text(out / "run.json"));
  CHECK(info["completed"] == true);
  CHECK_FALSE(info.contains("diverged"));
  CHECK(info["config_hash"].get<std::string>().size() == 16);
  CHECK(fs::is_regular_file(out / "agents" / "b" / "weights_last.csv"));
  CHECK_FALSE(contains(rb::read_text(out / "agents" / "b" / "weights_last.csv"), "nan"));
}
