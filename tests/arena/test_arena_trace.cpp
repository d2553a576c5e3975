// What an arena run shows beyond its needs (issue 28, item 5): the world's picture (walls,
// obstacles, patches, rays) and its state per step (x, y, heading, the rays' readings, the
// patches' fill) through World::picture_json / trace_fields / trace_state: in run.json's
// world, in test_world.csv and train_world.csv (the same pose sensing.arena_pose records), in
// a resumed run exactly as in the uninterrupted one, in the live page's frames, and in
// `mindgraph view`'s replay of a run folder (its architecture rebuilt, its files served).
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../agent/agent_helpers.hpp"
#include "../live/live_session_helpers.hpp"
#include "arena_test_world.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/live/run_folder.hpp"
#include "mindgraph/live/session.hpp"

namespace fs = std::filesystem;
namespace ex = mindgraph::experiment;

namespace {

std::vector<std::vector<double>> csv_rows(const fs::path& file, std::string* header) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  if (header != nullptr) *header = line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) row.push_back(std::stod(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

ex::RunRequest trace_request(const std::string& name, const fs::path& out, int episodes) {
  ex::RunRequest r;
  r.architecture = mindgraph::testing::source_path("architectures/arena/" + name);
  r.episodes = episodes;
  r.max_steps = 150;
  r.test_episodes = 3;
  r.test_max_steps = 150;
  r.checkpoint_every = 0;
  r.out_dir = out.string();
  return r;
}

}  // namespace

TEST_CASE("arena world: its picture and its state per step, for the live page and the traces",
          "[arena][live]") {
  auto config = mindgraph::testing::small_arena();
  config.rays.count = 3;
  config.rays.fov = 90;
  config.rays.range = 0.3;
  config.patches[0].capacity = 2.0;
  config.obstacles.push_back({mindgraph::arena::Shape::Kind::Circle, {0.2, 0.8}, {}, 0.05});
  mindgraph::arena::ArenaWorld world(config);
  mindgraph::Rng rng(1);
  world.reset(rng);
  const auto picture = nlohmann::json::parse(world.picture_json());
  CHECK(picture["kind"] == "arena");
  CHECK(picture["width"] == 1.0);
  REQUIRE(picture["obstacles"].size() == 1);
  CHECK(picture["obstacles"][0]["shape"] == "circle");
  CHECK(picture["obstacles"][0]["radius"] == 0.05);
  REQUIRE(picture["patches"].size() == 1);
  CHECK(picture["patches"][0]["kind"] == "food");
  CHECK(picture["patches"][0]["capacity"] == 2.0);
  CHECK(picture["rays"]["count"] == 3);
  REQUIRE(picture["rays"]["angles"].size() == 3);
  CHECK(picture["rays"]["angles"][0].get<double>() == Approx(-M_PI / 4));  // the right edge
  CHECK(picture["rays"]["angles"][1].get<double>() == Approx(0.0).margin(1e-12));

  const auto& fields = world.trace_fields();
  REQUIRE(fields.size() == 5);
  CHECK(fields[0].name == "x");
  CHECK(fields[2].name == "heading");
  CHECK(fields[3].name == "rays");
  CHECK(fields[3].size == 3);
  CHECK(fields[3].vector);
  CHECK(fields[4].name == "fill");
  CHECK(fields[4].size == 1);

  // Facing the east wall from 0.1 away: the middle ray reads 0.1, the fill is full.
  world.place_robot({0.9, 0.2}, 0.0);
  std::vector<double> state(3 + 3 + 1, -1.0);
  world.trace_state(state);
  CHECK(state[0] == 0.9);
  CHECK(state[1] == 0.2);
  CHECK(state[2] == 0.0);
  CHECK(state[4] == Approx(0.1));
  CHECK(state[6] == 1.0);
  // On the patch, consuming: its fill falls below 1 as what it holds drops.
  world.place_robot({0.8, 0.5}, 0.0);
  world.step(mindgraph::arena::kStay);
  world.trace_state(state);
  CHECK(state[0] == 0.8);
  CHECK(state[6] == Approx(world.patch_amounts()[0] / 2.0));
  CHECK(state[6] < 1.0);
}

TEST_CASE("arena run folder: test_world.csv and train_world.csv hold the robot's trajectory",
          "[arena]") {
  const auto dir = mindgraph::testing::scratch_dir("arena_world_trace");
  auto req = trace_request("m1_scenario_ii.yaml", dir / "out", 9);
  // The pose sensor records the same pose (after each step) through --record.
  req.overrides = {"memories.pose=vector",
                   "codelets.pose={type: sensing.arena_pose, inputs: {world: world}, "
                   "outputs: {pose: pose}}"};
  req.record = "pose";
  REQUIRE(ex::execute_run(req).completed);
  const fs::path out = dir / "out";

  const auto info = nlohmann::json::parse(mindgraph::testing::read_text(out / "run.json"));
  const auto& w = info["world"];
  CHECK(w["picture"]["kind"] == "arena");
  CHECK(w["picture"]["obstacles"].size() == 1);  // scenario II's wall
  CHECK(w["picture"]["patches"].size() == w["places"].size());
  REQUIRE(w["trace_fields"].size() == 5);
  CHECK(w["trace_fields"][3]["name"] == "rays");
  CHECK(w["trace_fields"][3]["size"] == w["picture"]["rays"]["count"]);

  std::string header;
  const auto test = csv_rows(out / "test_world.csv", &header);
  CHECK(header.rfind("test,step,x,y,heading,rays_0,", 0) == 0);
  CHECK(header.find(",fill_0,fill_1,fill_2,fill_3") != std::string::npos);
  const auto trace = csv_rows(out / "test_trace.csv", nullptr);
  // A row per test step and one for each start (step 0).
  CHECK(test.size() == trace.size() + 3);
  std::map<std::pair<int, int>, std::vector<double>> pose;
  for (const auto& r : csv_rows(out / "test_record.csv", nullptr))
    pose[{static_cast<int>(r[0]), static_cast<int>(r[1])}] = r;
  int compared = 0, starts = 0;
  for (const auto& r : test) {
    const auto& range = w["picture"]["rays"]["range"];
    for (std::size_t i = 5; i < 5 + 8; ++i) CHECK((r[i] >= 0 && r[i] <= range.get<double>()));
    if (r[1] == 0) {
      ++starts;
      continue;
    }
    const auto it = pose.find({static_cast<int>(r[0]), static_cast<int>(r[1])});
    REQUIRE(it != pose.end());
    CHECK(r[2] == it->second[2]);  // x, y, heading: the recorded pose, bit for bit
    CHECK(r[3] == it->second[3]);
    CHECK(r[4] == it->second[4]);
    ++compared;
  }
  CHECK(starts == 3);
  CHECK(compared == static_cast<int>(trace.size()));

  // Training: the first, the middle and the last of the 9 episodes, each from its start.
  const auto train = csv_rows(out / "train_world.csv", &header);
  CHECK(header.rfind("episode,step,x,y,heading,rays_0,", 0) == 0);
  const auto steps = csv_rows(out / "train.csv", nullptr);
  std::map<int, int> rows_of;
  for (const auto& r : train) ++rows_of[static_cast<int>(r[0])];
  REQUIRE(rows_of.size() == 3);
  for (const int e : {0, 4, 8}) {
    INFO("episode " << e);
    CHECK(rows_of[e] == static_cast<int>(steps[static_cast<std::size_t>(e)][1]) + 1);
  }
}

TEST_CASE("arena run folder: a resumed run writes the world traces of the uninterrupted one",
          "[arena][checkpoint]") {
  const auto dir = mindgraph::testing::scratch_dir("arena_world_trace_resume");
  auto whole = trace_request("m1_scenario_i.yaml", dir / "a", 12);
  whole.checkpoint_every = 2;
  REQUIRE(ex::execute_run(whole).completed);
  // Stopped after episode 7 (the middle one, 5, already sampled; the last not yet).
  std::atomic<bool> stop{false};
  auto cut = trace_request("m1_scenario_i.yaml", dir / "c", 12);
  cut.checkpoint_every = 2;
  cut.on_episode = [&](const ex::EpisodeStats& s) {
    if (s.phase == ex::Phase::Train && s.episode == 7) stop = true;
  };
  CHECK(ex::execute_run(cut, &stop).interrupted);
  ex::RunRequest resume;
  resume.resume_dir = (dir / "c").string();
  const auto second = ex::execute_run(resume);
  CHECK(second.completed);
  CHECK(second.resumed);
  for (const char* name : {"train_world.csv", "test_world.csv", "train.csv", "test_trace.csv"}) {
    INFO(name);
    const std::string a = mindgraph::testing::read_text(dir / "a" / name);
    CHECK(a.size() > 100);
    CHECK(a == mindgraph::testing::read_text(dir / "c" / name));
  }
}

TEST_CASE("live: an arena run's frames carry the robot's pose, rays and the patches' fill",
          "[arena][live][threaded]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/arena/m2_scenario_iii.yaml"),
                     live_test::live_run(3, 1));
  mindgraph::live::LiveSession session;
  session.attach(&exp);
  const auto arch = nlohmann::json::parse(session.architecture_json());
  const auto& pic = arch["world"]["picture"];
  CHECK(pic["kind"] == "arena");
  CHECK(pic["obstacles"].size() == 1);
  REQUIRE(pic["rays"]["angles"].size() == pic["rays"]["count"]);
  bool finite_patch = false;
  for (const auto& p : pic["patches"]) finite_patch = finite_patch || !p["capacity"].is_null();
  CHECK(finite_patch);  // scenario III's scarce water depletes
  { live_test::RunThread runner(exp, false); }
  session.attach(nullptr);  // the mind is gone: the frame keeps its copy
  const auto state = nlohmann::json::parse(session.state_json());
  const auto& w = state["world"];
  REQUIRE(w["x"].is_number());
  CHECK((w["x"].get<double>() > 0 && w["x"].get<double>() < pic["width"].get<double>()));
  CHECK(w["heading"].is_number());
  CHECK(w["rays"].size() == pic["rays"]["count"]);
  CHECK(w["fill"].size() == pic["patches"].size());
  for (const auto& f : w["fill"]) CHECK((f.get<double>() >= 0 && f.get<double>() <= 1));
  CHECK(w["needs"].size() == 2);
}

TEST_CASE("view: an arena run folder's architecture is rebuilt and its world traces served",
          "[arena][live]") {
  const auto dir = mindgraph::testing::scratch_dir("arena_view");
  REQUIRE(ex::execute_run(trace_request("m2_scenario_ii.yaml", dir / "out", 3)).completed);
  mindgraph::live::RunFolder folder((dir / "out").string());
  const auto arch = nlohmann::json::parse(folder.architecture_json());
  // Rebuilt from run.json in its order (a reader after its writer): the graph, no error.
  CHECK_FALSE(arch.contains("error"));
  CHECK(arch["codelets"].size() > 8);
  CHECK(arch["world"]["picture"]["kind"] == "arena");
  CHECK(arch["world"]["picture"]["obstacles"].size() == 1);
  const auto state = nlohmann::json::parse(folder.state_json());
  const auto& files = state["files"];
  CHECK(std::find(files.begin(), files.end(), "test_world.csv") != files.end());
  CHECK(std::find(files.begin(), files.end(), "train_world.csv") != files.end());
  const auto served = folder.file("test_world.csv");
  REQUIRE(served);
  CHECK(*served == mindgraph::testing::read_text(dir / "out" / "test_world.csv"));
  CHECK(served->rfind("test,step,x,y,heading,", 0) == 0);
  CHECK_FALSE(folder.file("../run.json"));
}
