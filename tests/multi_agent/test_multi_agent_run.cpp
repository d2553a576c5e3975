// A multi-agent run end to end (execute_run, the code `mindgraph run` calls): the run folder
// holds the single-agent files per agent and interactions.csv; the same seed gives the same
// bytes, another seed other bytes; the agents' streams differ; bad agents: entries are
// errors naming file:line.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "multi_agent_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::testing;
namespace fs = std::filesystem;

namespace {
experiment::RunRequest short_run(const std::string& file, const fs::path& out,
                                 std::uint64_t seed = 42) {
  experiment::RunRequest r;
  r.architecture = std::string(MINDGRAPH_SOURCE_DIR) + "/" + file;
  r.out_dir = out.string();
  r.seed = seed;
  r.episodes = 30;
  r.max_steps = 300;
  r.test_episodes = 3;
  r.test_max_steps = 300;
  return r;
}
std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
const char* const kAgentFiles[] = {"train.csv", "train_visits.csv", "train_station_visits.csv",
                                   "test.csv",  "weights_last.csv", "weights_best.csv"};
}  // namespace

TEST_CASE("multi-agent run: per-agent outputs and the interaction file", "[multi_agent]") {
  const auto out = ma_scratch("ma_run_outputs");
  const auto s =
      experiment::execute_run(short_run("architectures/multi_agent/fast_m1_vs_slow_m2.yaml", out));
  CHECK(s.completed);
  for (const char* agent : {"fast_m1", "slow_m2"})
    for (const char* f : kAgentFiles) {
      INFO(agent << "/" << f);
      CHECK(fs::is_regular_file(out / "agents" / agent / f));
    }
  const std::string train = read(out / "agents" / "fast_m1" / "train.csv");
  CHECK(std::count(train.begin(), train.end(), '\n') == 31);  // header + 30 episodes
  const std::string inter = read(out / "interactions.csv");
  CHECK(inter.rfind("phase,episode,station,contested_steps,encounters,held_fast_m1,"
                    "held_slow_m2,denied_fast_m1,denied_slow_m2\n",
                    0) == 0);
  CHECK(std::count(inter.begin(), inter.end(), '\n') == 1 + (30 + 3) * 4);  // per station
  CHECK(inter.find("\ntest,2,D,") != std::string::npos);
  const std::string json = read(out / "run.json");
  CHECK(json.find("\"completed\": true") != std::string::npos);
  CHECK(json.find("\"folder\": \"agents/slow_m2\"") != std::string::npos);
  // Two bodies in one grid: their own metabolisms.
  CHECK(json.find("\"metabolism\": 3.0") != std::string::npos);
  CHECK(json.find("\"metabolism\": 0.1") != std::string::npos);
}

TEST_CASE("multi-agent run: same seed, same bytes, another seed, other bytes", "[multi_agent]") {
  const char* file = "architectures/multi_agent/two_m1_social.yaml";
  const auto one = ma_scratch("ma_det_one");
  const auto two = ma_scratch("ma_det_two");
  const auto other = ma_scratch("ma_det_other");
  experiment::execute_run(short_run(file, one));
  experiment::execute_run(short_run(file, two));
  experiment::execute_run(short_run(file, other, 43));
  for (const char* agent : {"a", "b"})
    for (const char* f : kAgentFiles) {
      INFO(agent << "/" << f);
      CHECK(read(one / "agents" / agent / f) == read(two / "agents" / agent / f));
    }
  CHECK(read(one / "interactions.csv") == read(two / "interactions.csv"));
  CHECK(read(one / "agents/a/train.csv") != read(other / "agents/a/train.csv"));
  // Two identical architectures, two streams: the agents did not live the same episodes.
  CHECK(read(one / "agents/a/train.csv") != read(one / "agents/b/train.csv"));
  CHECK(experiment::agent_seed(42, 0, 0) != experiment::agent_seed(42, 1, 0));
  CHECK(experiment::agent_seed(42, 1, 5) == experiment::agent_seed(42, 1, 0) + 5);
}

TEST_CASE("multi-agent: bad agents: entries are errors naming the file and line", "[multi_agent]") {
  const auto dir = ma_scratch("ma_bad");
  const auto message = [&](const std::string& agents, const std::string& extra = {}) {
    const std::string file = write_experiment(dir, agents, extra);
    try {
      experiment::Experiment e(file);
    } catch (const InputError& e) {
      std::string all;
      for (const auto& d : e.diagnostics())
        all += d.where.file + ":" + std::to_string(d.where.line) + ": " + d.message + "; " +
               d.expected + "\n";
      return all;
    }
    return std::string("no error");
  };
  CHECK_THAT(message("  - {name: 'a/b', extends: stand.yaml}\n"),
             Catch::Contains("experiment.yaml:3: agent name 'a/b' is not safe"));
  CHECK_THAT(message("  - {name: a, extends: stand.yaml}\n  - {name: a, extends: stand.yaml}\n"),
             Catch::Contains("two agents are named 'a'"));
  CHECK_THAT(message("  - {name: a}\n"), Catch::Contains("agents[0] has no architecture"));
  CHECK_THAT(message("  - {name: a, extends: nowhere.yaml}\n"),
             Catch::Contains("agent 'a' (") && Catch::Contains("nowhere.yaml"));
  CHECK_THAT(message("  - {name: a, extends: stand.yaml, start: [25, 3]}\n"),
             Catch::Contains("starts at (25, 3), outside the 20x20 grid"));
  CHECK_THAT(message("  - {name: a, extends: stand.yaml, colour: red}\n"),
             Catch::Contains("unknown key 'colour' in agents[0]"));
  CHECK_THAT(message("  - {name: a, extends: stand.yaml}\n",
                     "interaction: {capacity: 1, stations: {Q: 1}}\n"),
             Catch::Contains("the world has no station 'Q'"));
  // Two grids that differ: only the body may.
  CHECK_THAT(message("  - {name: a, extends: stand.yaml}\n"
                     "  - {name: b, extends: stand.yaml, set: [\"world.preset=same\"]}\n"),
             Catch::Contains("agent 'b' has other stations") &&
                 Catch::Contains("only the needs, the agent's body, may differ"));
  CHECK(message("  - {name: a, extends: stand.yaml}\n"
                "  - {name: b, extends: stand.yaml, set: [\"world.metabolism=fast\"]}\n") ==
        "no error");
}

TEST_CASE("multi-agent: validate reports what the run refuses: no agents, another protocol",
          "[multi_agent]") {
  // Found by fuzz_multi_agent (tests/fuzz/regression/multi_agent/no_agents_key.yaml: a
  // comment had swallowed the agents: list; agents_with_empty_run.yaml: one had emptied
  // run:): validate said ok, run refused the file.
  const auto dir = ma_scratch("ma_no_agents");
  const std::string file = (dir / "experiment.yaml").string();
  write_file(file, "name: NO_AGENTS\ninteraction: {capacity: 1}\nrun: {protocol: multi_agent}\n");
  const auto problems = validate_architecture(file);
  REQUIRE(problems.size() == 1);
  CHECK(problems.front().where.file == file);
  CHECK_THAT(problems.front().message, Catch::Contains("the file has no agents: key"));
  CHECK_THAT(problems.front().expected, Catch::Contains("protocol multi_agent runs the agents"));
  CHECK_THROWS_WITH(experiment::Experiment(file), Catch::Contains("the file has no agents: key"));
  // agents: with an empty run: (so the protocol is grid_episodic, whose other problems
  // validate leaves to a file's run: section, and there is none): the protocol is named.
  write_file(file,
             "name: NULL_RUN\nagents:\n  - {name: a, extends: stand.yaml}\nrun:\n  # all gone\n");
  write_stand_agent(dir);
  const auto null_run = validate_architecture(file);
  REQUIRE(null_run.size() == 1);
  CHECK_THAT(null_run.front().message,
             Catch::Contains("a file with agents: runs protocol 'grid_episodic'"));
  CHECK(null_run.front().expected == "run: {protocol: multi_agent}");
  CHECK_THROWS_AS(experiment::Experiment(file), InputError);
  // A single-agent file has no agents: and is not asked for them.
  CHECK(
      validate_architecture(std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/m1.yaml").empty());
}

TEST_CASE("multi-agent: a run beyond the limits is refused before anything is written",
          "[multi_agent]") {
  // Before, `mindgraph run` of a multi-agent experiment had no limit: --episodes 1000000000
  // allocated every agent's record for them (std::bad_alloc, exit 1, or the machine's memory).
  const auto out = ma_scratch("ma_too_large");
  auto req = short_run("architectures/multi_agent/two_m1_different.yaml", out / "run");
  req.episodes = 1000000000;
  try {
    experiment::execute_run(req);
    FAIL("the run was not refused");
  } catch (const InputError& e) {
    REQUIRE(e.diagnostics().size() == 1);
    const Diagnostic& d = e.diagnostics().front();
    CHECK(d.where.file == req.architecture);
    CHECK_THAT(d.message, Catch::Contains("this run is too large: it needs ~") &&
                              Catch::Contains("of memory (limit 8 GiB)"));
    CHECK_THAT(d.expected, Catch::Contains("--force"));
  }
  CHECK_FALSE(fs::exists(out / "run"));
  // The estimate counts every agent: two agents, twice one agent's steps.
  experiment::Experiment exp(req.architecture);
  const auto& p = dynamic_cast<const experiment::MultiAgentProtocol&>(exp.protocol());
  const experiment::RunEstimate e = experiment::estimate_multi_agent_run(p);
  CHECK(e.steps == 2.0 * (25000.0 * 5000 + 50.0 * 8000));
  CHECK(e.memory_bytes < experiment::kMaxEstimatedMemoryBytes);
  CHECK(e.memory_bytes > 2 * 25000.0 * 56);
}

TEST_CASE("multi-agent: sweeps and evaluate are refused with an input error saying so",
          "[multi_agent]") {
  const auto out = ma_scratch("ma_refused");
  auto req = short_run("architectures/multi_agent/two_m1_different.yaml", out);
  CHECK_THROWS_WITH(experiment::estimate_request(req),
                    Catch::Contains("runs with `mindgraph run` only"));
  req.weights_file = (out / "w.csv").string();
  CHECK_THROWS_WITH(experiment::execute_run(req), Catch::Contains("has no evaluate"));
}
