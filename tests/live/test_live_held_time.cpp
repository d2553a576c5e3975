// The time the live page holds a run (paused at its first cycle, as --live-paused does) is
// left out of run.json's steps_per_second and kept in train_held_s; train_wall_time_s stays
// the wall clock. Checked on the grid protocol's folder (grid_run_folder.cpp) and on the
// episodic protocol's (episodic_run_folder.cpp, the arena), by the fields' relation, not by
// timing thresholds: the run is held at least as long as the test waits before resuming it.
#include <catch2/catch.hpp>
#include <chrono>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "../agent/agent_helpers.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/live/session.hpp"

namespace {

namespace ex = mindgraph::experiment;
namespace live = mindgraph::live;
using namespace std::chrono_literals;

struct HeldRun {
  nlohmann::json info;  // run.json
  ex::RunSummary summary;
};

/// Runs `architecture` into a scratch folder with a live session attached; `hold`: the
/// session starts paused and the test resumes it after `hold` of waiting on the paused frame.
HeldRun run_held(const std::string& architecture, const std::string& name,
                 std::chrono::milliseconds hold, bool paused) {
  const std::filesystem::path out = mindgraph::testing::scratch_dir("held_time_" + name);
  ex::RunRequest req;
  req.architecture = mindgraph::testing::source_path(architecture);
  req.out_dir = out.string();
  req.episodes = 30;
  req.max_steps = 200;
  req.test_episodes = 2;
  req.test_max_steps = 200;
  req.checkpoint_every = 0;
  live::SessionOptions options;
  options.start_paused = paused;
  live::LiveSession session(options);
  // As `--live` does (cli/live_options.hpp): attached once the experiment is built, detached
  // before it goes.
  req.observe = [&session](ex::Experiment* exp) { session.attach(exp); };
  HeldRun r;
  std::exception_ptr failed;
  std::thread runner([&] {
    try {
      r.summary = ex::execute_run(req);
    } catch (...) {
      failed = std::current_exception();
    }
  });
  if (paused) {
    const auto until = std::chrono::steady_clock::now() + 20s;
    while (!session.latest().paused && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(2ms);
    const live::Frame held = session.latest();
    CHECK(held.paused);
    CHECK(held.phase == ex::Phase::Train);
    std::this_thread::sleep_for(hold);
    if (held.paused) session.control({{"command", "resume"}});
  }
  runner.join();
  if (failed) std::rethrow_exception(failed);
  r.info = nlohmann::json::parse(mindgraph::testing::read_text(out / "run.json"));
  return r;
}

/// run.json's rate over the training's wall time without the held time.
void check_held_relation(const HeldRun& r) {
  const nlohmann::json& j = r.info;
  INFO(j.dump());
  REQUIRE(j["completed"] == true);
  const double wall = j["train_wall_time_s"].get<double>();
  const double held = j["train_held_s"].get<double>();
  const auto steps = j["train_steps"].get<std::int64_t>();
  const double rate = j["steps_per_second"].get<double>();
  CHECK(steps > 0);
  CHECK(held <= wall);
  CHECK(rate == Approx(static_cast<double>(steps) / (wall - held)).epsilon(1e-12));
  // The summary line says the same.
  CHECK(r.summary.steps_per_second == rate);
  CHECK(r.summary.train_seconds == Approx(wall - held).epsilon(1e-12));
}

}  // namespace

TEST_CASE("held time: a grid run paused by the live page leaves it out of steps_per_second",
          "[live][threaded][outputs]") {
  const HeldRun r = run_held("architectures/m1.yaml", "grid", 300ms, true);
  check_held_relation(r);
  // Held at least while the test waited; the wall clock counts that time too.
  const double held = r.info["train_held_s"].get<double>();
  CHECK(held >= 0.3);
  CHECK(r.info["train_wall_time_s"].get<double>() >= held);
  CHECK(r.info["steps_per_second"].get<double>() >
        r.info["train_steps"].get<double>() / r.info["train_wall_time_s"].get<double>());
}

TEST_CASE("held time: an episodic (arena) run paused by the live page leaves it out too",
          "[live][threaded][outputs][arena]") {
  const HeldRun r = run_held("architectures/arena/base.yaml", "arena", 300ms, true);
  check_held_relation(r);
  CHECK(r.info["train_held_s"].get<double>() >= 0.3);
  CHECK(r.info["steps_per_second"].get<double>() >
        r.info["train_steps"].get<double>() / r.info["train_wall_time_s"].get<double>());
}

TEST_CASE("held time: a run the page watches but never holds has train_held_s 0",
          "[live][threaded][outputs]") {
  const HeldRun r = run_held("architectures/m1.yaml", "free", 0ms, false);
  check_held_relation(r);
  CHECK(r.info["train_held_s"].get<double>() == 0.0);
  CHECK(r.info["steps_per_second"].get<double>() ==
        r.info["train_steps"].get<double>() / r.info["train_wall_time_s"].get<double>());
}
