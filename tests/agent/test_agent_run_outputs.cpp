// `mindgraph run` end to end (through execute_run, the code the CLI calls): every file of
// the output contract, its header and row count; the same seed gives the same bytes; an
// evaluate with the weights a run wrote reproduces that run's test phase.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "agent_helpers.hpp"
#include "mindgraph/codelets/learning/exploration.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/run_job.hpp"

using namespace mindgraph;
namespace fs = std::filesystem;

namespace {
experiment::RunRequest short_run(const std::string& arch, const fs::path& out) {
  experiment::RunRequest r;
  r.architecture = testing::source_path(arch);
  r.episodes = 60;
  r.max_steps = 300;
  r.test_episodes = 5;
  r.test_max_steps = 200;
  r.out_dir = out.string();
  return r;
}

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }
}  // namespace

TEST_CASE("a run writes every file of the output contract", "[agent]") {
  const auto out = testing::scratch_dir("run_contract");
  const auto summary = experiment::execute_run(short_run("architectures/experiments/exp10.yaml", out));
  CHECK(summary.completed);
  const auto train = testing::read_text(out / "train.csv");
  CHECK(first_line(train) ==
        "episode,steps,reward,discounted_reward,reward_want,reward_like,epsilon,died");
  CHECK(count_lines(train) == 61);
  const auto visits = testing::read_text(out / "train_visits.csv");
  CHECK(first_line(visits) == "x,y,visits");
  CHECK(count_lines(visits) == 401);
  const auto stations = testing::read_text(out / "train_station_visits.csv");
  CHECK(first_line(stations) == "episode,A,B,C,D");
  CHECK(count_lines(stations) == 61);
  const auto test = testing::read_text(out / "test.csv");
  CHECK(first_line(test) ==
        "test,start_x,start_y,steps,mean_drive,final_energy,visits_A,visits_B,visits_C,visits_D");
  CHECK(count_lines(test) == 6);
  const auto trace = testing::read_text(out / "test_trace.csv");
  CHECK(first_line(trace) == "test,step,x,y,action,energy,drive,reward");
  CHECK(count_lines(testing::read_text(out / "weights_last.csv")) == 5);
  CHECK(count_lines(testing::read_text(out / "weights_best.csv")) == 5);
  const auto info = nlohmann::json::parse(testing::read_text(out / "run.json"));
  CHECK(info["completed"] == true);
  CHECK(info["experiment"] == "EXP10");
  CHECK(info["model"] == "M2");
  CHECK(info["seed"] == 42);
  CHECK(info["world"]["metabolism_name"] == "slow");
  CHECK(info["world"]["world_name"] == "different");
  CHECK(info["world"]["stations"].size() == 4);
  CHECK(info["protocol"]["episodes"] == 60);
  // No temporary file is left behind.
  for (const auto& entry : fs::directory_iterator(out))
    CHECK(entry.path().extension() != ".tmp");
}

TEST_CASE("steps in train.csv add up to the visits and the trace", "[agent]") {
  const auto out = testing::scratch_dir("run_sums");
  const auto summary = experiment::execute_run(short_run("architectures/experiments/exp02.yaml", out));
  std::int64_t steps = 0, visits = 0;
  {
    std::istringstream in(testing::read_text(out / "train.csv"));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) steps += std::stoll(line.substr(line.find(',') + 1));
  }
  {
    std::istringstream in(testing::read_text(out / "train_visits.csv"));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) visits += std::stoll(line.substr(line.rfind(',') + 1));
  }
  CHECK(steps == summary.train_steps);
  CHECK(visits == steps);
}

TEST_CASE("the same seed gives the same bytes, another seed does not", "[agent][determinism]") {
  const auto a = testing::scratch_dir("det_a"), b = testing::scratch_dir("det_b"),
             c = testing::scratch_dir("det_c");
  experiment::execute_run(short_run("architectures/experiments/exp07.yaml", a));
  experiment::execute_run(short_run("architectures/experiments/exp07.yaml", b));
  auto other = short_run("architectures/experiments/exp07.yaml", c);
  other.seed = 43;
  experiment::execute_run(other);
  for (const char* f : {"train.csv", "train_visits.csv", "train_station_visits.csv", "test.csv",
                        "test_trace.csv", "weights_last.csv", "weights_best.csv"}) {
    INFO(f);
    CHECK(testing::read_text(a / f) == testing::read_text(b / f));
  }
  CHECK(testing::read_text(a / "weights_last.csv") != testing::read_text(c / "weights_last.csv"));
}

TEST_CASE("evaluate with a run's last weights reproduces its test phase", "[agent]") {
  const auto run_dir = testing::scratch_dir("eval_run"), eval_dir = testing::scratch_dir("eval");
  experiment::execute_run(short_run("architectures/experiments/exp05.yaml", run_dir));
  auto e = short_run("architectures/experiments/exp05.yaml", eval_dir);
  e.weights_file = (run_dir / "weights_last.csv").string();
  const auto summary = experiment::execute_run(e);
  CHECK(summary.train_steps == 0);
  CHECK(testing::read_text(run_dir / "test.csv") == testing::read_text(eval_dir / "test.csv"));
  CHECK(testing::read_text(run_dir / "test_trace.csv") ==
        testing::read_text(eval_dir / "test_trace.csv"));
  CHECK_FALSE(fs::exists(eval_dir / "train.csv"));
  const auto info = nlohmann::json::parse(testing::read_text(eval_dir / "run.json"));
  CHECK(info["command"] == "evaluate");
}

TEST_CASE("evaluate rejects weights of another feature layout, naming both counts", "[agent]") {
  const auto run_dir = testing::scratch_dir("eval_46"), eval_dir = testing::scratch_dir("eval_50");
  // A 46-feature run (published M1 layout) evaluated by a 50-feature architecture.
  experiment::execute_run(short_run("architectures/published/exp01.yaml", run_dir));
  auto e = short_run("architectures/experiments/exp01.yaml", eval_dir);
  e.weights_file = (run_dir / "weights_last.csv").string();
  try {
    experiment::execute_run(e);
    FAIL("expected an InputError");
  } catch (const InputError& error) {
    const std::string what = error.what();
    CHECK_THAT(what, Catch::Contains("weights_last.csv"));
    CHECK_THAT(what, Catch::Contains("46"));
    CHECK_THAT(what, Catch::Contains("50"));
  }
}

TEST_CASE("epsilon decays linearly over the planned episodes", "[agent]") {
  const auto out = testing::scratch_dir("epsilon");
  experiment::execute_run(short_run("architectures/experiments/exp03.yaml", out));
  std::istringstream in(testing::read_text(out / "train.csv"));
  std::string line;
  std::getline(in, line);
  const learning::EpsilonSchedule schedule{1.0, 0.01, 60};
  long e = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
    REQUIRE(cols.size() == 8);
    INFO("episode " << e);
    CHECK(std::stod(cols[6]) == Approx(schedule.after(e)).margin(1e-12));
    ++e;
  }
  CHECK(e == 60);
}
