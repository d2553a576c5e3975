// Divergence is an error: a learning rate that makes the weights overflow, or a world whose
// numbers overflow, stops the run at the episode where it shows, with exit 4, a message
// naming the episode, the value and the likely cause, and a folder marked incomplete (no
// weight files full of nan). Never exit 0 with non-finite weights.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "robustness_helpers.hpp"

using namespace mindgraph::robustness;
namespace ex = mindgraph::experiment;

TEST_CASE("divergence: a too large learning rate stops the run with exit 4 and says why",
          "[robustness][divergence][fault]") {
  const auto dir = scratch_dir("diverge_alpha");
  const auto out = dir / "run";
  const auto r = run_mindgraph(
      {"run", source_path("architectures/experiments/exp04.yaml").string(), "--episodes", "400",
       "--set", "codelets.learner.params.alpha=0.01", "--out", out.string(), "--quiet"},
      dir / "log.txt");
  INFO(r.output);
  CHECK(r.code == ex::kExitDiverged);
  CHECK(r.output.find("the run diverged in train episode") != std::string::npos);
  CHECK(r.output.find("learning rate") != std::string::npos);
  REQUIRE(fs::exists(out / "run.json"));
  const auto info = nlohmann::json::parse(read_text(out / "run.json"));
  CHECK(info["completed"] == false);
  CHECK(info["diverged"]["phase"] == "train");
  CHECK(info["diverged"]["quantity"] == "a weight");
  CHECK(info["diverged"]["episode"].get<int>() >= 0);
  // No outputs of meaningless numbers: no weight files, no training tables, no tests.
  CHECK_FALSE(fs::exists(out / "weights_last.csv"));
  CHECK_FALSE(fs::exists(out / "train.csv"));
  CHECK_FALSE(fs::exists(out / "test.csv"));
}

TEST_CASE("divergence: the library throws RunDiverged naming the episode and the value",
          "[robustness][divergence]") {
  ex::ExperimentOptions o;
  o.overrides = {"codelets.learner.params.alpha=0.01"};
  o.run_values = {{"episodes", "400"}};
  ex::Experiment e(source_path("architectures/experiments/exp04.yaml").string(), o);
  std::int64_t finished = 0;
  e.on_episode_end([&](const ex::EpisodeStats&) { ++finished; });
  try {
    e.run();
    FAIL("the run did not diverge");
  } catch (const ex::RunDiverged& d) {
    CHECK(d.phase() == "train");
    CHECK(d.episode() == finished);  // the episode that showed it, not a later one
    CHECK_FALSE(std::isfinite(d.value()));
    CHECK_THAT(d.what(), Catch::Contains("episode " + std::to_string(finished)));
  }
}

TEST_CASE("divergence: a world whose numbers overflow is stopped too",
          "[robustness][divergence][fault]") {
  const auto dir = scratch_dir("diverge_world");
  const auto r = run_mindgraph({"run", source_path("architectures/experiments/exp04.yaml").string(),
                                "--episodes", "3", "--max-steps", "50", "--set",
                                "world.metabolism=1e308", "--out", (dir / "run").string(),
                                "--quiet"},
                               dir / "log.txt");
  INFO(r.output);
  // Either the loader refuses the value (exit 2) or the run stops at the overflow (exit 4);
  // never exit 0 with -inf summaries.
  CHECK((r.code == 2 || r.code == ex::kExitDiverged));
  CHECK(r.code != 0);
  if (r.code == ex::kExitDiverged) {
    // The world is named as the cause (the drive overflows first), not the learning rate.
    CHECK(r.output.find("the world's numbers") != std::string::npos);
    CHECK(r.output.find("learning rate") == std::string::npos);
  }
}

TEST_CASE("divergence: a diverged folder keeps its identity and no checkpoint",
          "[robustness][divergence][fault]") {
  const auto dir = scratch_dir("diverge_identity");
  const auto out = dir / "run";
  const std::vector<std::string> args = {
      "run", source_path("architectures/experiments/exp04.yaml").string(), "--episodes", "400",
      "--set", "codelets.learner.params.alpha=0.01", "--out", out.string(), "--quiet"};
  const auto r = run_mindgraph(args, dir / "log.txt");
  REQUIRE(r.code == ex::kExitDiverged);
  const auto info = nlohmann::json::parse(read_text(out / "run.json"));
  CHECK(info.contains("config_hash"));  // a sweep knows the folder as this configuration's
  CHECK(info["config"]["protocol"] == "grid_episodic");
  CHECK_FALSE(fs::exists(out / "checkpoint.bin"));  // it would resume into the divergence
  // The same command again is this configuration's folder: it runs (and diverges) again,
  // rather than being refused as another configuration's.
  const auto again = run_mindgraph(args, dir / "log2.txt");
  INFO(again.output);
  CHECK(again.code == ex::kExitDiverged);
  CHECK(again.output.find("older mindgraph") == std::string::npos);
}
