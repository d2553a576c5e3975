// Run identity (docs/sweeps.md, "Identity"): run.json's config_hash covers what determines a
// run's files; a run or sweep meeting its own complete folder skips it, another
// configuration is refused (exit 2, naming the folder and what differs) unless --force,
// which leaves none of the old run's files; evaluate into a training folder is refused.
#include <catch2/catch.hpp>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/experiment/run_identity.hpp"
#include "sweep_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::sweep_test;
using experiment::FolderVerdict;

namespace {

experiment::RunConfig config(std::int64_t episodes, std::int64_t checkpoint_every = 1000) {
  experiment::RunConfig c;
  c.protocol = "grid_episodic";
  c.values["episodes"] = episodes;
  c.values["seed"] = std::int64_t{42};
  c.values["checkpoint_every"] = checkpoint_every;
  return c;
}

experiment::RunIdentity identity(std::int64_t episodes, const std::string& record = "",
                                 const std::string& command = "run") {
  const nlohmann::ordered_json arch = {{"name", "EXP01"}, {"world", {{"metabolism", "slow"}}}};
  return experiment::make_identity(command, arch, config(episodes), record, "");
}

void write_run_json(const fs::path& dir, const experiment::RunIdentity& id, bool completed) {
  fs::create_directories(dir);
  nlohmann::ordered_json j;
  j["command"] = id.config["command"];
  j["completed"] = completed;
  j["config_hash"] = id.hash;
  j["config"] = id.config;
  j["architecture"] = id.architecture;
  write_text(dir / "run.json", j.dump(2));
}

std::string refusal(const fs::path& dir, const experiment::RunIdentity& id) {
  try {
    experiment::check_folder(dir.string(), id, false);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(not refused)";
}

}  // namespace

TEST_CASE("identity: the hash covers settings, record, command, not checkpoint_every",
          "[sweep][identity]") {
  const auto a = identity(30);
  CHECK(a.hash.size() == 16);
  CHECK(identity(30).hash == a.hash);
  CHECK(identity(31).hash != a.hash);
  CHECK(identity(30, "mood").hash != a.hash);
  CHECK(identity(30, "", "evaluate").hash != a.hash);
  const nlohmann::ordered_json arch = {{"name", "EXP01"}, {"world", {{"metabolism", "slow"}}}};
  CHECK(experiment::make_identity("run", arch, config(30, 50), "", "").hash == a.hash);
  CHECK(a.config["mindgraph"] == experiment::version_major_minor(MINDGRAPH_VERSION));
  CHECK_FALSE(a.config["run"].contains("checkpoint_every"));
  CHECK(experiment::version_major_minor("0.1.0") == "0.1");
  CHECK(experiment::version_major_minor("1.12.3") == "1.12");
  CHECK(experiment::version_major_minor("2") == "2");
}

TEST_CASE("identity: what differs is named by its path", "[sweep][identity]") {
  const auto a = identity(30), b = identity(60);
  const nlohmann::ordered_json there = {{"config", a.config}, {"architecture", a.architecture}};
  nlohmann::ordered_json here = {{"config", b.config}, {"architecture", b.architecture}};
  here["architecture"]["world"]["metabolism"] = "fast";
  const auto text = experiment::identity_differences(there, here);
  INFO(text);
  CHECK(contains(text, "run.episodes: 30 there, 60 here"));
  CHECK(contains(text, "architecture world.metabolism: \"slow\" there, \"fast\" here"));
}

TEST_CASE("identity: a folder's verdict", "[sweep][identity]") {
  const auto root = scratch_dir("identity_verdict");
  const auto id = identity(30);
  CHECK(experiment::check_folder((root / "none").string(), id, false) == FolderVerdict::Start);
  write_run_json(root / "done", id, true);
  CHECK(experiment::check_folder((root / "done").string(), id, false) == FolderVerdict::Skip);
  CHECK(experiment::check_folder((root / "done").string(), id, true) == FolderVerdict::Start);
  write_run_json(root / "half", id, false);
  CHECK(experiment::check_folder((root / "half").string(), id, false) == FolderVerdict::Continue);

  const auto other = identity(31);
  const auto text = refusal(root / "done", other);
  INFO(text);
  CHECK(contains(text, "'" + (root / "done").string() +
                           "' holds a complete run of another "
                           "configuration (config_hash " +
                           id.hash + " there, " + other.hash +
                           " here): run.episodes: 30 there, 31 here"));
  CHECK(contains(text, "or --force to replace it"));
  CHECK(
      contains(refusal(root / "half", other), "holds an interrupted run of another configuration"));
  CHECK(experiment::check_folder((root / "done").string(), other, true) == FolderVerdict::Replace);

  // Evaluate into a training run's folder.
  CHECK(contains(refusal(root / "done", identity(30, "", "evaluate")),
                 "holds a training run (mindgraph run, complete): evaluate --out into it would "
                 "mix its files with the run's"));
  // run.json of an older mindgraph, or not JSON.
  fs::create_directories(root / "old");
  write_text(root / "old" / "run.json", R"({"completed": true})");
  CHECK(
      contains(refusal(root / "old", id), "without a config_hash (written by an older mindgraph)"));
  fs::create_directories(root / "junk");
  write_text(root / "junk" / "run.json", "not json");
  CHECK(contains(refusal(root / "junk", id), "not mindgraph's"));
}

TEST_CASE("identity: run skips its own complete folder, refuses another configuration",
          "[sweep][identity]") {
  const auto root = scratch_dir("identity_run");
  const auto out = root / "run";
  const std::vector<std::string> base = {"run", arch("exp01"), "--quiet", "--out", out.string()};
  auto first = base;
  first.insert(first.end(), {"--record", "drive"});
  const auto a = mg(first, root / "a.log");
  INFO(a.output);
  REQUIRE(a.code == 0);
  const auto info = run_json(out);
  REQUIRE(info.contains("config_hash"));
  CHECK(info["config"]["run"]["episodes"] == 30);
  CHECK(info["config"]["record"] == "drive");
  const auto before = fs::last_write_time(out / "train.csv");

  const auto again = mg(first, root / "again.log");
  INFO(again.output);
  CHECK(again.code == 0);
  CHECK(contains(again.output, "complete in " + out.string() + " (same config_hash), skipped"));
  CHECK(fs::last_write_time(out / "train.csv") == before);

  auto other = base;
  other.insert(other.end(), {"--record", "drive", "--set", "world.metabolism=fast"});
  const auto refused = mg(other, root / "refused.log");
  INFO(refused.output);
  CHECK(refused.code == 2);
  CHECK(contains(refused.output, "'" + out.string() +
                                     "' holds a complete run of another "
                                     "configuration"));
  CHECK(contains(refused.output, "architecture world.metabolism: \"slow\" there, \"fast\" here"));
  CHECK(fs::last_write_time(out / "train.csv") == before);

  // --force replaces it: nothing of the old run stays (it recorded; this one does not).
  auto forced = base;
  forced.insert(forced.end(), {"--set", "world.metabolism=fast", "--force"});
  const auto f = mg(forced, root / "forced.log");
  INFO(f.output);
  CHECK(f.code == 0);
  CHECK_FALSE(fs::exists(out / "train_record.csv"));
  CHECK_FALSE(fs::exists(out / "test_record.csv"));
  CHECK(run_json(out)["architecture"]["world"]["metabolism"] == "fast");
  CHECK_FALSE(fs::exists(out / "run.lock"));
}

TEST_CASE("identity: evaluate --out into a training folder is refused unless --force",
          "[sweep][identity]") {
  const auto root = scratch_dir("identity_evaluate");
  const auto out = root / "run";
  const auto a = mg({"run", arch("exp01"), "--quiet", "--out", out.string()}, root / "a.log");
  REQUIRE(a.code == 0);
  fs::copy_file(out / "weights_last.csv", root / "w.csv");
  const std::vector<std::string> eval = {
      "evaluate", arch("exp01"), "--weights",       (root / "w.csv").string(),
      "--out",    out.string(),  "--test-episodes", "2"};
  const auto refused = mg(eval, root / "refused.log", false);
  INFO(refused.output);
  CHECK(refused.code == 2);
  CHECK(contains(refused.output, "holds a training run"));
  CHECK(fs::exists(out / "train.csv"));
  auto forced = eval;
  forced.push_back("--force");
  const auto f = mg(forced, root / "forced.log", false);
  INFO(f.output);
  CHECK(f.code == 0);
  CHECK(run_json(out)["command"] == "evaluate");
  CHECK_FALSE(fs::exists(out / "train.csv"));  // no mixed folder
  CHECK_FALSE(fs::exists(out / "weights_last.csv"));
}

TEST_CASE("identity: a sweep with changed settings refuses before any run", "[sweep][identity]") {
  const auto root = scratch_dir("identity_sweep");
  const auto out = root / "sweep";
  const std::vector<std::string> sweep = {"sweep", arch("exp01"), arch("exp02"), "--seeds",
                                          "42,11", "--out",       out.string()};
  const auto a = mg(sweep, root / "a.log");
  INFO(a.output);
  REQUIRE(a.code == 0);
  const auto before = fs::last_write_time(out / "EXP02" / "seed11" / "train.csv");
  auto changed = sweep;
  changed.insert(changed.end(), {"--episodes", "31", "--max-steps", "200", "--test-episodes", "2",
                                 "--test-max-steps", "200"});
  const auto b = mg(changed, root / "b.log", false);
  INFO(b.output);
  CHECK(b.code == 2);
  for (const char* folder : {"EXP01/seed42", "EXP01/seed11", "EXP02/seed42", "EXP02/seed11"})
    CHECK(contains(b.output, "'" + (out / folder).string() +
                                 "' holds a complete run of another "
                                 "configuration"));
  CHECK(contains(b.output, "run.episodes: 30 there, 31 here"));
  CHECK_FALSE(contains(b.output, "runs done"));
  CHECK(fs::last_write_time(out / "EXP02" / "seed11" / "train.csv") == before);
}

TEST_CASE("identity: an interrupted folder of another configuration is not resumed",
          "[sweep][identity]") {
  const auto root = scratch_dir("identity_interrupted");
  const auto out = root / "sweep";
  // A long run into the sweep's folder for EXP01 seed 42, stopped by SIGINT at a checkpoint.
  const auto dir = out / "EXP01" / "seed42";
  const pid_t pid = spawn({"run", arch("exp01"), "--quiet", "--episodes", "20000",
                           "--checkpoint-every", "10", "--out", dir.string()},
                          root / "long.log");
  for (int i = 0; i < 200 && !fs::exists(dir / "checkpoint.bin"); ++i) sleep_ms(20);
  kill(pid, SIGINT);
  REQUIRE(wait_for(pid) == 130);
  REQUIRE(fs::exists(dir / "checkpoint.bin"));
  CHECK(run_json(dir)["completed"] == false);
  const auto b =
      mg({"sweep", arch("exp01"), "--seeds", "42", "--out", out.string()}, root / "b.log");
  INFO(b.output);
  CHECK(b.code == 2);
  CHECK(contains(b.output, "holds an interrupted run of another configuration"));
  CHECK(contains(b.output, "run.episodes: 20000 there, 30 here"));
  CHECK(fs::exists(dir / "checkpoint.bin"));
}
