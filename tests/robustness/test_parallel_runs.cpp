// The sweep's situation (docs/robustness.md): several runs in one process on worker threads,
// each with checkpoints, sharing one stop flag that another thread sets (as the signal
// handler does). Tagged [threaded] so that the ThreadSanitizer build runs it: the
// checkpoint, resume and stop paths must be free of data races.
#include <catch2/catch.hpp>

#include <thread>

#include "mindgraph/experiment/run_job.hpp"
#include "robustness_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::robustness;

TEST_CASE("parallel runs with checkpoints, a shared stop flag, then resumes",
          "[robustness][threaded]") {
  const auto root = scratch_dir("parallel_runs");
  const char* files[] = {"architectures/experiments/exp05.yaml",
                         "architectures/experiments/exp09.yaml"};
  std::vector<experiment::RunRequest> requests;
  for (int i = 0; i < 2; ++i) {
    experiment::RunRequest r;
    r.architecture = source_path(files[i]).string();
    r.episodes = 400;
    r.max_steps = 100;
    r.test_episodes = 2;
    r.test_max_steps = 50;
    r.checkpoint_every = 20;
    r.out_dir = (root / ("run" + std::to_string(i))).string();
    requests.push_back(r);
  }
  std::atomic<bool> stop{false};
  std::vector<experiment::RunSummary> summaries(2);
  {
    std::vector<std::thread> workers;
    for (int i = 0; i < 2; ++i)
      workers.emplace_back([&, i] { summaries[i] = experiment::execute_run(requests[i], &stop); });
    std::thread stopper([&] {
      sleep_ms(30);
      stop.store(true);
    });
    for (auto& w : workers) w.join();
    stopper.join();
  }
  // Each either finished before the flag or stopped with a checkpoint; resume the others.
  std::vector<std::thread> workers;
  for (int i = 0; i < 2; ++i) {
    if (summaries[i].completed) continue;
    CHECK(summaries[i].interrupted);
    CHECK(fs::exists(fs::path(requests[i].out_dir) / "checkpoint.bin"));
    workers.emplace_back([&, i] {
      auto r = requests[i];
      r.resume_dir = r.out_dir;
      summaries[i] = experiment::execute_run(r);
    });
  }
  for (auto& w : workers) w.join();
  for (int i = 0; i < 2; ++i) {
    CHECK(summaries[i].completed);
    CHECK(summaries[i].episodes_done == 400);
    CHECK_FALSE(fs::exists(fs::path(requests[i].out_dir) / "checkpoint.bin"));
  }
}
