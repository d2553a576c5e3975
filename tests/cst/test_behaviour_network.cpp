// Behaviour selection (issue 29 item 2): behaviour.network, Maes' (1989) behaviour network,
// and behaviour.winner_take_all over proposals in a container. The spreading-activation
// step is checked by hand on small networks (input from the state and the goals, the
// protected goals, forward and backward spreading, inhibition of conflicters, the
// normalisation to pi, threshold reduction), the selection sequence of a 3-competence
// chain, ties, determinism and the episode reset; the winner-take-all picks the highest
// activation, ties to the first; every bad input is a load error with file:line:col and
// exit 2 from the CLI.
#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "../loader/loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/wiring.hpp"

namespace {

using mindgraph::Mind;
using mindgraph::Vector;
using mindgraph::Wiring;
using Strings = std::vector<std::string>;

/// A mind with double memories x0..x{n-1} bound to input, input2, ... of one behaviour
/// network writing action, chosen, activations and threshold.
struct Network {
  Mind mind;
  Network(int inputs, const Strings& propositions, const Strings& competences, const Strings& goals,
          const Strings& protected_goals = {}, double theta = 45.0)
      : mind(1) {
    Wiring w;
    for (int i = 0; i < inputs; ++i) {
      const std::string memory = "x" + std::to_string(i);
      mind.create_memory<double>(memory, 0.0);
      w.in(i == 0 ? std::string("input") : "input" + std::to_string(i + 1), memory);
    }
    mind.create_memory<std::int64_t>("action", -7);
    mind.create_memory<std::int64_t>("chosen", -7);
    mind.create_memory<Vector>("activations");
    mind.create_memory<double>("threshold", 0.0);
    w.out("action", "action")
        .out("chosen", "chosen")
        .out("activations", "activations")
        .out("threshold", "threshold");
    w.param("propositions", propositions)
        .param("competences", competences)
        .param("goals", goals)
        .param("protected", protected_goals)
        .param("theta", theta);
    mind.add_codelet("network", "behaviour.network", w);
  }
  void set(int i, double v) { mind.memory("x" + std::to_string(i)).set<double>(v); }
  std::int64_t step() {
    mind.step();
    return chosen();
  }
  std::int64_t chosen() const { return mind.memory("chosen").get<std::int64_t>(); }
  std::int64_t action() const { return mind.memory("action").get<std::int64_t>(); }
  double threshold() const { return mind.memory("threshold").get<double>(); }
  double activation(int k) const { return mind.memory("activations").get<Vector>()[k]; }
};

/// The chain A (p0 -> p1), B (p1 -> p2), C (p2 -> g), the goal g; x_i > 0.5 is p_i (x3: g).
Network chain() {
  return Network(
      4, {"p0: x0 > 0.5", "p1: x1 > 0.5", "p2: x2 > 0.5", "g: x3 > 0.5"},
      {"A: pre p0; add p1; action 1", "B: pre p1; add p2; action 2", "C: pre p2; add g; action 3"},
      {"g"});
}

}  // namespace

TEST_CASE("behaviour network: one step of spreading activation, checked by hand",
          "[cst][behaviour]") {
  Network n = chain();
  n.set(0, 1.0);  // p0 true, the rest false
  // Step 1 (all activations 0 before): A gets phi / (#M(p0) #c(A)) = 20 from the state, C
  // gets gamma / (#A(g) #a(C)) = 70 from the goal; scaled to the mean pi = 20 (sum 60):
  // A 20 * 60 / 90, C 70 * 60 / 90. A is executable but under theta 45: none is selected.
  CHECK(n.step() == -1);
  CHECK(n.action() == 0);  // idle_action
  CHECK(n.threshold() == 45.0);
  CHECK(n.activation(0) == Approx(40.0 / 3));
  CHECK(n.activation(1) == 0.0);
  CHECK(n.activation(2) == Approx(140.0 / 3));
  // Step 2: the threshold was lowered by 10 %; A (executable) spreads forwards to B
  // a(A) phi / gamma = (40/3) 20/70, C (not executable) backwards to B a(C) = 140/3;
  // A 100/3, B 1060/21, C 350/3 before the scaling to a sum of 60.
  CHECK(n.step() == -1);
  CHECK(n.threshold() == Approx(40.5));
  const double sum = 100.0 / 3 + 1060.0 / 21 + 350.0 / 3;
  CHECK(n.activation(0) == Approx(100.0 / 3 * 60 / sum));
  CHECK(n.activation(1) == Approx(1060.0 / 21 * 60 / sum));
  CHECK(n.activation(2) == Approx(350.0 / 3 * 60 / sum));
  CHECK(n.activation(0) + n.activation(1) + n.activation(2) == Approx(60.0));
}

TEST_CASE("behaviour network: a 3-competence chain is selected in order, A, B, C",
          "[cst][behaviour]") {
  Network n = chain();
  n.set(0, 1.0);
  std::vector<std::int64_t> sequence, actions;
  std::vector<double> thresholds;
  for (int t = 0; t < 200 && n.mind.memory("x3").get<double>() < 0.5; ++t) {
    const std::int64_t k = n.step();
    thresholds.push_back(n.threshold());
    if (k < 0) continue;
    sequence.push_back(k);
    actions.push_back(n.action());
    CHECK(n.activation(static_cast<int>(k)) == 0.0);  // the selected one starts again at 0
    n.set(static_cast<int>(k) + 1, 1.0);              // its add list comes true
  }
  CHECK(sequence == std::vector<std::int64_t>{0, 1, 2});
  CHECK(actions == std::vector<std::int64_t>{1, 2, 3});
  // The threshold is lowered by 10 % per step without a selection and reset after one.
  REQUIRE(thresholds.size() > 3);
  CHECK(thresholds[0] == 45.0);
  CHECK(thresholds[1] == Approx(45.0 * 0.9));
  CHECK(thresholds[2] == Approx(45.0 * 0.9 * 0.9));

  // Same inputs, same selections, bit for bit; an episode starts from zero activations.
  Network again = chain();
  again.set(0, 1.0);
  Network fresh = chain();
  fresh.set(0, 1.0);
  for (int t = 0; t < 5; ++t) again.step();
  again.mind.begin_episode();
  for (int t = 0; t < 5; ++t) {
    CHECK(again.step() == fresh.step());
    CHECK(again.threshold() == fresh.threshold());
    for (int k = 0; k < 3; ++k) CHECK(again.activation(k) == fresh.activation(k));
  }
}

TEST_CASE("behaviour network: protected goals take activation away, conflicters inhibit",
          "[cst][behaviour]") {
  SECTION("a protected goal") {
    // X and Y both achieve the goal q; X deletes r, a true protected goal. Step 1: each
    // gets phi / 2 = 10 (p) and gamma / 2 = 35 (q); X loses delta = 50 and stops at 0; the
    // sum 45 is scaled to 40 (pi 20 for two).
    Network n(2, {"p: x0 > 0.5", "q: x1 > 0.5", "r: x0 > 0.5"},
              {"X: pre p; add q; del r; action 1", "Y: pre p; add q; action 2"}, {"q"}, {"r"});
    n.set(0, 1.0);
    CHECK(n.step() == -1);
    CHECK(n.activation(0) == 0.0);
    CHECK(n.activation(1) == Approx(40.0));
    // Without the protection both are equal.
    Network open(2, {"p: x0 > 0.5", "q: x1 > 0.5", "r: x0 > 0.5"},
                 {"X: pre p; add q; del r; action 1", "Y: pre p; add q; action 2"}, {"q"});
    open.set(0, 1.0);
    open.step();
    CHECK(open.activation(0) == Approx(20.0));
    CHECK(open.activation(1) == Approx(20.0));
  }
  SECTION("a conflicter") {
    // X needs p (true); Y (no precondition: always executable) deletes p. Step 1: X 20 +
    // 35, Y 35, scaled by 40/90. Step 2: X 24.44 + 20 + 35, Y 15.56 + 35 minus X's
    // inhibition min(15.56, 24.44 delta / gamma) = 15.56, so Y 35; scaled to a sum of 40.
    Network n(2, {"p: x0 > 0.5", "q: x1 > 0.5"},
              {"X: pre p; add q; action 1", "Y: add q; del p; action 2"}, {"q"});
    n.set(0, 1.0);
    n.step();
    const double x1 = 55.0 * 40 / 90, y1 = 35.0 * 40 / 90;
    CHECK(n.activation(0) == Approx(x1));
    CHECK(n.activation(1) == Approx(y1));
    n.step();
    const double x2 = x1 + 55.0, y2 = y1 + 35.0 - y1;
    CHECK(n.activation(0) == Approx(x2 * 40 / (x2 + y2)));
    CHECK(n.activation(1) == Approx(y2 * 40 / (x2 + y2)));
  }
  SECTION("ties go to the first declared competence") {
    Network n(2, {"p: x0 > 0.5", "q: x1 > 0.5"},
              {"X: pre p; add q; action 3", "Y: pre p; add q; action 4"}, {"q"}, {}, 1.0);
    n.set(0, 1.0);
    CHECK(n.step() == 0);
    CHECK(n.action() == 3);
  }
  SECTION("a goal's strength fed by a memory (a drive's deficit)") {
    // `q: -x1 / 10`: strength max(0, -x1) / 10. x1 = 0: no goal input at all, the state's
    // alone (X 20, scaled to the sum 40); x1 = -5: X gets 70 * 0.5 on top of it.
    Network n(2, {"p: x0 > 0.5", "q: x1 > 0.5", "s: x1 > 100"},
              {"X: pre p; add q; action 1", "Y: pre s; add s; action 2"}, {"q: -x1 / 10"});
    n.set(0, 1.0);
    n.step();
    CHECK(n.activation(0) == Approx(40.0));
    CHECK(n.activation(1) == 0.0);
    Network m(2, {"p: x0 > 0.5", "q: x1 > 0.5", "s: x0 > 0.5"},
              {"X: pre p; add q; action 1", "Y: pre s; add s; action 2"}, {"q: -x1 / 10"});
    m.set(0, 1.0);
    m.set(1, -5.0);
    m.step();  // X 20 + 35, Y 20 (s is true, in its precondition): scaled to a sum of 40
    CHECK(m.activation(0) == Approx(55.0 * 40 / 75));
    CHECK(m.activation(1) == Approx(20.0 * 40 / 75));
  }
}

TEST_CASE("behaviour winner-take-all: the highest activation wins, ties to the first",
          "[cst][behaviour]") {
  Mind mind(1);
  mind.create_container("proposals", mindgraph::TypeRegistry::current().get<std::int64_t>());
  mind.create_memory<double>("urge", 0.7);
  mind.create_memory<std::int64_t>("action", -7);
  mind.create_memory<std::int64_t>("winner", -7);
  mind.create_memory<double>("activation", 0.0);
  const std::vector<std::pair<std::int64_t, double>> behaviours{{4, 0.3}, {2, 0.7}, {3, 0.7}};
  for (std::size_t i = 0; i < behaviours.size(); ++i) {
    Wiring w;
    w.out("proposal", "proposals").param("action", behaviours[i].first);
    if (i == 2)
      w.param_from("activation", "urge");
    else
      w.param("activation", behaviours[i].second);
    mind.add_codelet("b" + std::to_string(i), "behaviour.proposal", w);
  }
  Wiring w;
  w.in("proposals", "proposals")
      .out("action", "action")
      .out("winner", "winner")
      .out("activation", "activation");
  mind.add_codelet("wta", "behaviour.winner_take_all", w);
  mind.step();
  CHECK(mind.memory("winner").get<std::int64_t>() == 1);  // 0.7 twice: the first
  CHECK(mind.memory("action").get<std::int64_t>() == 2);
  CHECK(mind.memory("activation").get<double>() == 0.7);
  mind.memory("urge").set<double>(0.9);  // the third behaviour's activation, from a memory
  mind.step();
  CHECK(mind.memory("winner").get<std::int64_t>() == 2);
  CHECK(mind.memory("action").get<std::int64_t>() == 3);

  // A threshold: nothing competes under it, the idle action is written.
  Mind lone(1);
  lone.create_container("proposals", mindgraph::TypeRegistry::current().get<std::int64_t>());
  lone.create_memory<std::int64_t>("action", -7);
  lone.create_memory<std::int64_t>("winner", -7);
  Wiring p;
  p.out("proposal", "proposals").param("action", std::int64_t{4}).param("activation", 0.5);
  lone.add_codelet("b", "behaviour.proposal", p);
  Wiring t;
  t.in("proposals", "proposals")
      .out("action", "action")
      .out("winner", "winner")
      .param("threshold", 0.6)
      .param("idle_action", std::int64_t{0});
  lone.add_codelet("wta", "behaviour.winner_take_all", t);
  lone.step();
  CHECK(lone.memory("winner").get<std::int64_t>() == -1);
  CHECK(lone.memory("action").get<std::int64_t>() == 0);
}

TEST_CASE(
    "behaviour network: bad competences, propositions, goals and parameters are load "
    "errors with file:line:col, exit 2",
    "[cst][behaviour][loader]") {
  const std::string dir = loader_test::scratch_dir("cst_behaviour");
  const std::string base = R"(name: bn
memories:
  drive: {type: double, external: true}
  other: {type: double, external: true}
  action: int
codelets:
  net:
    type: behaviour.network
    inputs: {input: drive}
    outputs: {action: action}
    params:
      propositions: ["low: drive < 0", "ok: drive >= 0"]
      competences: ["eat: pre low; add ok; action 1", "rest: pre ok; add ok; action 0"]
      goals: ["ok: -drive / 30"]
      theta: 45
)";
  CHECK(mindgraph::validate_architecture(loader_test::write_file(dir, "good.yaml", base)).empty());
  const std::string cli = std::string(MINDGRAPH_BINARY_DIR) + "/bin/mindgraph";

  struct Case {
    const char* file;
    const char* what;
    const char* with;
    const char* at;  // the line the error names holds this
    Strings words;
  };
  const std::vector<Case> cases{
      {"unknown_proposition.yaml",
       "pre low; add ok",
       "pre lo; add ok",
       "competences:",
       {"parameter 'competences'", "item 1", "unknown proposition 'lo'", "did you mean 'low'",
        "low, ok"}},
      {"unknown_memory.yaml",
       "low: drive < 0",
       "low: drvie < 0",
       "propositions:",
       {"parameter 'propositions'", "unknown memory 'drvie'", "did you mean 'drive'", "(drive)"}},
      {"unbound_memory.yaml",
       "low: drive < 0",
       "low: other < 0",
       "propositions:",
       {"memory 'other' is not bound to an input", "input .. input8"}},
      {"unknown_goal.yaml",
       "goals: [\"ok: -drive / 30\"]",
       "goals: [\"fed\"]",
       "goals:",
       {"parameter 'goals'", "unknown proposition 'fed'"}},
      {"goal_memory.yaml",
       "goals: [\"ok: -drive / 30\"]",
       "goals: [\"ok: -thirst\"]",
       "goals:",
       {"parameter 'goals'", "unknown memory 'thirst'"}},
      {"duplicate.yaml",
       "\"rest: pre ok",
       "\"eat: pre ok",
       "competences:",
       {"item 2", "a second competence named 'eat'"}},
      {"empty.yaml",
       "competences: [\"eat: pre low; add ok; action 1\", \"rest: pre ok; add ok; action 0\"]",
       "competences: []",
       "competences:",
       {"parameter 'competences'", "an empty competence list"}},
      {"no_action.yaml",
       "add ok; action 0\"]",
       "add ok\"]",
       "competences:",
       {"item 2", "no action"}},
      {"bad_comparison.yaml",
       "low: drive < 0",
       "low: drive ~ 0",
       "propositions:",
       {"no comparison", "OP one of < <= > >= == !="}},
      {"theta.yaml", "theta: 45", "theta: 0", "theta:", {"theta", "0"}},
      {"reduction.yaml",
       "theta: 45",
       "theta_reduction: 1.5",
       "theta_reduction:",
       {"theta_reduction", "1.5"}},
  };
  for (const auto& k : cases) {
    INFO(k.file);
    const std::string text = loader_test::replace_first(base, k.what, k.with);
    const std::string file = loader_test::write_file(dir, k.file, text);
    const auto problems = mindgraph::validate_architecture(file);
    INFO(loader_test::all_text(problems));
    const int line = loader_test::line_of(text, k.at);
    const auto* p = loader_test::find_problem(problems, file, line, k.words);
    REQUIRE(p != nullptr);
    CHECK(p->where.column > 0);
    const auto r = loader_test::run_command(cli + " validate " + loader_test::quote(file), dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err + r.out,
               Catch::Contains(std::string(k.file) + ":" + std::to_string(line) + ":"));
  }

  // The winner-take-all reads a container: a plain memory is refused at the codelet.
  const std::string wta = R"(name: wta
memories:
  proposals: {type: int, external: true}
  action: int
codelets:
  wta:
    type: behaviour.winner_take_all
    inputs: {proposals: proposals}
    outputs: {action: action}
)";
  const std::string file = loader_test::write_file(dir, "wta_plain.yaml", wta);
  const auto problems = mindgraph::validate_architecture(file);
  INFO(loader_test::all_text(problems));
  const auto* p =
      loader_test::find_problem(problems, file, -1, {"is not a container", "container: POLICY"});
  REQUIRE(p != nullptr);
  CHECK(p->where.line > 0);
  const auto r = loader_test::run_command(cli + " validate " + loader_test::quote(file), dir);
  CHECK(r.exit_code == 2);
  const std::string good =
      loader_test::replace_first(wta, "{type: int, external: true}",
                                 "{type: int, container: max}") +
      "  eat:\n    type: behaviour.proposal\n    params: {action: 1, activation: 0.5}\n"
      "    outputs: {proposal: proposals}\n";
  CHECK(mindgraph::validate_architecture(loader_test::write_file(dir, "wta.yaml", good)).empty());
}
