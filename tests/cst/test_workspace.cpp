// The global workspace (workspace.spotlight, CST's SpotlightBroadcastController) and the
// attention codelets that feed it (attention.bottom_up, attention.top_down, attention.combined):
// each policy picks as CST's does, by the candidates' evaluations, the random ones from the seeded
// stream (same seed, same picks); the winner's content and index are broadcast, only on a
// change with `broadcast: on_change`; salience follows its formula; an unknown policy and a
// workspace with no candidates are load errors with file:line:col (exit 2 from the CLI).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "../loader/loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/wiring.hpp"

namespace {

using mindgraph::Mind;
using mindgraph::Wiring;

/// A mind with candidate memories c0..c{n-1} bound to candidate, candidate2, ... (or to the
/// ports named in `ports`) of one workspace writing `content`, `winner`, `coalition`.
struct Workspace {
  Mind mind;
  explicit Workspace(const std::string& policy, int n, std::uint64_t seed = 1,
                     std::vector<std::string> ports = {},
                     const std::string& broadcast = "every_cycle")
      : mind(seed) {
    Wiring w;
    for (int i = 0; i < n; ++i) {
      const std::string memory = "c" + std::to_string(i);
      mind.create_memory<double>(memory, 10.0 * (i + 1));
      const std::string port = !ports.empty() ? ports[static_cast<std::size_t>(i)]
                               : i == 0       ? std::string("candidate")
                                              : "candidate" + std::to_string(i + 1);
      w.in(port, memory);
    }
    mind.create_memory<double>("content", 0.0);
    mind.create_memory<std::int64_t>("winner", -5);
    mind.create_memory<mindgraph::Vector>("coalition");
    w.out("content", "content").out("winner", "winner").out("coalition", "coalition");
    w.param("policy", policy).param("broadcast", broadcast);
    mind.add_codelet("workspace", "workspace.spotlight", w);
  }
  void activations(const std::vector<double>& a) {
    for (std::size_t i = 0; i < a.size(); ++i)
      mind.memory("c" + std::to_string(i)).set_evaluation(a[i]);
  }
  std::int64_t step() {
    mind.step();
    return winner();
  }
  std::int64_t winner() const { return mind.memory("winner").get<std::int64_t>(); }
  double content() const { return mind.memory("content").get<double>(); }
};

}  // namespace

TEST_CASE("workspace: max and min pick by activation, ties to the first, index in port order",
          "[cst][workspace]") {
  Workspace max("max", 3);
  max.activations({0.2, 0.7, 0.5});
  CHECK(max.step() == 1);
  CHECK(max.content() == 20.0);
  CHECK(max.mind.memory("content").evaluation() == 0.7);  // the broadcast carries it
  max.activations({0.9, 0.9, 0.1});
  CHECK(max.step() == 0);
  CHECK(max.content() == 10.0);
  Workspace min("min", 3);
  min.activations({0.2, 0.7, 0.2});
  CHECK(min.step() == 0);
  min.activations({0.3, 0.7, 0.2});
  CHECK(min.step() == 2);
  CHECK(min.content() == 30.0);
  // A gap in the ports: the winner is named by its port (candidate3 is 2), not its rank.
  Workspace gap("max", 2, 1, {"candidate", "candidate3"});
  gap.activations({0.1, 0.4});
  CHECK(gap.step() == 2);
  CHECK(gap.mind.memory("coalition").get<mindgraph::Vector>().size() == 2);
}

TEST_CASE("workspace: iterate goes round in port order, again from the first each episode",
          "[cst][workspace]") {
  Workspace it("iterate", 3);
  std::vector<std::int64_t> seen;
  for (int i = 0; i < 5; ++i) seen.push_back(it.step());
  CHECK(seen == std::vector<std::int64_t>{0, 1, 2, 0, 1});
  it.mind.begin_episode();
  CHECK(it.step() == 0);
}

TEST_CASE("workspace: all_max and all_min broadcast a coalition, its mean content",
          "[cst][workspace]") {
  Workspace all("all_max", 3);
  all.activations({0.95, 0.5, 0.92});
  CHECK(all.step() == 0);
  CHECK(all.content() == 20.0);  // (10 + 30) / 2
  const auto& coalition = all.mind.memory("coalition").get<mindgraph::Vector>();
  CHECK(coalition[0] == 1.0);
  CHECK(coalition[1] == 0.0);
  CHECK(coalition[2] == 1.0);
  all.activations({0.1, 0.5, 0.9});  // strictly above 0.9, as CST's
  CHECK(all.step() == -1);
  CHECK(all.content() == 20.0);  // an empty coalition leaves the content as it was
  Workspace low("all_min", 3);
  low.activations({0.95, 0.5, 0.2});
  CHECK(low.step() == 1);
  CHECK(low.content() == 25.0);
}

TEST_CASE("workspace: random policies draw one number each from the seeded stream",
          "[cst][workspace]") {
  SECTION("random_proportional follows the activations") {
    Workspace ws("random_proportional", 3, 7);
    ws.activations({0.1, 0.3, 0.0});
    int counts[3] = {0, 0, 0};
    constexpr int kSteps = 20000;
    for (int i = 0; i < kSteps; ++i) ++counts[ws.step()];
    CHECK(counts[2] == 0);
    CHECK(std::fabs(counts[0] / double(kSteps) - 0.25) < 0.02);
    CHECK(std::fabs(counts[1] / double(kSteps) - 0.75) < 0.02);
  }
  SECTION("random_flat is uniform, whatever the activations") {
    Workspace ws("random_flat", 4, 3);
    ws.activations({1.0, 0.0, 0.0, 0.0});
    int counts[4] = {0, 0, 0, 0};
    for (int i = 0; i < 20000; ++i) ++counts[ws.step()];
    for (const int c : counts) CHECK(std::fabs(c / 20000.0 - 0.25) < 0.02);
  }
  SECTION("same seed, same picks; one number per pick") {
    for (const char* policy : {"random_flat", "random_proportional"}) {
      INFO(policy);
      Workspace a(policy, 3, 11), b(policy, 3, 11);
      a.activations({0.2, 0.5, 0.3});
      b.activations({0.2, 0.5, 0.3});
      mindgraph::Rng reference(11);
      for (int i = 0; i < 100; ++i) {
        CHECK(a.step() == b.step());
        (void)reference.uniform();
      }
      CHECK(a.mind.rng().state() == reference.state());
    }
  }
}

TEST_CASE("workspace: broadcast on_change writes only when the winner or its content changed",
          "[cst][workspace]") {
  Workspace ws("max", 2, 1, {}, "on_change");
  ws.activations({0.3, 0.6});
  ws.step();
  const auto v0 = ws.mind.memory("content").version();
  const auto w0 = ws.mind.memory("winner").version();
  ws.step();  // nothing changed
  ws.step();
  CHECK(ws.mind.memory("content").version() == v0);
  CHECK(ws.mind.memory("winner").version() == w0);
  ws.mind.memory("c1").set<double>(21.0);  // the winner's content changed
  ws.step();
  CHECK(ws.mind.memory("content").version() == v0 + 1);
  CHECK(ws.content() == 21.0);
  ws.activations({0.8, 0.6});  // a new winner
  ws.step();
  CHECK(ws.winner() == 0);
  CHECK(ws.mind.memory("winner").version() == w0 + 2);
  // every_cycle writes each run
  Workspace every("max", 2);
  every.step();
  const auto e0 = every.mind.memory("content").version();
  every.step();
  CHECK(every.mind.memory("content").version() == e0 + 1);
}

TEST_CASE("attention: bottom-up salience from change and intensity, top-down from a drive",
          "[cst][attention]") {
  SECTION("bottom-up") {
    Mind mind(1);
    mind.create_memory<double>("x", 2.0);
    mind.create_memory<double>("candidate", 0.0);
    mind.create_memory<double>("s", 0.0);
    Wiring w;
    w.in("signal", "x").out("content", "candidate").out("salience", "s");
    w.param("change_weight", 1.0).param("intensity_weight", 0.5).param("scale", 4.0);
    auto& c = mind.add_codelet("bu", "attention.bottom_up", w);
    mind.step();  // no change yet: 0.5 * 2 / 4
    CHECK(mind.memory("s").get<double>() == 0.25);
    CHECK(mind.memory("candidate").evaluation() == 0.25);
    CHECK(mind.memory("candidate").get<double>() == 2.0);
    CHECK(c.activation() == 0.25);
    mind.memory("x").set<double>(3.0);  // change 1, intensity 1.5: (1 + 1.5) / 4
    mind.step();
    CHECK(mind.memory("s").get<double>() == 0.625);
    mind.memory("x").set<double>(-9.0);  // saturates
    mind.step();
    CHECK(mind.memory("s").get<double>() == 1.0);
  }
  SECTION("top-down") {
    Mind mind(1);
    mind.create_memory<double>("d", -6.0);
    mind.create_memory<double>("candidate", 0.0);
    Wiring w;
    w.in("signal", "d").in("drive", "d").out("content", "candidate");
    w.param("priority", 0.5).param("scale", 10.0).param("bias", 0.1);
    mind.add_codelet("td", "attention.top_down", w);
    mind.step();  // 0.5 * 6 / 10 + 0.1
    CHECK(mind.memory("candidate").evaluation() == Approx(0.4).margin(1e-15));
    mind.memory("d").set<double>(3.0);  // no deficit: the bias alone
    mind.step();
    CHECK(mind.memory("candidate").evaluation() == 0.1);
    CHECK(mind.memory("candidate").get<double>() == 3.0);
  }
}

TEST_CASE("attention: a combined map weighs the saliences of several maps (CST's CFM)",
          "[cst][attention]") {
  Mind mind(1);
  mind.create_memory<double>("bu", 7.0);
  mind.create_memory<double>("td", 7.0);
  mind.create_memory<double>("gain", 3.0);
  mind.create_memory<double>("candidate", 0.0);
  mind.memory("bu").set_evaluation(0.2);
  mind.memory("td").set_evaluation(0.8);
  Wiring w;
  // map and map3 bound, map2 left out: map3's weight follows it.
  w.in("map", "bu").in("map3", "td").out("content", "candidate");
  w.param("weight", 1.0).param("weight2", 100.0).param_from("weight3", "gain");
  auto& c = mind.add_codelet("cfm", "attention.combined", w);
  mind.step();  // (1 * 0.2 + 3 * 0.8) / 4
  CHECK(mind.memory("candidate").evaluation() == Approx(0.65).margin(1e-15));
  CHECK(mind.memory("candidate").get<double>() == 7.0);  // the first map's value
  CHECK(c.activation() == mind.memory("candidate").evaluation());
  mind.memory("gain").set<double>(0.0);  // the modulated weight turns td off
  mind.step();
  CHECK(mind.memory("candidate").evaluation() == Approx(0.2).margin(1e-15));
  mind.memory("bu").set_evaluation(1.5);  // clamped to 1
  mind.step();
  CHECK(mind.memory("candidate").evaluation() == 1.0);
}

TEST_CASE("workspace: an unknown policy and a workspace with no candidates are load errors",
          "[cst][workspace][loader]") {
  const std::string dir = loader_test::scratch_dir("cst_workspace");
  const std::string base = R"(name: ws
memories:
  a: {type: double, external: true}
  content: double
  winner: int
codelets:
  ws:
    type: workspace.spotlight
    params: {policy: max}
    inputs: {candidate: a}
    outputs: {content: content, winner: winner}
)";
  const std::string good = loader_test::write_file(dir, "good.yaml", base);
  CHECK(mindgraph::validate_architecture(good).empty());

  const std::string typo = loader_test::replace_first(base, "policy: max", "policy: all_maxx");
  const std::string bad_policy = loader_test::write_file(dir, "bad_policy.yaml", typo);
  const auto problems = mindgraph::validate_architecture(bad_policy);
  const int line = loader_test::line_of(typo, "all_maxx");
  const auto* p = loader_test::find_problem(problems, bad_policy, line, {"all_maxx", "all_max"});
  INFO(loader_test::all_text(problems));
  REQUIRE(p != nullptr);
  CHECK(p->where.column > 0);
  CHECK_THAT(p->str(), Catch::Contains("did you mean 'all_max'"));

  const std::string none = loader_test::replace_first(base, "    inputs: {candidate: a}\n", "");
  const std::string no_candidates = loader_test::write_file(dir, "no_candidates.yaml", none);
  const auto problems2 = mindgraph::validate_architecture(no_candidates);
  INFO(loader_test::all_text(problems2));
  const auto* q = loader_test::find_problem(problems2, no_candidates, -1,
                                            {"a workspace with no candidates", "candidate2"});
  REQUIRE(q != nullptr);
  CHECK(q->where.line > 0);
  CHECK(q->where.column > 0);

  // The CLI: exit 2 and file:line:col on stderr.
  const std::string cli = std::string(MINDGRAPH_BINARY_DIR) + "/bin/mindgraph";
  const auto r = loader_test::run_command(cli + " validate " + loader_test::quote(bad_policy), dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err + r.out, Catch::Contains("bad_policy.yaml:" + std::to_string(line) + ":"));
  const auto r2 =
      loader_test::run_command(cli + " validate " + loader_test::quote(no_candidates), dir);
  CHECK(r2.exit_code == 2);
  CHECK_THAT(r2.err + r2.out, Catch::Contains("a workspace with no candidates"));
}

TEST_CASE("workspace: in threaded cycles a random policy draws from its thread's own stream",
          "[cst][workspace][threaded]") {
  // The candidates' activations do not change, so the picks depend on the stream alone:
  // the workspace thread's stream is seeded from the Mind's, so the same seed replays them.
  std::vector<std::int64_t> first;
  for (int run = 0; run < 2; ++run) {
    Workspace ws("random_proportional", 3, 19);
    ws.activations({0.2, 0.5, 0.3});
    ws.mind.set_threaded_cycles(true);
    std::vector<std::int64_t> picks;
    for (int i = 0; i < 200; ++i) picks.push_back(ws.step());
    if (run == 0) {
      first = picks;
      CHECK(std::count(picks.begin(), picks.end(), 1) > 60);  // 0.5 of 200, loosely
    } else {
      CHECK(picks == first);
    }
  }
}
