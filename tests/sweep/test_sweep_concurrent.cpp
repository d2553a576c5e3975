// Two identical sweeps into one --out at the same time (docs/sweeps.md, "Locks"): the sweep
// holds OUT/sweep.lock while it writes sweep.json and runs, so the second is refused with
// exit 2 naming the first, never exit 5. Before, both wrote sweep.json.tmp at once and one
// failed on the rename ("cannot rename onto 'OUT/sweep.json'", exit 5) in 2 of 8 tries.
#include <unistd.h>

#include <catch2/catch.hpp>

#include "mindgraph/experiment/run_lock.hpp"
#include "sweep_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::sweep_test;
namespace ex = mindgraph::experiment;

TEST_CASE("concurrent sweeps: a sweep folder in use by another sweep is exit 2", "[sweep][lock][fault]") {
  const auto root = scratch_dir("sweep_in_use");
  const auto out = root / "out";
  {
    const ex::RunLock other(out.string(), ex::kSweepLockFile);
    const auto r =
        mg({"sweep", arch("exp01"), "--seeds", "42", "--out", out.string()}, root / "second.log");
    CHECK(r.code == 2);
    CHECK(contains(r.output, (out / "sweep.lock").string() + ": error: '" + out.string() +
                                 "' is in use by the sweep of PID " + std::to_string(getpid())));
    CHECK_FALSE(fs::exists(out / "sweep.json"));
    CHECK_FALSE(fs::exists(out / "EXP01"));
  }
  const auto r =
      mg({"sweep", arch("exp01"), "--seeds", "42", "--out", out.string()}, root / "after.log");
  CHECK(r.code == 0);
  CHECK_FALSE(fs::exists(out / "sweep.lock"));  // released and removed
  CHECK(fs::exists(out / "sweep.json"));
}

TEST_CASE("concurrent sweeps: two identical sweeps started together, eight times",
          "[sweep][lock][fault]") {
  const auto root = scratch_dir("sweep_race");
  for (int attempt = 0; attempt < 8; ++attempt) {
    const auto out = root / ("out" + std::to_string(attempt));
    std::vector<std::string> args = {"sweep", arch("exp01"), "--seeds", "42,11",
                                     "--out", out.string(),  "--jobs",  "1"};
    const auto t = tiny();
    args.insert(args.end(), t.begin(), t.end());
    const auto log_a = root / ("a" + std::to_string(attempt) + ".log");
    const auto log_b = root / ("b" + std::to_string(attempt) + ".log");
    const pid_t a = spawn(args, log_a);
    const pid_t b = spawn(args, log_b);
    const int code_a = wait_for(a), code_b = wait_for(b);
    const std::string text = read_text(log_a) + "\n---\n" + read_text(log_b);
    INFO("attempt " << attempt << ": exit " << code_a << " and " << code_b << "\n" << text);
    // One runs the sweep; the other is refused (exit 2: in use) or, when it came after the
    // first had finished, finds every run complete (exit 0). Never exit 5.
    CHECK((code_a == 0 || code_b == 0));
    CHECK((code_a == 0 || code_a == 2));
    CHECK((code_b == 0 || code_b == 2));
    if (code_a == 2 || code_b == 2) CHECK(contains(text, "is in use by"));
    CHECK_FALSE(contains(text, "cannot rename"));
    CHECK(fs::exists(out / "sweep.json"));
    CHECK_FALSE(fs::exists(out / "sweep.json.tmp"));
    CHECK_FALSE(fs::exists(out / "sweep.lock"));
    for (const char* seed : {"seed42", "seed11"})
      CHECK(run_json(out / "EXP01" / seed)["completed"] == true);
  }
}
