// A flag and a --grid or --set key on the same run: setting (docs/sweeps.md): the flag
// wins over the file's run: values, so `--grid run.seed=1,2` (with --seeds, which every
// sweep has) or `--grid run.episodes=...` with --episodes made variants with other labels
// and hashes and identical files. Now exit 2 naming both. The same for run's --set. And the
// seeds as written: `--seed -1` and `--seed 18446744073709551616` wrapped into a seed.
#include <catch2/catch.hpp>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/sweep_plan.hpp"
#include "sweep_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::sweep_test;
namespace ex = mindgraph::experiment;

TEST_CASE("flag conflicts: a sweep's --grid or --set on a key a flag sets", "[sweep][grid][fault]") {
  const auto root = scratch_dir("flag_conflicts");
  const auto out = (root / "out").string();
  const std::vector<std::string> dry = {"sweep", arch("exp01"), "--out", out, "--dry-run"};
  const auto with = [&](std::vector<std::string> more) {
    auto args = dry;
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };

  auto r = mg(with({"--grid", "run.seed=1,2"}), root / "seed.log");
  CHECK(r.code == 2);
  CHECK(contains(r.output,
                 "--grid: error: --grid run.seed=1,2 sets the runs' seed, which "
                 "--seeds sets for every run of a sweep (the --grid value would be "
                 "ignored); expected the seeds in --seeds (e.g. --seeds 1,2), not "
                 "--grid run.seed"));
  r = mg(with({"--grid", "run.episodes=10,20"}), root / "episodes.log");  // tiny(): --episodes
  CHECK(r.code == 2);
  CHECK(contains(r.output,
                 "--grid run.episodes=10,20 and --episodes set the same setting, "
                 "run.episodes (the flag would win: the --grid value would be "
                 "ignored)"));
  r = mg(with({"--set", "run.test_max_steps=5"}), root / "set.log");
  CHECK(r.code == 2);
  CHECK(contains(r.output, "--set run.test_max_steps=5 and --test-max-steps set the same"));
  CHECK_FALSE(fs::exists(out));

  // Without the flag, the grid key is a sweep of that setting: variants of their own.
  r = mg(with({"--grid", "run.episodes=10,20", "--max-steps", "100", "--test-episodes", "1",
               "--seeds", "42"}),
         root / "alone.log", /*with_tiny=*/false);
  INFO(r.output);
  CHECK(r.code == 0);
  CHECK(contains(r.output, "EXP01/episodes=10/seed42"));
  CHECK(contains(r.output, "EXP01/episodes=20/seed42"));
}

TEST_CASE("flag conflicts: run's --set on a key a flag sets", "[sweep][grid][fault]") {
  const auto root = scratch_dir("flag_conflicts_run");
  const auto r = mg({"run", arch("exp01"), "--out", (root / "out").string(), "--seed", "7", "--set",
                     "run.seed=5", "--quiet"},
                    root / "run.log");
  CHECK(r.code == 2);
  CHECK(contains(r.output,
                 "--set: error: --set run.seed=5 and --seed set the same setting, "
                 "run.seed"));
  CHECK_FALSE(fs::exists(root / "out"));
}

TEST_CASE("seeds as written: out of range or negative is exit 2, never wrapped", "[sweep][grid][fault]") {
  const auto root = scratch_dir("seed_range");
  for (const std::string seed : {"-1", "18446744073709551616", "1e3", "0x10", "", "4.5"}) {
    INFO("--seed '" << seed << "'");
    const auto r =
        mg({"run", arch("exp01"), "--out", (root / "out").string(), "--seed", seed, "--quiet"},
           root / "run.log");
    CHECK(r.code == 2);
    CHECK(contains(r.output, "--seed: '" + seed +
                                 "' is not a seed; expected a whole number from 0 to "
                                 "18446744073709551615"));
    CHECK_FALSE(fs::exists(root / "out"));
  }
  CHECK(ex::parse_seeds("18446744073709551615") ==
        std::vector<std::uint64_t>{18446744073709551615ULL});
  for (const std::string seeds : {"18446744073709551616", "42,-1", "1e3"}) {
    INFO("--seeds '" << seeds << "'");
    try {
      ex::parse_seeds(seeds);
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(contains(e.what(),
                     "is not a seed; expected a comma-separated list of seeds, each "
                     "a whole number from 0 to 18446744073709551615"));
    }
  }
  const auto bench = mg({"bench", "--seed", "-1"}, root / "bench.log", false);
  CHECK(bench.code == 2);
  CHECK(contains(bench.output, "--seed: '-1' is not a seed"));
}
