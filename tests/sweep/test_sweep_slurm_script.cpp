// The Slurm job-array script (docs/sweeps.md): one array task per run still to do, each
// running `mindgraph sweep --task I --plan-hash H OUT`; --dry-run prints it and the plan and
// writes nothing; a missing sbatch is exit 2. (The real cluster: slurm_cluster.sh.)
#include <stdlib.h>

#include <catch2/catch.hpp>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/slurm.hpp"
#include "sweep_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::sweep_test;
namespace ex = mindgraph::experiment;

TEST_CASE("slurm: array specs", "[sweep][slurm]") {
  CHECK(ex::slurm_array_spec({0, 1, 2, 5, 7, 8}, 2) == "0-2,5,7-8%2");
  CHECK(ex::slurm_array_spec({3}, 0) == "3");
  CHECK(ex::slurm_array_spec({0, 2, 4}, 0) == "0,2,4");
}

TEST_CASE("slurm: the script and --dry-run", "[sweep][slurm]") {
  const auto root = scratch_dir("slurm_script");
  const auto out = root / "out";
  const auto r =
      mg({"sweep", arch("exp01"), arch("exp02"), "--seeds", "42,11", "--out", out.string(),
          "--slurm", "--partition", "short", "--time", "1:00:00", "--cpus-per-task", "1",
          "--max-parallel", "3", "--sbatch-arg=--qos=low", "--dry-run"},
         root / "dry.log");
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(contains(r.output, ": 4 runs into " + out.string() + " (4 to run: at most "));
  CHECK(contains(r.output, "    0 EXP01/seed42  config_hash "));
  CHECK(contains(r.output, "#!/bin/bash\n"));
  CHECK(contains(r.output, "#SBATCH --array=0-3%3\n"));
  CHECK(contains(r.output, "#SBATCH --partition=short\n"));
  CHECK(contains(r.output, "#SBATCH --time=1:00:00\n"));
  CHECK(contains(r.output, "#SBATCH --cpus-per-task=1\n"));
  CHECK(contains(r.output, "#SBATCH --qos=low\n"));
  CHECK(contains(r.output, "#SBATCH --output=\"" + fs::absolute(out).lexically_normal().string() +
                               "/slurm/logs/%A_%a.log\"\n"));
  CHECK(contains(r.output, "' sweep --task \"$SLURM_ARRAY_TASK_ID\" --plan-hash "));
  CHECK(contains(r.output, "dry run: nothing written, nothing submitted"));
  CHECK_FALSE(fs::exists(out));

  const auto bad = mg(
      {"sweep", arch("exp01"), "--out", out.string(), "--slurm", "--sbatch-arg=qos", "--dry-run"},
      root / "bad.log");
  CHECK(bad.code == 2);
  CHECK(contains(bad.output, "--sbatch-arg: error: 'qos' is not an sbatch option"));
  const auto orphan =
      mg({"sweep", arch("exp01"), "--out", out.string(), "--partition", "p"}, root / "orphan.log");
  CHECK(orphan.code == 2);
  CHECK(contains(orphan.output, "--partition requires --slurm"));
}

TEST_CASE("slurm: an --out with spaces, quotes and % is quoted for sbatch", "[sweep][slurm][fault]") {
  // sbatch splits #SBATCH lines at blanks outside double quotes: an unquoted path with a
  // space was cut there, and sbatch's refusal was blamed on --partition/--time.
  const auto root = scratch_dir("slurm_space");
  const auto out = root / "my \"runs\" 100%" / "sweep";
  const auto r =
      mg({"sweep", arch("exp01"), "--seeds", "42", "--out", out.string(), "--slurm", "--dry-run"},
         root / "dry.log");
  INFO(r.output);
  REQUIRE(r.code == 0);
  const std::string abs = fs::absolute(root).lexically_normal().string();
  CHECK(contains(r.output, "#SBATCH --output=\"" + abs +
                               "/my \\\"runs\\\" 100%%/sweep/slurm/logs/%A_%a.log\"\n"));
  // The task's command line is quoted for bash.
  CHECK(contains(r.output, "--plan-hash "));
  CHECK(contains(r.output, " '" + abs + "/my \"runs\" 100%/sweep'\n"));

  // A backslash cannot be carried (sbatch would not expand %A_%a): refused before sbatch.
  const auto back = root / "a\\b" / "sweep";
  const auto bad =
      mg({"sweep", arch("exp01"), "--seeds", "42", "--out", back.string(), "--slurm", "--dry-run"},
         root / "back.log");
  CHECK(bad.code == 2);
  CHECK(contains(bad.output, "--out: error: '" + abs +
                                 "/a\\b/sweep/slurm/logs' holds a backslash, which an #SBATCH "
                                 "--output line cannot carry"));
}

TEST_CASE("slurm: without sbatch on PATH, --slurm is exit 2 and submits nothing",
          "[sweep][slurm][fault]") {
  const auto root = scratch_dir("slurm_no_sbatch");
  fs::create_directories(root / "empty-bin");
  const std::string saved = getenv("PATH") ? getenv("PATH") : "";
  setenv("PATH", (root / "empty-bin").c_str(), 1);
  const auto r =
      mg({"sweep", arch("exp01"), "--seeds", "42", "--out", (root / "out").string(), "--slurm"},
         root / "r.log");
  setenv("PATH", saved.c_str(), 1);
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK(contains(r.output, "sbatch is not on PATH"));
  CHECK_FALSE(fs::exists(root / "out" / "slurm" / "jobs.json"));
}
