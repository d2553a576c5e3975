// `mindgraph sweep` (docs/performance.md): every architecture x seed is an independent run,
// so the files do not depend on --jobs and equal those of the same run made alone with
// `mindgraph run`; complete runs in the folder are skipped; a bad flag is exit 2. Drives
// the built program. run.json is compared without its timing keys (they measure the
// machine, not the run: docs/outputs.md).
#include <catch2/catch.hpp>

#include "../robustness/robustness_helpers.hpp"

using namespace mindgraph::robustness;

namespace {

const std::vector<std::string>& short_protocol() {
  static const std::vector<std::string> flags = {
      "--episodes", "60", "--max-steps", "300", "--test-episodes", "3", "--test-max-steps", "300"};
  return flags;
}

Result sweep(const fs::path& out, const std::string& jobs) {
  std::vector<std::string> args = {"sweep",
                                   mindgraph::robustness::source_path("architectures/experiments/exp02.yaml").string(),
                                   mindgraph::robustness::source_path("architectures/experiments/exp08.yaml").string(),
                                   "--seeds",
                                   "42,11",
                                   "--jobs",
                                   jobs,
                                   "--out",
                                   out.string()};
  args.insert(args.end(), short_protocol().begin(), short_protocol().end());
  return run_mindgraph(args, out.parent_path() / ("sweep-" + jobs + ".log"));
}

}  // namespace

TEST_CASE("sweep: --jobs 1 and --jobs 2 give the files of runs made alone", "[agent][sweep]") {
  const auto root = scratch_dir("sweep_jobs");
  const auto one = sweep(root / "jobs1", "1");
  INFO(one.output);
  REQUIRE(one.code == 0);
  const auto two = sweep(root / "jobs2", "2");
  INFO(two.output);
  REQUIRE(two.code == 0);
  CHECK(two.output.find("4 runs done, 0 skipped") != std::string::npos);
  for (const char* exp : {"EXP02", "EXP08"}) {
    for (const char* seed : {"seed42", "seed11"}) {
      INFO(exp << " " << seed);
      const auto a = folder_contents(root / "jobs1" / exp / seed);
      const auto b = folder_contents(root / "jobs2" / exp / seed);
      REQUIRE(a.size() >= 7);  // run.json, train/test CSVs, visits, weights
      CHECK(a == b);
    }
  }
  // The same run alone.
  std::vector<std::string> args = {"run",
                                   mindgraph::robustness::source_path("architectures/experiments/exp08.yaml").string(),
                                   "--seed",
                                   "11",
                                   "--quiet",
                                   "--out",
                                   (root / "alone").string()};
  args.insert(args.end(), short_protocol().begin(), short_protocol().end());
  const auto alone = run_mindgraph(args, root / "alone.log");
  INFO(alone.output);
  REQUIRE(alone.code == 0);
  CHECK(folder_contents(root / "alone") == folder_contents(root / "jobs2" / "EXP08" / "seed11"));
  // Another seed gives other results (the comparison can fail).
  CHECK(folder_contents(root / "jobs1" / "EXP08" / "seed42") !=
        folder_contents(root / "jobs1" / "EXP08" / "seed11"));

  // Again into the same folder: every run is complete, none is run again.
  const auto train_csv = root / "jobs2" / "EXP02" / "seed42" / "train.csv";
  const auto before = fs::last_write_time(train_csv);
  const auto again = sweep(root / "jobs2", "2");
  INFO(again.output);
  REQUIRE(again.code == 0);
  CHECK(again.output.find("0 runs done, 4 skipped") != std::string::npos);
  CHECK(fs::last_write_time(train_csv) == before);
}

TEST_CASE("sweep: bad flags are exit 2 with a message", "[agent][sweep]") {
  const auto root = scratch_dir("sweep_flags");
  const auto arch = mindgraph::robustness::source_path("architectures/experiments/exp02.yaml").string();
  const auto bad_seeds =
      run_mindgraph({"sweep", arch, "--seeds", "42,x", "--out", root.string()}, root / "seeds.log");
  CHECK(bad_seeds.code == 2);
  CHECK(bad_seeds.output.find("--seeds") != std::string::npos);
  const auto bad_jobs =
      run_mindgraph({"sweep", arch, "--jobs", "0", "--out", root.string()}, root / "jobs.log");
  CHECK(bad_jobs.code == 2);
  CHECK(bad_jobs.output.find("--jobs") != std::string::npos);
}
