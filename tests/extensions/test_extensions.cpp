// The extension examples (docs/extensions.md): every architecture under
// architectures/extensions/ validates and trains briefly; the codelets added for them
// (reward.multi_drive, emotion.distress, emotion.mood, reward.emotion_modulated,
// liking.habituating, drive.need) follow their documented formulas; and runs in the less
// friendly worlds behave as claimed: no recharge in a closed window, slips change paths
// deterministically per seed, a 30 x 30 world runs with 70 features, water stations serve
// only water.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../agent/agent_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/reward/reward.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/experiment/run_job.hpp"

using namespace mindgraph;
namespace fs = std::filesystem;

namespace {

// A Mind built from an architecture file, driven by hand: the action selection is switched
// off and the test writes the action; no learning, no exploration.
struct Manual {
  std::unique_ptr<Mind> mind;
  const grid::GridWorldConfig* world = nullptr;
  grid::GridState* state = nullptr;

  explicit Manual(const std::string& file, const std::vector<std::string>& overrides = {},
                  std::uint64_t seed = 42) {
    const Architecture arch = load_architecture(testing::source_path(file), overrides);
    mind = build_mind(arch, seed);
    world = mind->find_service<grid::GridWorldConfig>();
    state = &mind->memory("world").mutable_ref<grid::GridState>();
    mind->codelet("select").set_enabled(false);
    mind->context().learning = false;
    mind->context().exploring = false;
  }
  void start(int x, int y, std::array<double, grid::kMaxNeeds> levels) {
    mind->begin_episode();
    grid::place(*world, *state, x, y, levels);
    mind->memory("world").touch();
    mind->settle(mind->memory("world"));
  }
  void act(int action) {
    mind->memory("action").mutable_ref<std::int64_t>() = action;
    mind->step();
  }
  double value(const char* memory) const { return mind->memory(memory).get<double>(); }
};

// A Mind with a few double memories and one codelet, for formula checks.
struct Bench {
  Mind mind{1};
  Bench(const std::vector<std::string>& doubles, const std::string& type, const Wiring& w) {
    for (const auto& name : doubles) mind.create_memory<double>(name, 0.0);
    mind.create_memory<std::int64_t>("dominant", 0);
    mind.add_codelet("c", type, w);
  }
  void set(const char* name, double v) { mind.memory(name).mutable_ref<double>() = v; }
  double get(const char* name) const { return mind.memory(name).get<double>(); }
};

std::vector<std::string> extension_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(testing::source_path("architectures/extensions")))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

experiment::RunRequest short_run(const std::string& arch, const fs::path& out) {
  experiment::RunRequest r;
  r.architecture = arch;
  r.episodes = 30;
  r.max_steps = 300;
  r.test_episodes = 3;
  r.test_max_steps = 200;
  r.out_dir = out.string();
  return r;
}

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST_CASE("extensions: every extension architecture validates and trains briefly",
          "[extensions]") {
  const auto files = extension_files();
  REQUIRE(files.size() >= 7);
  for (const auto& file : files) {
    INFO(file);
    const auto problems = validate_architecture(file);
    for (const auto& p : problems) UNSCOPED_INFO(p.str());
    CHECK(problems.empty());
    const auto out = testing::scratch_dir("ext_" + fs::path(file).stem().string());
    const auto summary = experiment::execute_run(short_run(file, out));
    CHECK(summary.completed);
    CHECK(count_lines(testing::read_text(out / "train.csv")) == 31);
    CHECK(count_lines(testing::read_text(out / "test.csv")) == 4);
  }
}

TEST_CASE("extensions: reward.multi_drive sums weighted drive rewards, urgency dominates",
          "[extensions]") {
  const auto wiring = [](std::vector<double> priority, std::vector<double> threshold,
                         const char* urgency) {
    Wiring w;
    w.in("drive", "d1").in("drive2", "d2").out("reward", "r").out("want", "want")
        .out("dominant", "dominant");
    w.param("priority", priority).param("urgency_threshold", threshold)
        .param("urgency", std::string(urgency));
    return w;
  };
  SECTION("no urgency threshold: sum_i priority_i R1(D_i)") {
    Bench b({"d1", "d2", "r", "want"}, "reward.multi_drive", wiring({2.0, 0.5}, {}, "dominate"));
    b.set("d1", -5.0);
    b.set("d2", 0.5);
    b.mind.step();
    CHECK(b.get("r") == 2.0 * -5.0 + 0.5 * 1.0);
    CHECK(b.get("want") == b.get("r"));
    CHECK(b.mind.memory("dominant").get<std::int64_t>() == -1);
    b.set("d2", 4.0);  // above homeostasis: -0.5 D
    b.mind.step();
    CHECK(b.get("r") == 2.0 * -5.0 + 0.5 * -2.0);
  }
  SECTION("dominate: an urgent drive alone counts") {
    Bench b({"d1", "d2", "r", "want"}, "reward.multi_drive",
            wiring({1.0, 1.5}, {15.0, 10.0}, "dominate"));
    b.set("d1", -5.0);
    b.set("d2", -12.0);  // deficit 12 >= 10: urgent
    b.mind.step();
    CHECK(b.get("r") == 1.5 * -12.0);
    CHECK(b.mind.memory("dominant").get<std::int64_t>() == 1);
    b.set("d1", -20.0);  // both urgent: 20 / 15 > 12 / 10, energy is the most urgent
    b.mind.step();
    CHECK(b.get("r") == -20.0 + 1.5 * -12.0);
    CHECK(b.mind.memory("dominant").get<std::int64_t>() == 0);
    b.set("d1", -5.0);
    b.set("d2", -9.0);  // nothing urgent: both count
    b.mind.step();
    CHECK(b.get("r") == -5.0 + 1.5 * -9.0);
  }
  SECTION("boost: an urgent drive's priority is multiplied") {
    auto w = wiring({1.0, 1.0}, {15.0, 10.0}, "boost");
    w.param("urgency_boost", 3.0);
    Bench b({"d1", "d2", "r", "want"}, "reward.multi_drive", w);
    b.set("d1", 0.2);
    b.set("d2", -10.0);
    b.mind.step();
    CHECK(b.get("r") == 1.0 + 3.0 * -10.0);
  }
  SECTION("a priority list of the wrong length is an error naming the drives") {
    try {
      Bench b({"d1", "d2", "r", "want"}, "reward.multi_drive",
              wiring({1.0, 1.0, 1.0}, {}, "dominate"));
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Catch::Contains("priority has 3 values, but 2 drives are bound"));
    }
  }
}

TEST_CASE("extensions: emotion.distress rises between onset and saturation, with inertia",
          "[extensions]") {
  Wiring w;
  w.in("drive", "d1").in("drive2", "d2").out("distress", "e");
  w.param("onset", std::vector<double>{10.0, 4.0}).param("saturation", std::vector<double>{25.0, 8.0});
  Bench b({"d1", "d2", "e"}, "emotion.distress", w);
  b.set("d1", -5.0);
  b.mind.step();
  CHECK(b.get("e") == 0.0);
  b.set("d1", -17.5);
  b.mind.step();
  CHECK(b.get("e") == Approx(0.5));
  b.set("d2", -7.0);  // the second drive is more distressing: (7 - 4) / 4
  b.mind.step();
  CHECK(b.get("e") == Approx(0.75));
  b.set("d1", -40.0);
  b.mind.step();
  CHECK(b.get("e") == 1.0);

  Wiring slow;
  slow.in("drive", "d1").out("distress", "e").param("rate", 0.5);
  Bench s({"d1", "e"}, "emotion.distress", slow);
  s.set("d1", -30.0);  // target 1
  s.mind.step();
  CHECK(s.get("e") == 0.5);
  s.mind.step();
  CHECK(s.get("e") == 0.75);
  s.mind.begin_episode();
  CHECK(s.get("e") == 0.0);
}

TEST_CASE("extensions: emotion.mood is tanh of a moving average of the reward",
          "[extensions]") {
  Wiring w;
  w.in("reward", "r").out("mood", "mood").param("rate", 0.1).param("scale", 5.0);
  Bench b({"r", "mood"}, "emotion.mood", w);
  b.mind.begin_episode();
  b.set("r", -10.0);
  b.mind.step();  // the first cycle of an episode is not integrated
  CHECK(b.get("mood") == 0.0);
  double m = 0.0;
  for (int k = 0; k < 20; ++k) {
    b.mind.step();
    m = 0.9 * m + 0.1 * -10.0;
    CHECK(b.get("mood") == Approx(std::tanh(m / 5.0)));
  }
  CHECK(b.get("mood") < -0.7);
  b.mind.begin_episode();  // reset: episode
  CHECK(b.get("mood") == 0.0);
}

TEST_CASE("extensions: reward.emotion_modulated scales the wanting and liking parts",
          "[extensions]") {
  Wiring w;
  w.in("drive", "d").in("emotion", "e").in("liking", "l").out("reward", "r").out("want", "want")
      .out("like", "like");
  Bench b({"d", "e", "l", "r", "want", "like"}, "reward.emotion_modulated", w);
  b.set("d", -12.0);
  b.set("l", 4.0);
  b.mind.step();  // no emotion: M2's R2 = R1 + L
  CHECK(b.get("r") == -12.0 + 4.0);
  b.set("e", 1.0);  // full distress, defaults want_gain 2, like_gain -1
  b.mind.step();
  CHECK(b.get("want") == 3.0 * -12.0);
  CHECK(b.get("like") == 0.0);
  CHECK(b.get("r") == -36.0);
  b.set("e", 0.5);
  b.mind.step();
  CHECK(b.get("r") == 2.0 * -12.0 + 0.5 * 4.0);
}

TEST_CASE("extensions: M2 with distress is M2 while the energy is >= 20", "[extensions]") {
  Manual m2("architectures/m2.yaml"), distress("architectures/extensions/m2_distress.yaml");
  for (double energy : {20.0, 29.0, 30.0, 31.0, 45.0}) {
    for (auto [x, y] : {std::pair{2, 16}, std::pair{10, 10}, std::pair{4, 2}}) {
      m2.start(x, y, {energy, 0, 0, 0});
      distress.start(x, y, {energy, 0, 0, 0});
      m2.act(0);
      distress.act(0);
      INFO("energy " << energy << " at (" << x << ", " << y << ")");
      if (energy - 1 >= 20) CHECK(distress.value("distress") == 0.0);
      if (energy - 1 >= 20) CHECK(distress.value("reward") == m2.value("reward"));
    }
  }
  // Low energy outside a station: the distress amplifies the punishment.
  m2.start(10, 10, {6.0, 0, 0, 0});
  distress.start(10, 10, {6.0, 0, 0, 0});
  m2.act(0);
  distress.act(0);  // energy 5, D1 -25, distress 1
  CHECK(distress.value("distress") == 1.0);
  CHECK(m2.value("reward") == -25.0);
  CHECK(distress.value("reward") == -75.0);
}

TEST_CASE("extensions: liking.habituating wears off inside a station and recovers away",
          "[extensions]") {
  Manual m("architectures/extensions/m2_habituation.yaml");
  m.start(2, 16, {30, 0, 0, 0});  // inside C, pleasure 4
  double expected = 4.0;
  for (int k = 0; k < 100; ++k) {
    m.act(0);
    INFO("step " << k + 1);
    REQUIRE(m.value("liking") == Approx(expected).epsilon(1e-12));
    expected *= 0.99;
  }
  const double habituated = m.value("liking");
  CHECK(habituated < 0.4 * 4.0);
  // Leave C for 100 steps (Right x 3 then Stop), come back: partly recovered.
  for (int k = 0; k < 3; ++k) m.act(4);
  for (int k = 0; k < 94; ++k) m.act(0);
  for (int k = 0; k < 3; ++k) m.act(3);
  const double back = m.value("liking");
  CHECK(back > habituated);
  CHECK(back < 4.0);
  m.start(2, 16, {30, 0, 0, 0});  // a new episode: reset: episode
  m.act(0);
  CHECK(m.value("liking") == 4.0);

  Manual never("architectures/extensions/m2_habituation.yaml",
               {"codelets.liking.params.reset=never"});
  never.start(2, 16, {30, 0, 0, 0});
  for (int k = 0; k < 50; ++k) never.act(0);
  never.start(2, 16, {30, 0, 0, 0});
  never.act(0);
  CHECK(never.value("liking") == Approx(4.0 * std::pow(0.99, 50)));
}

TEST_CASE("extensions: a closed station gives no recharge in its window, then recharges",
          "[extensions]") {
  Manual m("architectures/extensions/closed_stations.yaml");
  const auto& b = m.world->stations[1];
  REQUIRE(b.name == "B");
  REQUIRE(b.recharge == 4.0);
  m.start(b.x0, b.y0, {40, 0, 0, 0});
  for (int k = 0; k < 20; ++k) {
    m.act(0);
    REQUIRE(m.state->station == 1);
    REQUIRE(m.state->energy() == 40.0 - (k + 1));  // decay 1, no recharge
  }
  // The window is [0, 400) of every 800: from episode step 400 the station recharges.
  m.state->step = 400;
  m.act(0);
  CHECK(m.state->energy() == 20.0 - 1.0 + 4.0);
  m.state->step = 800;  // closed again
  m.act(0);
  CHECK(m.state->energy() == 23.0 - 1.0);
  // Station A (open, recharge 1) holds a full battery.
  m.start(4, 2, {50, 0, 0, 0});
  m.act(0);
  CHECK(m.state->energy() == 50.0);
}

TEST_CASE("extensions: slips change the path, deterministically per seed", "[extensions]") {
  const auto path = [](std::uint64_t seed, double slip) {
    Manual m("architectures/extensions/slippery.yaml",
             {"world.slip_probability=" + std::to_string(slip)}, seed);
    m.start(0, 10, {50, 0, 0, 0});
    std::vector<std::tuple<int, int, int>> steps;
    for (int k = 0; k < 200; ++k) {
      m.act(k % 2 == 0 ? 1 : 2);  // Up, Down, Up, ...: without slips the agent oscillates
      steps.emplace_back(m.state->x, m.state->y, m.state->last_action);
    }
    return steps;
  };
  const auto a = path(42, 0.1), b = path(42, 0.1), c = path(43, 0.1), none = path(42, 0.0);
  CHECK(a == b);
  CHECK(a != c);
  int slipped = 0;
  for (int k = 0; k < 200; ++k) {
    const int intended = k % 2 == 0 ? 1 : 2;
    if (std::get<2>(a[k]) != intended) ++slipped;
    CHECK(std::get<2>(none[k]) == intended);
  }
  CHECK(slipped >= 5);   // about 20 expected (probability 0.1)
  CHECK(slipped <= 45);
  for (const auto& [x, y, action] : none) CHECK(x == 0);
}

TEST_CASE("extensions: slippery runs repeat per seed, the test phase differs by seed only by slips",
          "[extensions]") {
  const auto file = testing::source_path("architectures/extensions/slippery.yaml");
  const auto a = testing::scratch_dir("slip_a"), b = testing::scratch_dir("slip_b");
  experiment::execute_run(short_run(file, a));
  experiment::execute_run(short_run(file, b));
  CHECK(testing::read_text(a / "test_trace.csv") == testing::read_text(b / "test_trace.csv"));
  CHECK(testing::read_text(a / "train.csv") == testing::read_text(b / "train.csv"));
  // The same weights, greedy (the test phase draws nothing but the slips), from two seeds
  // and without slips.
  const auto e1 = testing::scratch_dir("slip_e1"), e1b = testing::scratch_dir("slip_e1b"),
             e2 = testing::scratch_dir("slip_e2"), e0 = testing::scratch_dir("slip_e0");
  auto r1 = short_run(file, e1);
  r1.weights_file = (a / "weights_last.csv").string();
  auto r1b = r1;
  r1b.out_dir = e1b.string();
  auto r2 = r1;
  r2.out_dir = e2.string();
  r2.seed = 7;
  auto r0 = r1;
  r0.out_dir = e0.string();
  r0.overrides = {"world.slip_probability=0"};
  for (const auto* r : {&r1, &r1b, &r2, &r0}) experiment::execute_run(*r);
  const auto t1 = testing::read_text(e1 / "test_trace.csv");
  CHECK(t1 == testing::read_text(e1b / "test_trace.csv"));
  CHECK(t1 != testing::read_text(e2 / "test_trace.csv"));
  CHECK(t1 != testing::read_text(e0 / "test_trace.csv"));
}

TEST_CASE("extensions: a 30 x 30 world runs with 70 features", "[extensions]") {
  Manual m("architectures/extensions/grid30.yaml");
  CHECK(m.world->width == 30);
  CHECK(m.world->height == 30);
  CHECK(m.mind->memory("features").get<Vector>().size() == 70);
  CHECK(m.mind->memory("weights").get<Matrix>().cols() == 70);
  m.start(29, 29, {30, 0, 0, 0});
  m.act(1);  // Up at the border: stays
  CHECK(m.state->y == 29);
  const auto& f = m.mind->memory("features").get<Vector>();
  CHECK(f[10 + 29] == 1.0);       // Y29 (after D1, MinDist, 4 direction, 4 See bits)
  CHECK(f[10 + 30 + 29] == 1.0);  // X29
  const auto out = testing::scratch_dir("grid30");
  const auto summary =
      experiment::execute_run(short_run(testing::source_path("architectures/extensions/grid30.yaml"), out));
  CHECK(summary.completed);
  CHECK(count_lines(testing::read_text(out / "train_visits.csv")) == 901);
  const auto info = nlohmann::json::parse(testing::read_text(out / "run.json"));
  CHECK(info["world"]["width"] == 30);
  std::istringstream w(testing::read_text(out / "weights_last.csv"));
  std::string line;
  std::getline(w, line);
  CHECK(std::count(line.begin(), line.end(), ',') == 69);
}

TEST_CASE("extensions: two drives: water stations serve water only, the reward combines both",
          "[extensions]") {
  Manual m("architectures/extensions/two_drives.yaml");
  REQUIRE(m.world->needs.size() == 2);
  CHECK(m.mind->memory("features").get<Vector>().size() == 51);
  const auto& w1 = m.world->stations[1];
  REQUIRE(w1.name == "W1");
  m.start(w1.x0, w1.y0, {40, 10, 0, 0});
  m.act(0);
  CHECK(m.state->level[0] == 39.0);  // energy: decay 1, no recharge here
  CHECK(m.state->level[1] == 12.5);  // water: -0.5 + 3
  CHECK(m.value("drive") == 9.0);
  CHECK(m.value("thirst") == -7.5);
  // Nothing urgent (energy deficit 0 < 15, water 7.5 < 10): R1(9) + R1(-7.5).
  CHECK(m.value("reward") == motivation::r1(9.0) + motivation::r1(-7.5));
  m.start(4, 2, {40, 8, 0, 0});  // in A, water 7.5 after the step: deficit 12.5, urgent
  m.act(0);
  CHECK(m.state->level[0] == 42.0);
  CHECK(m.state->level[1] == 7.5);
  CHECK(m.value("reward") == motivation::r1(-12.5));  // dominate: the water drive alone
  // The report's drive is the energy drive.
  const Architecture arch =
      load_architecture(testing::source_path("architectures/extensions/two_drives.yaml"));
  CHECK(arch.run["bindings"]["drive"].as<std::string>() == "drive");
}

TEST_CASE("extensions: drive.need takes the homeostasis from the world", "[extensions]") {
  Manual m("architectures/extensions/two_drives.yaml", {"world.needs[1].homeostasis=15"});
  m.start(10, 10, {40, 20.5, 0, 0});
  m.act(0);
  CHECK(m.value("thirst") == 20.0 - 15.0);
  const auto problems = validate_architecture(
      testing::source_path("architectures/extensions/two_drives.yaml"),
      {"codelets.thirst_drive.params.need=wter"});
  REQUIRE_FALSE(problems.empty());
  CHECK_THAT(problems[0].str(), Catch::Contains("the world's needs are energy, water"));
}
