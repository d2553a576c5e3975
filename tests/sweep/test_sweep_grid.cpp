// Sweep plans and grids (docs/sweeps.md): --grid KEY=V1,V2 (repeatable) x seeds x files,
// readable path-safe variant folders, every run's folder and config_hash before any run,
// one rule for duplicates (dropped with a warning) and collisions (refused, all listed),
// sweep.json as the index a Slurm task reads its run from.
#include <catch2/catch.hpp>
#include <set>

#include <set>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/sweep_plan.hpp"
#include "sweep_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::sweep_test;
namespace ex = mindgraph::experiment;

namespace {

ex::SweepSpec spec_of(const fs::path& out, std::vector<std::string> files,
                      std::vector<std::string> grid, std::vector<std::uint64_t> seeds) {
  ex::SweepSpec spec;
  spec.architectures = std::move(files);
  spec.seeds = std::move(seeds);
  for (const auto& g : grid) spec.grid.push_back(ex::parse_grid_axis(g));
  spec.out = out.string();
  spec.base.episodes = 30;
  spec.base.max_steps = 200;
  spec.base.test_episodes = 2;
  spec.base.test_max_steps = 200;
  return spec;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("grid: --grid and --seeds text", "[sweep][grid]") {
  const auto a = ex::parse_grid_axis("codelets.learner.params.alpha=0.001,0.01");
  CHECK(a.key == "codelets.learner.params.alpha");
  CHECK(a.values == std::vector<std::string>{"0.001", "0.01"});
  CHECK(ex::parse_grid_axis("k=[1,2],[3],'a,b'").values ==
        std::vector<std::string>{"[1,2]", "[3]", "'a,b'"});
  CHECK(contains(error_of([] { ex::parse_grid_axis("alpha"); }),
                 "--grid: error: 'alpha' has no KEY="));
  CHECK(contains(error_of([] { ex::parse_grid_axis("a=1,,2"); }), "has an empty value"));
  CHECK(contains(error_of([] { ex::parse_grid_axis("a b=1"); }), "is not a --set path"));
  CHECK(ex::parse_seeds("42,11") == std::vector<std::uint64_t>{42, 11});
  CHECK(contains(error_of([] { ex::parse_seeds("42,x"); }), "--seeds: error: seed 'x'"));
}

TEST_CASE("grid: labels are path-safe, with a short hash when changed or long", "[sweep][grid]") {
  CHECK(ex::path_safe_label("alpha=0.0003,metabolism=fast") == "alpha=0.0003,metabolism=fast");
  const auto slash = ex::path_safe_label("mode=a/b");
  CHECK(slash.rfind("mode=a_b-", 0) == 0);
  CHECK(slash.size() == std::string("mode=a_b-").size() + 8);
  CHECK(ex::path_safe_label("mode=a:b") != ex::path_safe_label("mode=a?b"));  // the hash tells
  const std::string longer(100, 'x');
  CHECK(ex::path_safe_label(longer).size() == 49);
  CHECK(ex::path_safe_label("..") != "..");
  CHECK(ex::path_safe_label("-x").front() != '-');
}

TEST_CASE("grid: the plan is files x variants x seeds with readable folders", "[sweep][grid]") {
  const auto root = scratch_dir("grid_plan");
  const auto plan = ex::plan_sweep(spec_of(
      root / "out", {arch("exp01"), arch("exp02")},
      {"codelets.learner.params.alpha=0.001,0.01", "world.metabolism=slow,fast"}, {42, 11}));
  REQUIRE(plan.runs.size() == 16);
  CHECK(plan.grid[0].alias == "alpha");
  CHECK(plan.grid[1].alias == "metabolism");
  CHECK(plan.runs[0].folder == "EXP01/alpha=0.001,metabolism=slow/seed42");
  CHECK(plan.runs[1].folder == "EXP01/alpha=0.001,metabolism=slow/seed11");
  CHECK(plan.runs[2].folder == "EXP01/alpha=0.001,metabolism=fast/seed42");
  CHECK(plan.runs[4].folder == "EXP01/alpha=0.01,metabolism=slow/seed42");
  CHECK(plan.runs[8].folder == "EXP02/alpha=0.001,metabolism=slow/seed42");
  CHECK(plan.runs[5].values ==
        std::vector<std::pair<std::string, std::string>>{{"codelets.learner.params.alpha", "0.01"},
                                                         {"world.metabolism", "slow"}});
  std::set<std::string> hashes;
  for (const auto& r : plan.runs) {
    CHECK(r.index == static_cast<std::size_t>(&r - plan.runs.data()));
    CHECK_FALSE(r.complete);
    CHECK(r.request.out_dir == (root / "out" / r.folder).string());
    hashes.insert(r.config_hash);
  }
  CHECK(hashes.size() == 16);
  CHECK(plan.pending().size() == 16);
  CHECK_FALSE(fs::exists(root / "out"));  // planning writes nothing
  // Without a grid: NAME/seedN, as before.
  const auto plain = ex::plan_sweep(spec_of(root / "out", {arch("exp01")}, {}, {42}));
  CHECK(plain.runs.at(0).folder == "EXP01/seed42");
}

TEST_CASE("grid: aliases tell keys with the same last part apart", "[sweep][grid]") {
  const auto root = scratch_dir("grid_alias");
  const auto plan = ex::plan_sweep(spec_of(
      root / "out", {arch("exp01")},
      {"codelets.survival_drive.params.homeostasis=30", "world.energy.homeostasis=30"}, {42}));
  CHECK(plan.grid[0].alias == "params.homeostasis");
  CHECK(plan.grid[1].alias == "energy.homeostasis");
  // (the drive's homeostasis is only a check of the world's, so the two must agree)
  CHECK(plan.runs.at(0).folder == "EXP01/params.homeostasis=30,energy.homeostasis=30/seed42");
}

TEST_CASE("grid: duplicates are dropped with a warning", "[sweep][grid]") {
  const auto root = scratch_dir("grid_duplicates");
  const std::string again =
      source_path("architectures/experiments/../experiments/exp01.yaml").string();
  const auto plan =
      ex::plan_sweep(spec_of(root / "out", {arch("exp01"), again},
                             {"codelets.learner.params.alpha=0.001,0.001,1e-3"}, {42, 42}));
  REQUIRE(plan.runs.size() == 1);
  const auto& w = plan.warnings;
  REQUIRE(w.size() == 4);
  CHECK(contains(w[0], "given twice: it runs once"));
  CHECK(w[1] == "seed 42 given twice: it runs once");
  CHECK(w[2] == "--grid codelets.learner.params.alpha: value 0.001 given twice");
  // 1e-3 is 0.001: the same configuration under another folder name.
  CHECK(contains(w[3], "EXP01/alpha=1e-3/seed42 is the same run as EXP01/alpha=0.001/seed42"));
}

TEST_CASE("grid: two configurations in one folder are refused before anything is written",
          "[sweep][grid]") {
  const auto root = scratch_dir("grid_collision");
  const auto published = source_path("architectures/published/exp01.yaml").string();
  const auto text = error_of([&] {
    ex::plan_sweep(spec_of(root / "out", {arch("exp01"), published}, {}, {42, 11}));
  });
  INFO(text);
  for (const char* seed : {"seed42", "seed11"})
    CHECK(contains(text, (root / "out" / "EXP01" / seed).string() +
                             ": error: two runs of different configurations map to this "
                             "folder: " +
                             arch("exp01")));
  CHECK(contains(text, published));
  CHECK_FALSE(fs::exists(root / "out"));
  // Through the program: exit 2, nothing run.
  const auto r =
      mg({"sweep", arch("exp01"), published, "--seeds", "42", "--out", (root / "cli").string()},
         root / "cli.log");
  CHECK(r.code == 2);
  CHECK(contains(r.output, "two runs of different configurations map to this folder"));
  CHECK_FALSE(fs::exists(root / "cli"));
}

TEST_CASE("grid: bad grids are refused", "[sweep][grid]") {
  const auto root = scratch_dir("grid_bad");
  const auto twice = error_of([&] {
    ex::plan_sweep(spec_of(root / "out", {arch("exp01")},
                           {"world.metabolism=slow", "world.metabolism=fast"}, {42}));
  });
  CHECK(contains(twice, "'world.metabolism' is given by two --grid flags"));
  auto spec = spec_of(root / "out", {arch("exp01")}, {"world.metabolism=slow"}, {42});
  spec.base.overrides = {"world.metabolism=fast"};
  CHECK(contains(error_of([&] { ex::plan_sweep(spec); }), "is given by --set and --grid"));
  const auto bad_value = error_of([&] {
    ex::plan_sweep(
        spec_of(root / "out", {arch("exp01")}, {"codelets.learner.params.alpha=abc"}, {42}));
  });
  CHECK(contains(bad_value, "the sweep's run alpha=abc seed 42 is not valid"));
  CHECK(contains(bad_value, "parameter 'alpha'"));
  CHECK(contains(error_of([&] {
                   ex::plan_sweep(spec_of(root / "out", {(root / "none.yaml").string()}, {}, {42}));
                 }),
                 "no such architecture file"));
}

TEST_CASE("grid: sweep.json holds every run and reads back into the same requests",
          "[sweep][grid]") {
  const auto root = scratch_dir("grid_index");
  auto spec = spec_of(root / "out", {arch("exp01")}, {"world.metabolism=slow,fast"}, {42, 11});
  spec.base.record = "drive";
  spec.base.checkpoint_every = 7;
  const auto plan = ex::plan_sweep(spec);
  ex::write_sweep_index(plan);
  const auto j = nlohmann::json::parse(read_text(root / "out" / "sweep.json"));
  CHECK(j["format"] == "mindgraph sweep 1");
  CHECK(j["plan_hash"] == plan.plan_hash);
  CHECK(j["runs"].size() == 4);
  CHECK(j["runs"][2]["variant"] == "metabolism=fast");
  CHECK(j["runs"][2]["values"]["world.metabolism"] == "fast");
  CHECK(j["runs"][2]["folder"] == "EXP01/metabolism=fast/seed42");
  CHECK(j["runs"][2]["config_hash"] == plan.runs[2].config_hash);
  const auto back = ex::read_sweep_index((root / "out").string());
  REQUIRE(back.runs.size() == plan.runs.size());
  CHECK(back.plan_hash == plan.plan_hash);
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const auto& a = plan.runs[i].request;
    const auto& b = back.runs[i].request;
    CHECK(a.architecture == b.architecture);
    CHECK(a.overrides == b.overrides);
    CHECK(a.seed == b.seed);
    CHECK(a.episodes == b.episodes);
    CHECK(a.max_steps == b.max_steps);
    CHECK(a.test_episodes == b.test_episodes);
    CHECK(a.test_max_steps == b.test_max_steps);
    CHECK(a.checkpoint_every == b.checkpoint_every);
    CHECK(a.record == b.record);
    CHECK(a.out_dir == b.out_dir);
    CHECK(a.expected_config_hash == b.expected_config_hash);
  }
  write_text(root / "out" / "sweep.json", "{}");
  CHECK(contains(error_of([&] { ex::read_sweep_index((root / "out").string()); }),
                 "sweep.json: error: format is not 'mindgraph sweep 1'"));
  CHECK(contains(error_of([&] { ex::read_sweep_index((root / "nowhere").string()); }),
                 "is not a sweep folder"));
}

TEST_CASE("grid: a grid sweep, then each run again as a task, gives the same files",
          "[sweep][grid]") {
  const auto root = scratch_dir("grid_tasks");
  const auto local = root / "local";
  const std::vector<std::string> sweep = {
      "sweep",  arch("exp01"), "--seeds", "42,11",       "--grid", "world.metabolism=slow,fast",
      "--jobs", "2",           "--out",   local.string()};
  const auto a = mg(sweep, root / "a.log");
  INFO(a.output);
  REQUIRE(a.code == 0);
  CHECK(contains(a.output, "4 runs done, 0 skipped"));
  REQUIRE(fs::exists(local / "sweep.json"));
  const auto again = mg(sweep, root / "again.log");
  CHECK(contains(again.output, "0 runs done, 4 skipped"));
  CHECK(contains(again.output, "EXP01 seed 11 (metabolism=fast): complete in"));

  // The same plan in another folder, run by --task one run at a time (what Slurm does).
  const auto tasks = root / "tasks";
  fs::create_directories(tasks);
  fs::copy_file(local / "sweep.json", tasks / "sweep.json");
  const auto plan_hash = nlohmann::json::parse(read_text(local / "sweep.json"))["plan_hash"];
  for (int i = 0; i < 4; ++i) {
    const auto t =
        mg({"sweep", "--task", std::to_string(i), "--plan-hash", plan_hash, tasks.string()},
           root / "task.log", false);
    INFO(t.output);
    REQUIRE(t.code == 0);
  }
  for (const char* folder : {"EXP01/metabolism=slow/seed42", "EXP01/metabolism=slow/seed11",
                             "EXP01/metabolism=fast/seed42", "EXP01/metabolism=fast/seed11"}) {
    INFO(folder);
    CHECK(folder_contents(local / folder) == folder_contents(tasks / folder));
  }
  const auto wrong = mg({"sweep", "--task", "0", "--plan-hash", "0123456789abcdef", tasks.string()},
                        root / "wrong.log", false);
  CHECK(wrong.code == 2);
  CHECK(contains(wrong.output, "this task was submitted for plan 0123456789abcdef"));
  const auto range = mg({"sweep", "--task", "4", tasks.string()}, root / "range.log", false);
  CHECK(range.code == 2);
  CHECK(contains(range.output, "--task 4: the plan has 4 runs (0..3)"));
}
