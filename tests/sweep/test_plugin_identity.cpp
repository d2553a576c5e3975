// A plugin's code is part of a run's identity (docs/sweeps.md, "Identity"): config_hash
// covers the digest of each plugin library the architecture loads. A plugin rebuilt with
// other code (here: the corridor world's library with bytes appended, which dlopen still
// loads) makes the folder another configuration: `run --resume` across the rebuild is
// refused (exit 2) naming the plugin, a sweep run again refuses its complete folders
// instead of skipping them with the old results, and `sweep --status` says which plugin
// changed. Before: the sweep skipped the folders, and --resume finished (exit 0) as a mix of
// both versions.
#include <signal.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "../robustness/robustness_helpers.hpp"

namespace rb = mindgraph::robustness;
namespace fs = std::filesystem;

namespace {
bool says(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// A folder holding a copy of the corridor plugin (plug/libcorridor.so) and of its
/// architecture, which lists the plugin by path (so that --allow-plugins loads the copy).
fs::path plugin_folder(const std::string& name) {
  const auto dir = rb::scratch_dir(name);
  fs::create_directories(dir / "plug");
  fs::copy_file(MINDGRAPH_TEST_PLUGIN_CORRIDOR, dir / "plug" / "libcorridor.so");
  std::string arch = rb::read_text(rb::source_path("examples/plugin_world/corridor_m1.yaml"));
  const std::string listed = "plugins: [corridor]";
  REQUIRE(arch.find(listed) != std::string::npos);
  arch.replace(arch.find(listed), listed.size(), "plugins: [plug/libcorridor.so]");
  rb::write_text(dir / "corridor.yaml", arch);
  return dir;
}

/// "Rebuilds" the plugin: other bytes in the library, which still loads.
void rebuild(const fs::path& dir) {
  std::ofstream(dir / "plug" / "libcorridor.so", std::ios::binary | std::ios::app) << "other code";
}

nlohmann::json run_json(const fs::path& folder) {
  return nlohmann::json::parse(rb::read_text(folder / "run.json"));
}
}  // namespace

TEST_CASE("plugin identity: the library's digest is in config_hash and run.json",
          "[sweep][identity][plugins][fault]") {
  const auto dir = plugin_folder("plugin_identity_hash");
  const auto arch = (dir / "corridor.yaml").string();
  const std::vector<std::string> args = {"--episodes",      "5", "--max-steps",     "20",
                                         "--test-episodes", "1", "--allow-plugins", "--quiet"};
  auto run = [&](const std::string& out) {
    std::vector<std::string> a = {"run", arch, "--out", (dir / out).string()};
    a.insert(a.end(), args.begin(), args.end());
    return rb::run_mindgraph(a, dir / (out + ".txt"));
  };
  REQUIRE(run("a").code == 0);
  const auto a = run_json(dir / "a");
  REQUIRE(a["config"].contains("plugins"));
  CHECK(a["config"]["plugins"][0]["name"] == "corridor");
  CHECK(a["config"]["plugins"][0]["digest"].get<std::string>().size() == 16);
  CHECK(a["plugin_files"]["corridor"] == fs::canonical(dir / "plug" / "libcorridor.so").string());
  // The same code: the same identity (a second folder, the same hash).
  REQUIRE(run("b").code == 0);
  CHECK(run_json(dir / "b")["config_hash"] == a["config_hash"]);
  // Other code: another identity; the run into the first folder is refused, naming it.
  rebuild(dir);
  const auto again = run("a");
  INFO(again.output);
  CHECK(again.code == 2);
  CHECK(says(again.output, "'" + (dir / "a").string() +
                               "' holds a complete run of another "
                               "configuration"));
  CHECK(says(again.output, "plugin 'corridor' has other code (its library's digest is " +
                               a["config"]["plugins"][0]["digest"].get<std::string>() +
                               " there, "));
  CHECK(says(again.output, "it was rebuilt since that run"));
  REQUIRE(run("c").code == 0);
  CHECK(run_json(dir / "c")["config_hash"] != a["config_hash"]);
  // Runs without plugins keep the identity they had: no plugins key at all.
  const auto plain = dir / "plain";
  REQUIRE(
      rb::run_mindgraph(
          {"run", rb::source_path("architectures/experiments/exp04.yaml").string(), "--episodes",
           "2", "--max-steps", "10", "--test-episodes", "1", "--out", plain.string(), "--quiet"},
          dir / "plain.txt")
          .code == 0);
  CHECK_FALSE(run_json(plain)["config"].contains("plugins"));
  CHECK_FALSE(run_json(plain).contains("plugin_files"));
}

TEST_CASE("plugin identity: --resume across a rebuilt plugin is refused",
          "[sweep][identity][plugins][fault]") {
  const auto dir = plugin_folder("plugin_identity_resume");
  const auto out = dir / "cut";
  // A run long enough to be stopped after its first checkpoints.
  const pid_t pid = rb::spawn(
      {"run", (dir / "corridor.yaml").string(), "--episodes", "200000", "--max-steps", "300",
       "--checkpoint-every", "2000", "--allow-plugins", "--quiet", "--out", out.string()},
      dir / "cut.txt");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool checkpointed = false;
  while (!checkpointed && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::error_code ec;
    checkpointed = fs::exists(out / "checkpoint.bin", ec) &&
                   says(rb::read_text(out / "checkpoint.bin"), "\"episodes_done\":2000");
  }
  kill(pid, SIGTERM);
  const int stopped = rb::wait_for(pid);
  INFO(rb::read_text(dir / "cut.txt"));
  REQUIRE(checkpointed);
  REQUIRE(stopped == 143);
  REQUIRE(run_json(out)["completed"] == false);

  rebuild(dir);
  const auto r = rb::run_mindgraph({"run", "--resume", out.string(), "--allow-plugins", "--quiet"},
                                   dir / "resume.txt");
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK(says(r.output, "holds an interrupted run of another configuration"));
  CHECK(says(r.output, "plugin 'corridor' has other code"));
  CHECK(run_json(out)["completed"] == false);  // not finished as a mix of two versions
  CHECK(fs::exists(out / "checkpoint.bin"));   // left as it was
}

TEST_CASE("plugin identity: a sweep after a rebuild refuses its folders and --status says why",
          "[sweep][identity][plugins][fault]") {
  const auto dir = plugin_folder("plugin_identity_sweep");
  const auto out = dir / "sw";
  const std::vector<std::string> sweep = {"sweep",           (dir / "corridor.yaml").string(),
                                          "--seeds",         "1,2",
                                          "--episodes",      "5",
                                          "--max-steps",     "20",
                                          "--test-episodes", "1",
                                          "--allow-plugins", "--out",
                                          out.string()};
  REQUIRE(rb::run_mindgraph(sweep, dir / "s1.txt").code == 0);
  // Unchanged: the same sweep skips both runs.
  const auto same = rb::run_mindgraph(sweep, dir / "s2.txt");
  CHECK(same.code == 0);
  const auto status_before =
      rb::run_mindgraph({"sweep", "--status", out.string()}, dir / "st1.txt");
  CHECK(says(status_before.output, "2 complete"));

  rebuild(dir);
  const auto status = rb::run_mindgraph({"sweep", "--status", out.string()}, dir / "st2.txt");
  INFO(status.output);
  CHECK(says(status.output, "0 complete"));
  CHECK(says(status.output, "corridor_M1/seed1: plugin 'corridor' (" +
                                fs::canonical(dir / "plug" / "libcorridor.so").string() +
                                ") has other code now (digest "));
  CHECK(says(status.output,
             "it was rebuilt since the run; mindgraph sweep refuses the folder now "
             "(--force reruns it)"));

  const auto again = rb::run_mindgraph(sweep, dir / "s3.txt");
  INFO(again.output);
  CHECK(again.code == 2);
  CHECK(says(again.output, "plugin 'corridor' has other code"));
  CHECK_FALSE(says(again.output, "(same config_hash), skipped"));
  // --force reruns them with the new code: complete again, and --status agrees.
  std::vector<std::string> forced = sweep;
  forced.push_back("--force");
  CHECK(rb::run_mindgraph(forced, dir / "s4.txt").code == 0);
  const auto status_after = rb::run_mindgraph({"sweep", "--status", out.string()}, dir / "st3.txt");
  INFO(status_after.output);
  CHECK(says(status_after.output, "2 complete"));
}
