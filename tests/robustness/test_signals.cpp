// SIGINT / SIGTERM (docs/robustness.md): a run stops at the next episode boundary, writes a
// checkpoint and the outputs so far (complete files, no temporary left), says
// "completed": false in run.json and exits 128 + the signal; `--resume DIR` then completes
// it with the files of an uninterrupted run. A sweep stops the same way and continues when
// run again.
#include <catch2/catch.hpp>

#include "robustness_helpers.hpp"

using namespace mindgraph::robustness;

namespace {
const std::vector<std::string> kShort = {"--episodes", "600", "--max-steps", "300",
                                         "--test-episodes", "10", "--test-max-steps", "300",
                                         "--checkpoint-every", "50", "--quiet"};

std::vector<std::string> with(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

/// Waits (at most `seconds`) until `file` exists.
bool wait_for_file(const fs::path& file, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (fs::exists(file)) return true;
    sleep_ms(0.5);
  }
  return false;
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}
}  // namespace

TEST_CASE("SIGINT: checkpoint, outputs so far, completed false, exit 130, --resume finishes "
          "with the uninterrupted files",
          "[robustness][signals][process][fault]") {
  REQUIRE(fs::exists(mindgraph_binary()));
  const auto root = scratch_dir("signals_int");
  const std::string arch = source_path("architectures/experiments/exp04.yaml").string();
  const auto reference = root / "reference";
  const auto ref = run_mindgraph(with({"run", arch, "--out", reference.string()}, kShort),
                                 root / "reference.log");
  INFO(ref.output);
  REQUIRE(ref.code == 0);

  const auto dir = root / "interrupted";
  const pid_t pid = spawn(with({"run", arch, "--out", dir.string()}, kShort), root / "int.log");
  // The first checkpoint is written just before the first episode: training has begun.
  REQUIRE(wait_for_file(dir / "checkpoint.bin", 60));
  kill(pid, SIGINT);
  const int code = wait_for(pid);
  const std::string log = read_text(root / "int.log");
  INFO(log);
  if (code == 0) {
    WARN("the run finished before SIGINT reached it; nothing to check");
    return;
  }
  REQUIRE(code == 130);
  CHECK(log.find("interrupted after") != std::string::npos);
  CHECK(log.find("--resume") != std::string::npos);
  const auto info = nlohmann::json::parse(read_text(dir / "run.json"));
  CHECK(info["completed"] == false);
  CHECK(fs::exists(dir / "checkpoint.bin"));
  for (const auto& entry : fs::directory_iterator(dir)) CHECK(entry.path().extension() != ".tmp");
  // The outputs so far are complete files: one row per episode done, and no test files.
  const std::size_t done = lines(read_text(dir / "train.csv")) - 1;
  CHECK(done < 600);
  CHECK(lines(read_text(dir / "train_station_visits.csv")) - 1 == done);
  CHECK(lines(read_text(dir / "weights_last.csv")) == 5);
  CHECK_FALSE(fs::exists(dir / "test.csv"));
  CHECK_FALSE(fs::exists(dir / "test_trace.csv"));

  // --resume DIR alone: the architecture and the settings come from the checkpoint.
  const auto resumed = run_mindgraph({"run", "--resume", dir.string(), "--quiet"}, root / "res.log");
  INFO(resumed.output);
  REQUIRE(resumed.code == 0);
  const auto a = folder_contents(reference);
  const auto b = folder_contents(dir);
  REQUIRE(a.size() == b.size());
  for (const auto& [name, bytes] : a) {
    INFO(name);
    REQUIRE(b.count(name) == 1);
    CHECK(bytes == b.at(name));
  }
}

TEST_CASE("SIGTERM: the same clean stop, exit 143", "[robustness][signals][process][fault]") {
  const auto root = scratch_dir("signals_term");
  const std::string arch = source_path("architectures/experiments/exp01.yaml").string();
  const auto dir = root / "run";
  const pid_t pid = spawn(with({"run", arch, "--out", dir.string()}, kShort), root / "term.log");
  REQUIRE(wait_for_file(dir / "checkpoint.bin", 60));
  kill(pid, SIGTERM);
  const int code = wait_for(pid);
  INFO(read_text(root / "term.log"));
  if (code == 0) {
    WARN("the run finished before SIGTERM reached it");
    return;
  }
  CHECK(code == 143);
  CHECK(nlohmann::json::parse(read_text(dir / "run.json"))["completed"] == false);
  CHECK(fs::exists(dir / "checkpoint.bin"));
}

TEST_CASE("SIGINT stops a sweep, running it again continues from the checkpoints",
          "[robustness][signals][process][fault]") {
  const auto root = scratch_dir("signals_sweep");
  const std::string a = source_path("architectures/experiments/exp02.yaml").string();
  const std::string b = source_path("architectures/experiments/exp03.yaml").string();
  const auto out = root / "sweep";
  const std::vector<std::string> sweep = with(
      {"sweep", a, b, "--seeds", "5", "--jobs", "1", "--out", out.string()},
      {"--episodes", "600", "--max-steps", "300", "--test-episodes", "5", "--test-max-steps",
       "100", "--checkpoint-every", "50"});
  const pid_t pid = spawn(sweep, root / "sweep.log");
  REQUIRE(wait_for_file(out / "EXP02" / "seed5" / "checkpoint.bin", 60));
  kill(pid, SIGINT);
  const int code = wait_for(pid);
  INFO(read_text(root / "sweep.log"));
  if (code == 0) {
    WARN("the sweep finished before SIGINT reached it");
    return;
  }
  REQUIRE(code == 130);
  CHECK(read_text(root / "sweep.log").find("sweep: interrupted") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "EXP03" / "seed5" / "run.json"));  // never started
  const auto again = run_mindgraph(sweep, root / "again.log");
  INFO(again.output);
  REQUIRE(again.code == 0);
  CHECK(again.output.find("continue from their checkpoints") != std::string::npos);
  for (const char* name : {"EXP02", "EXP03"}) {
    const auto dir = out / name / "seed5";
    CHECK(nlohmann::json::parse(read_text(dir / "run.json"))["completed"] == true);
    CHECK_FALSE(fs::exists(dir / "checkpoint.bin"));
  }
}
