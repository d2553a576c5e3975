// Atomic outputs (docs/outputs.md, docs/robustness.md): a file under its final name is
// always complete. A writer that dies before commit leaves the previous file untouched
// (and at worst a "<name>.tmp", which the next run in that folder removes); an abandoned
// AtomicFile removes its temporary; run.json says "completed": false until the run is.
#include <catch2/catch.hpp>

#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "robustness_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::robustness;

TEST_CASE("AtomicFile: commit replaces, abandon leaves the old file", "[robustness][atomic]") {
  const auto dir = scratch_dir("atomic_file");
  const auto path = (dir / "out.csv").string();
  experiment::write_file_atomically(path, "old,complete\n");
  {
    experiment::AtomicFile f(path);
    f.write("new,half");
    CHECK(fs::exists(path + ".tmp"));
    CHECK(read_text(path) == "old,complete\n");
  }  // abandoned (an exception unwinding): the temporary goes, the old file stays
  CHECK_FALSE(fs::exists(path + ".tmp"));
  CHECK(read_text(path) == "old,complete\n");
  // A process killed while writing: the old file is still whole.
  const pid_t pid = fork();
  if (pid == 0) {
    experiment::AtomicFile f(path);
    f.write(std::string(1 << 20, 'x'));
    _exit(0);  // no commit, no destructor: what SIGKILL leaves
  }
  REQUIRE(wait_for(pid) == 0);
  CHECK(read_text(path) == "old,complete\n");
  experiment::write_file_atomically(path, "new,complete\n");
  CHECK(read_text(path) == "new,complete\n");
}

TEST_CASE("a run folder never holds a temporary after a run, and stale ones are removed",
          "[robustness][atomic][fault]") {
  const auto dir = scratch_dir("atomic_run");
  // What a kill during writes leaves behind.
  write_text(dir / "train.csv.tmp", "episode,steps\n0,1");
  write_text(dir / "checkpoint.bin.tmp", "partial");
  experiment::RunRequest r;
  r.architecture = source_path("architectures/experiments/exp06.yaml").string();
  r.episodes = 30;
  r.max_steps = 100;
  r.test_episodes = 3;
  r.test_max_steps = 50;
  r.checkpoint_every = 7;
  r.out_dir = dir.string();
  std::atomic<bool> stop{false};
  const auto summary = experiment::execute_run(r, &stop);
  CHECK(summary.completed);
  for (const auto& entry : fs::directory_iterator(dir)) {
    INFO(entry.path().string());
    CHECK(entry.path().extension() != ".tmp");
    CHECK(entry.path().filename() != "checkpoint.bin");  // removed once complete
  }
  CHECK(nlohmann::json::parse(read_text(dir / "run.json"))["completed"] == true);
}
