// The motivational subsystem (docs/cst.md, "The motivational subsystem"): the shared drive
// maths (motivation.hpp) with priority, urgency threshold and emotional distortion, the paper's
// drive as its defaults bit for bit; drive.motivational and drive.secondary in a mind; the
// appraisal codelet (emotion.appraisal) into fear, distress and joy; goal selection
// (goal.select) with hysteresis; bad input as load errors with file:line:col (exit 2 from
// the CLI).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "../loader/loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/drive/motivation.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/wiring.hpp"

namespace {

using mindgraph::Mind;
using mindgraph::Wiring;
namespace mv = mindgraph::motivation;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double get(const Mind& m, const std::string& name) { return m.memory(name).get<double>(); }

std::int64_t get_int(const Mind& m, const std::string& name) {
  return m.memory(name).get<std::int64_t>();
}

}  // namespace

TEST_CASE("motivational: the paper's drive is the shared maths' defaults, bit for bit",
          "[cst][motivational][drive]") {
  const mv::DriveCore paper(30.0);
  for (double level = -3.0; level <= 70.0; level += 0.37) {
    const double d = level - 30.0;
    CHECK(same_bits(paper.value(level), d));
    CHECK(same_bits(mv::drive(level, 30.0), d));
    const mv::DriveState s = paper.evaluate(level);  // no distortion
    CHECK(same_bits(s.drive, d));
    CHECK_FALSE(s.urgent);
    CHECK(s.deficit == (d < 0.0 ? -d : 0.0));
  }
  // -0.0 stays -0.0 (D = 0 exactly, above the deficit branch).
  CHECK(same_bits(paper.evaluate(30.0).drive, 0.0));
}

TEST_CASE("motivational: priority, urgency threshold and distortion follow their formulas",
          "[cst][motivational][drive]") {
  mv::DriveParams p;
  p.priority = 0.8;
  p.urgency_threshold = 0.5;
  p.scale = 20.0;
  p.distortion_gain = 2.0;
  const mv::DriveCore core(30.0, p);
  // level 24: D = -6, deficit 6; no distortion: a = 0.3, not urgent, activation 0.8 * 0.15
  mv::DriveState s = core.evaluate(24.0);
  CHECK(s.drive == -6.0);
  CHECK_FALSE(s.urgent);
  CHECK(s.activation == Approx(0.12).margin(1e-15));
  // E = 0.5: f = 1 + 2 * 0.5 = 2, deficit 12, a = 0.6 >= 0.5: urgent, 0.8 (0.5 + 0.3)
  s = core.evaluate(24.0, 0.5);
  CHECK(s.drive == -12.0);
  CHECK(s.deficit == 12.0);
  CHECK(s.urgent);
  CHECK(s.activation == Approx(0.64).margin(1e-15));
  // An urgent drive outranks every non-urgent one of the same priority.
  CHECK(s.activation > core.evaluate(24.0 - 3.9).activation);
  // A deficit past the scale saturates a at 1: activation = priority.
  CHECK(core.evaluate(0.0, 0.5).activation == Approx(0.8));
  // A negative E (a bad mood with a negative gain's sign) attenuates, f never below 0.
  s = core.evaluate(24.0, -1.0);  // f = max(0, 1 - 2) = 0
  CHECK(s.deficit == 0.0);
  CHECK(s.activation == 0.0);
  // Above homeostasis the drive is not distorted and has no activation.
  s = core.evaluate(40.0, 1.0);
  CHECK(s.drive == 10.0);
  CHECK(s.activation == 0.0);
  // Without a threshold: activation = priority a, never urgent.
  mv::DriveParams q;
  q.priority = 2.0;
  q.scale = 10.0;
  s = mv::DriveCore(0.0, q).evaluate(-5.0);
  CHECK(s.activation == 1.0);
  CHECK_FALSE(s.urgent);
}

TEST_CASE("motivational: drive.motivational reads any need, writes drive, activation, urgency",
          "[cst][motivational][drive]") {
  Mind mind(1);
  mind.create_memory<double>("need", 8.0);
  mind.create_memory<double>("emotion", 0.0);
  mind.create_memory<double>("drive", 0.0);
  mind.create_memory<double>("deficit", 0.0);
  mind.create_memory<std::int64_t>("urgent", -1);
  Wiring w;
  w.in("level", "need").in("distortion", "emotion");
  w.out("drive", "drive").out("deficit", "deficit").out("urgent", "urgent");
  w.param("homeostasis", 10.0).param("priority", 1.0).param("urgency_threshold", 0.5);
  w.param("scale", 4.0).param("distortion_gain", 1.0);
  auto& c = mind.add_codelet("d", "drive.motivational", w);
  mind.step();  // D = -2, a = 0.5: urgent, activation 0.5 + 0.25
  CHECK(get(mind, "drive") == -2.0);
  CHECK(get_int(mind, "urgent") == 1);
  CHECK(mind.memory("drive").evaluation() == 0.75);
  CHECK(c.activation() == 0.75);
  mind.memory("need").set<double>(9.0);  // D = -1, a = 0.25, not urgent: 0.125
  mind.step();
  CHECK(get_int(mind, "urgent") == 0);
  CHECK(mind.memory("drive").evaluation() == 0.125);
  mind.memory("emotion").set<double>(1.0);  // fear doubles the deficit: -2, urgent again
  mind.step();
  CHECK(get(mind, "drive") == -2.0);
  CHECK(get(mind, "deficit") == 2.0);
  CHECK(get_int(mind, "urgent") == 1);
}

TEST_CASE("motivational: a mood (emotion.mood) is a distortion source for a drive",
          "[cst][motivational][emotion]") {
  Mind mind(1);
  mind.create_memory<double>("reward", -10.0);
  mind.create_memory<double>("mood", 0.0);
  mind.create_memory<double>("need", 6.0);
  mind.create_memory<double>("drive", 0.0);
  Wiring m;
  m.in("reward", "reward").out("mood", "mood");
  m.param("rate", 1.0).param("scale", 10.0);
  mind.add_codelet("mood", "emotion.mood", m);
  Wiring d;
  d.in("level", "need").in("distortion", "mood").out("drive", "drive");
  d.param("homeostasis", 10.0).param("scale", 8.0).param("distortion_gain", -1.0);
  mind.add_codelet("d", "drive.motivational", d);
  mind.begin_episode();
  mind.step();  // an episode's first cycle is not integrated: mood 0, D = -4
  CHECK(get(mind, "mood") == 0.0);
  CHECK(get(mind, "drive") == -4.0);
  mind.step();  // m = -10, mood tanh(-1); a bad mood with gain -1 amplifies the deficit
  const double mood = std::tanh(-1.0);
  CHECK(get(mind, "mood") == Approx(mood));
  CHECK(get(mind, "drive") == Approx(-4.0 * (1.0 - mood)));
  CHECK(mind.memory("drive").evaluation() == Approx(4.0 * (1.0 - mood) / 8.0));
}

TEST_CASE("motivational: drive.secondary combines drives' activations by weight",
          "[cst][motivational][drive]") {
  Mind mind(1);
  mind.create_memory<double>("a", -4.0);
  mind.create_memory<double>("b", -1.0);
  mind.create_memory<double>("s", 0.0);
  mind.create_memory<std::int64_t>("urgent", -1);
  Wiring w;
  w.in("primary", "a").in("primary2", "b").out("drive", "s").out("urgent", "urgent");
  w.param("weights", std::vector<double>{0.5, 1.0}).param("urgency_threshold", 0.6);
  mind.add_codelet("sec", "drive.secondary", w);
  mind.memory("a").set_evaluation(0.6);
  mind.memory("b").set_evaluation(0.2);
  mind.step();  // a = 0.5 * 0.6 + 0.2 = 0.5 < 0.6: 0.25
  CHECK(get(mind, "s") == -3.0);
  CHECK(mind.memory("s").evaluation() == Approx(0.25).margin(1e-15));
  CHECK(get_int(mind, "urgent") == 0);
  mind.memory("b").set_evaluation(0.9);
  mind.step();  // a = min(1, 1.2) = 1: urgent, 1
  CHECK(mind.memory("s").evaluation() == 1.0);
  CHECK(get_int(mind, "urgent") == 1);
}

TEST_CASE("motivational: the appraisal turns a drive's change and level into emotions",
          "[cst][motivational][emotion]") {
  Mind mind(1);
  mind.create_memory<double>("d", -10.0);
  for (const char* m : {"emotion", "fear", "distress", "joy", "u"})
    mind.create_memory<double>(m, -9.0);
  Wiring w;
  w.in("drive", "d").out("emotion", "emotion").out("fear", "fear").out("distress", "distress");
  w.out("joy", "joy").out("desirability", "u");
  w.param("kind", std::string("fear")).param("change_scale", 2.0).param("deficit_scale", 20.0);
  auto& c = mind.add_codelet("app", "emotion.appraisal", w);
  mind.begin_episode();
  CHECK(get(mind, "emotion") == 0.0);
  mind.step();  // first run: no change; likelihood 0.5
  CHECK(get(mind, "fear") == 0.0);
  CHECK(get(mind, "distress") == 0.5);
  CHECK(get(mind, "joy") == 0.0);
  mind.memory("d").set<double>(-11.0);  // change -1: desirability -0.5, fear 0.55 * 0.5
  mind.step();
  CHECK(get(mind, "u") == -0.5);
  CHECK(get(mind, "fear") == Approx(0.275).margin(1e-15));
  CHECK(get(mind, "emotion") == get(mind, "fear"));
  CHECK(c.activation() == get(mind, "fear"));
  mind.memory("d").set<double>(-5.0);  // change +6: desirability 1, joy 1, fear 0
  mind.step();
  CHECK(get(mind, "joy") == 1.0);
  CHECK(get(mind, "fear") == 0.0);
  CHECK(get(mind, "distress") == 0.25);
  mind.memory("d").set<double>(-45.0);  // a fall past both scales: fear 1
  mind.step();
  CHECK(get(mind, "fear") == 1.0);
  // A new episode: no change on its first run, so no fear from the last episode's level.
  mind.end_episode();
  mind.begin_episode();
  mind.memory("d").set<double>(-20.0);
  mind.step();
  CHECK(get(mind, "fear") == 0.0);
  CHECK(get(mind, "distress") == 1.0);

  SECTION("inertia") {
    Mind m2(1);
    m2.create_memory<double>("d", -10.0);
    m2.create_memory<double>("e", 0.0);
    Wiring v;
    v.in("drive", "d").out("emotion", "e");
    v.param("kind", std::string("distress")).param("deficit_scale", 10.0).param("rate", 0.25);
    m2.add_codelet("app", "emotion.appraisal", v);
    m2.begin_episode();
    m2.step();
    CHECK(get(m2, "e") == 0.25);
    m2.step();
    CHECK(get(m2, "e") == 0.4375);
  }
}

TEST_CASE("motivational: goal.select serves the most activated drive, with hysteresis",
          "[cst][motivational][goal]") {
  Mind mind(1);
  for (const char* m : {"a", "b", "c"}) mind.create_memory<double>(m, 0.0);
  mind.create_memory<std::int64_t>("goal", -5);
  mind.create_memory<double>("act", 0.0);
  mind.create_memory<mindgraph::Vector>("state");
  Wiring w;
  w.in("drive", "a").in("drive2", "b").in("drive4", "c");  // a gap: drive4 is index 3
  w.out("goal", "goal").out("activation", "act").out("goal_state", "state");
  w.param("hysteresis", 0.1).param("min_activation", 0.05);
  mind.add_codelet("goal", "goal.select", w);
  const auto set = [&](double a, double b, double c) {
    mind.memory("a").set_evaluation(a);
    mind.memory("b").set_evaluation(b);
    mind.memory("c").set_evaluation(c);
    mind.step();
    return get_int(mind, "goal");
  };
  mind.begin_episode();
  CHECK(get_int(mind, "goal") == -1);
  CHECK(set(0.3, 0.2, 0.1) == 0);
  CHECK(get(mind, "act") == 0.3);
  CHECK(set(0.3, 0.35, 0.1) == 0);  // within the hysteresis: the goal stays
  CHECK(set(0.3, 0.45, 0.1) == 1);  // past it: switches
  CHECK(set(0.2, 0.1, 0.8) == 3);   // an urgent drive (activation >= 1/2) wins; port index
  const mindgraph::Vector& v = mind.memory("state").get<mindgraph::Vector>();
  REQUIRE(v.size() == 3);
  CHECK(v[0] == 0.0);
  CHECK(v[2] == 1.0);
  CHECK(set(0.01, 0.02, 0.0) == -1);  // nothing worth serving
  CHECK(mind.memory("state").get<mindgraph::Vector>().sum() == 0.0);
  CHECK(set(0.5, 0.5, 0.5) == 0);  // ties: the first
}

TEST_CASE("motivational: bad priorities, thresholds, distortion types and goals are load errors",
          "[cst][motivational][loader]") {
  const std::string dir = loader_test::scratch_dir("cst_motivational");
  const std::string base = R"(name: mot
memories:
  need: {type: double, external: true}
  fear: {type: double, external: true}
  wrong: {type: int, external: true}
  drive: double
  goal: int
codelets:
  d:
    type: drive.motivational
    params: {homeostasis: 30.0, priority: 1.0, urgency_threshold: 0.5, scale: 30.0}
    inputs: {level: need, distortion: fear}
    outputs: {drive: drive}
  g:
    type: goal.select
    inputs: {drive: drive}
    outputs: {goal: goal}
)";
  const std::string good = loader_test::write_file(dir, "good.yaml", base);
  CHECK(mindgraph::validate_architecture(good).empty());
  const std::string cli = std::string(MINDGRAPH_BINARY_DIR) + "/bin/mindgraph";

  struct Case {
    const char* file;
    const char* from;
    const char* to;
    const char* needle;  // on the line of the error
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {"priority.yaml",
       "priority: 1.0",
       "priority: 0.0",
       "priority: 0.0",
       {"priority 0 is not above 0", "a priority > 0"}},
      {"threshold.yaml",
       "urgency_threshold: 0.5",
       "urgency_threshold: 1.5",
       "urgency_threshold",
       {"urgency_threshold", "1.5"}},
      {"scale.yaml", "scale: 30.0", "scale: 0.0", "scale: 0.0", {"scale 0 is not above 0"}},
      {"distortion.yaml",
       "distortion: fear",
       "distortion: wrong",
       "distortion: wrong",
       {"distortion", "wrong", "double"}},
      {"goal.yaml",
       "    inputs: {drive: drive}\n",
       "",
       "  g:",
       {"a goal codelet with no drives", "drive8"}},
  };
  for (const Case& k : cases) {
    const std::string text = loader_test::replace_first(base, k.from, k.to);
    REQUIRE(text != base);
    const std::string file = loader_test::write_file(dir, k.file, text);
    const auto problems = mindgraph::validate_architecture(file);
    const int line = loader_test::line_of(text, k.needle);
    INFO(k.file << "\n" << loader_test::all_text(problems));
    const auto* p = loader_test::find_problem(problems, file, line, k.words);
    REQUIRE(p != nullptr);
    CHECK(p->where.column > 0);
    const auto r = loader_test::run_command(cli + " validate " + loader_test::quote(file), dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err + r.out,
               Catch::Contains(std::string(k.file) + ":" + std::to_string(line) + ":"));
  }
}

TEST_CASE("motivational: architectures/cst/appraisal_emotion.yaml validates and records fear",
          "[cst][motivational][architecture]") {
  const std::string file =
      std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/cst/appraisal_emotion.yaml";
  const auto problems = mindgraph::validate_architecture(file);
  INFO(loader_test::all_text(problems));
  CHECK(problems.empty());
  const std::string dir = loader_test::scratch_dir("cst_appraisal_run");
  const std::string cli = std::string(MINDGRAPH_BINARY_DIR) + "/bin/mindgraph";
  const auto r = loader_test::run_command(cli + " run " + loader_test::quote(file) +
                                              " --episodes 20 --test-episodes 2 --out " +
                                              loader_test::quote(dir + "/run"),
                                          dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir + "/run/test_record.csv");
  std::string header;
  std::getline(in, header);
  CHECK_THAT(header, Catch::Contains("fear"));
  CHECK_THAT(header, Catch::Contains("urgent"));
}
