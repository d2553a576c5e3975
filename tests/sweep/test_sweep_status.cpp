// `mindgraph sweep --status OUT [--json]` (docs/sweeps.md): each run of sweep.json is
// complete, running (its lock is held), interrupted, failed (an error in run.json, or
// another configuration in its folder) or pending, counted right.
#include <catch2/catch.hpp>

#include "mindgraph/experiment/run_lock.hpp"
#include "mindgraph/experiment/sweep_status.hpp"
#include "sweep_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::sweep_test;
namespace ex = mindgraph::experiment;

TEST_CASE("status: complete, running, interrupted, failed, pending", "[sweep][status]") {
  const auto root = scratch_dir("status_states");
  const auto out = root / "sweep";
  const auto a =
      mg({"sweep", arch("exp01"), "--seeds", "1,2,3,4,5,6", "--jobs", "2", "--out", out.string()},
         root / "a.log");
  INFO(a.output);
  REQUIRE(a.code == 0);
  const auto all = mg({"sweep", "--status", out.string(), "--json"}, root / "all.log", false);
  REQUIRE(all.code == 0);
  const auto j = nlohmann::json::parse(all.output);
  CHECK(j["total"] == 6);
  CHECK(j["complete"] == 6);
  CHECK(j["failed"] == 0);

  // seed2: interrupted (run.json says not completed; a checkpoint would continue it).
  auto info = run_json(out / "EXP01" / "seed2");
  info["completed"] = false;
  write_text(out / "EXP01" / "seed2" / "run.json", info.dump());
  // seed3: failed (the run recorded its error).
  info = run_json(out / "EXP01" / "seed3");
  info["completed"] = false;
  info["error"] = "disk full\nmore";
  write_text(out / "EXP01" / "seed3" / "run.json", info.dump());
  // seed4: another configuration in its folder.
  info = run_json(out / "EXP01" / "seed4");
  info["config_hash"] = "0000000000000000";
  write_text(out / "EXP01" / "seed4" / "run.json", info.dump());
  // seed5: pending (never started).
  fs::remove_all(out / "EXP01" / "seed5");
  // seed6: running (a writer holds its lock).
  ex::RunLock lock((out / "EXP01" / "seed6").string());

  const auto s = ex::sweep_status(out.string());
  CHECK(s.total() == 6);
  CHECK(s.complete == 1);
  CHECK(s.interrupted == 1);
  CHECK(s.failed == 2);
  CHECK(s.pending == 1);
  CHECK(s.running == 1);
  CHECK(s.runs[2].detail == "disk full");
  CHECK(contains(s.runs[3].detail, "another configuration (config_hash 0000000000000000"));
  CHECK(contains(s.runs[5].detail, "PID " + std::to_string(getpid())));
  CHECK(s.runs[1].detail == "no checkpoint: starts over");
  const auto text = ex::status_text(s);
  INFO(text);
  CHECK(contains(text, out.string() + ": 6 runs: 1 complete, 1 running, 1 interrupted, 2 failed, "
                                      "1 pending"));
  CHECK(contains(text, "pending       4 EXP01/seed5"));
  CHECK_FALSE(contains(text, "EXP01/seed1"));  // complete runs are counted, not listed
  const auto js = ex::status_json(s);
  CHECK(js["runs"][4]["state"] == "pending");
  CHECK(js["runs"][5]["state"] == "running");
  CHECK(js["slurm"]["queried"] == false);  // never submitted: no Slurm asked

  const auto none = mg({"sweep", "--status", (root / "none").string()}, root / "none.log", false);
  CHECK(none.code == 2);
  CHECK(contains(none.output, "is not a sweep folder"));
}

TEST_CASE("status: a run that fails after starting records why", "[sweep][status]") {
  const auto root = scratch_dir("status_failure");
  const auto out = root / "sweep";
  // train.csv cannot be written: its name is taken by a folder.
  fs::create_directories(out / "EXP01" / "seed42" / "train.csv");
  const auto a =
      mg({"sweep", arch("exp01"), "--seeds", "42", "--out", out.string()}, root / "a.log");
  INFO(a.output);
  CHECK(a.code != 0);
  CHECK(contains(a.output, "0 runs done, 0 skipped (complete), 1 failed"));
  const auto info = run_json(out / "EXP01" / "seed42");
  CHECK(info["completed"] == false);
  REQUIRE(info.contains("error"));
  const auto s = ex::sweep_status(out.string());
  CHECK(s.failed == 1);
  CHECK(s.runs[0].detail == info["error"].get<std::string>().substr(0, s.runs[0].detail.size()));
}
