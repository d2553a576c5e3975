// Breakpoints of the live page (issue 30, item 4): the text of --live-break and POST
// /api/breakpoints parses to a condition or fails naming what was expected; a breakpoint on
// death pauses the mind at the dying step; a memory compared with a number fires when the
// comparison becomes true; breakpoints are listed and removed; names the mind lacks are
// refused; --live-break's errors are exit 2 naming the flag.
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "../agent/agent_helpers.hpp"
#include "../robustness/robustness_helpers.hpp"
#include "live_session_helpers.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/live/breakpoint.hpp"
#include "mindgraph/live/session.hpp"

namespace ex = mindgraph::experiment;
namespace live = mindgraph::live;
using namespace std::chrono_literals;

TEST_CASE("breakpoint texts parse to their conditions", "[live]") {
  using B = live::Breakpoint;
  CHECK(live::parse_breakpoint("death").kind == B::Kind::Death);
  CHECK(live::parse_breakpoint("  episode_end ").kind == B::Kind::EpisodeEnd);
  const B any = live::parse_breakpoint("station");
  CHECK(any.kind == B::Kind::Station);
  CHECK(any.station.empty());
  CHECK(live::parse_breakpoint("station A").station == "A");
  const B d = live::parse_breakpoint("drive<-5");
  CHECK(d.kind == B::Kind::Compare);
  CHECK(d.memory == "drive");
  CHECK(d.op == B::Op::Lt);
  CHECK(d.value == -5);
  CHECK(d.index == -1);
  CHECK(d.text == "drive < -5");
  const B q = live::parse_breakpoint("q_values[3] >= 1.5e-2");
  CHECK(q.index == 3);
  CHECK(q.op == B::Op::Ge);
  CHECK(q.value == Approx(0.015));
  CHECK(live::parse_breakpoint("action != 2").op == B::Op::Ne);
  CHECK(live::parse_breakpoint("epsilon == 0").op == B::Op::Eq);
  CHECK(live::parse_breakpoint("x <= 1").op == B::Op::Le);
  CHECK(live::parse_breakpoint("x > 1").op == B::Op::Gt);
}

TEST_CASE("a breakpoint that does not parse says what was expected", "[live]") {
  const std::string expected = "expected death, episode_end, station [NAME], or MEMORY OP NUMBER";
  CHECK_THROWS_WITH(live::parse_breakpoint(""),
                    Catch::StartsWith("breakpoint '': empty") && Catch::Contains(expected));
  CHECK_THROWS_WITH(live::parse_breakpoint("drive <"),
                    Catch::StartsWith("breakpoint 'drive <': no number after the comparison"));
  CHECK_THROWS_WITH(live::parse_breakpoint("drive ~ 3"),
                    Catch::StartsWith("breakpoint 'drive ~ 3': '~ 3' is not a comparison"));
  CHECK_THROWS_WITH(live::parse_breakpoint("drive < five"),
                    Catch::StartsWith("breakpoint 'drive < five': 'five' is not a finite number"));
  CHECK_THROWS_WITH(live::parse_breakpoint("q[x] > 1"),
                    Catch::Contains("the element index 'x' is not an integer >= 0"));
  CHECK_THROWS_WITH(live::parse_breakpoint("q[1 > 1"), Catch::Contains("'[' without ']'"));
  CHECK_THROWS_WITH(live::parse_breakpoint("< 3"), Catch::Contains("no memory name at its start"));
  CHECK_THROWS_WITH(live::parse_breakpoint("station A!"),
                    Catch::Contains("'A!' is not a station name"));
  CHECK_THROWS_AS(live::parse_breakpoint("drive"), live::BreakpointError);
}

TEST_CASE("a breakpoint on death pauses the mind at the dying step", "[live][threaded]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(1000));
  live::SessionOptions o;
  o.breakpoints = {"death"};
  live::LiveSession session(o);
  session.attach(&exp);
  live_test::RunThread runner(exp);
  const live::Frame f =
      live_test::wait_for_frame(session, [](const live::Frame& x) { return x.paused; });
  REQUIRE(f.breakpoint == 1);
  CHECK(f.breakpoint_cycle == f.cycle);
  CHECK(f.episodes_ended == 1);
  CHECK(f.last_episode.died);
  CHECK(f.step == f.last_episode.steps);  // held at the dying step, before the next episode
  CHECK(exp.mind().context().cycle == f.cycle);
  std::this_thread::sleep_for(100ms);
  CHECK(exp.mind().context().cycle == f.cycle);  // the mind waits
  const nlohmann::json state = nlohmann::json::parse(session.state_json());
  CHECK(state["world"]["dead"] == true);
  CHECK(state["breakpoint"]["expr"] == "death");
  CHECK(state["breakpoint"]["id"] == 1);
  // Resume: the next death pauses again, one episode later at least.
  session.resume();
  const live::Frame g = live_test::wait_for_frame(
      session, [&](const live::Frame& x) { return x.paused && x.breakpoint_hits == 2; });
  CHECK(g.episodes_ended >= 2);
  CHECK(g.last_episode.died);
  // Removed: the mind runs on through deaths.
  const auto removed = session.breakpoints(nullptr);
  REQUIRE(removed["breakpoints"].size() == 1);
  CHECK(removed["breakpoints"][0]["hits"] == 2);
  const nlohmann::json body = {{"remove", 1}};
  CHECK(session.breakpoints(&body)["breakpoints"].empty());
  session.resume();
  live_test::wait_for_frame(
      session, [&](const live::Frame& x) { return x.episodes_ended > g.episodes_ended + 3; });
}

TEST_CASE("a breakpoint on a memory fires when its comparison becomes true", "[live][threaded]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(1000));
  live::LiveSession session;
  session.attach(&exp);
  const nlohmann::json add = {{"add", "drive < -20"}};
  const nlohmann::json reply = session.breakpoints(&add);
  CHECK(reply["id"] == 1);
  CHECK(reply["breakpoints"][0]["expr"] == "drive < -20");
  live_test::RunThread runner(exp);
  const live::Frame f =
      live_test::wait_for_frame(session, [](const live::Frame& x) { return x.paused; });
  CHECK(f.breakpoint == 1);
  const nlohmann::json state = nlohmann::json::parse(session.state_json());
  CHECK(state["memories"]["drive"].get<double>() < -20);
  // The drive stays below -20 for a while: Resume does not stop at once (edge, not level).
  session.step(1);
  const live::Frame g = live_test::wait_for_frame(
      session, [&](const live::Frame& x) { return x.cycle == f.cycle + 1 && x.paused; });
  CHECK(g.breakpoint_hits == f.breakpoint_hits);
}

TEST_CASE("breakpoints naming what the mind lacks are refused", "[live]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(2));
  live::LiveSession session;
  session.attach(&exp);
  const auto refused = [&](const std::string& text) {
    const nlohmann::json body = {{"add", text}};
    try {
      session.breakpoints(&body);
    } catch (const live::ControlError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(
      refused("drvie < 3"),
      Catch::StartsWith("breakpoint 'drvie < 3': no memory 'drvie' in the mind (memories: world,"));
  CHECK(refused("weights > 1") ==
        "breakpoint 'weights > 1': 'weights' is a matrix: expected a double, int or bool memory, "
        "or a vector's element");
  CHECK_THAT(refused("q_values > 1"),
             Catch::Contains("'q_values' is a vector: name an element, q_values[K]"));
  CHECK_THAT(refused("drive[0] > 1"), Catch::Contains("'drive' is not a vector: no [K]"));
  CHECK(refused("station Z") == "breakpoint 'station Z': no station 'Z' (stations: A, B, C, D)");
  CHECK_THAT(refused("drive"), Catch::Contains("no comparison after 'drive'"));
  const nlohmann::json bad = {{"remove", 9}};
  CHECK_THROWS_WITH(session.breakpoints(&bad), "no breakpoint 9 (breakpoints: none)");
  const nlohmann::json neither = {{"put", 1}};
  CHECK_THROWS_WITH(session.breakpoints(&neither), "expected {\"add\": EXPR} or {\"remove\": ID}");
  CHECK(refused("station A") == "accepted");
  const nlohmann::json remove = {{"remove", 1}};
  CHECK(session.breakpoints(&remove)["breakpoints"].empty());
  exp.run();
}

TEST_CASE("a bad --live-break is exit 2 naming the flag", "[live][robustness]") {
  namespace rb = mindgraph::robustness;
  const auto dir = rb::scratch_dir("live_break");
  const std::string arch = rb::source_path("architectures/m2.yaml").string();
  {
    const auto log = dir / "syntax.log";
    const int code =
        rb::wait_for(rb::spawn({"run", arch, "--episodes", "2", "--quiet", "--out",
                                (dir / "a").string(), "--live", "0", "--live-break", "drive <"},
                               log));
    CHECK(code == 2);
    CHECK_THAT(rb::read_text(log), Catch::Contains("--live-break") &&
                                       Catch::Contains("no number after the comparison"));
  }
  {
    const auto log = dir / "name.log";
    const int code =
        rb::wait_for(rb::spawn({"run", arch, "--episodes", "2", "--quiet", "--out",
                                (dir / "b").string(), "--live", "0", "--live-break", "drvie < 3"},
                               log));
    CHECK(code == 2);
    CHECK_THAT(rb::read_text(log),
               Catch::Contains("--live-break") && Catch::Contains("no memory 'drvie' in the mind"));
  }
  {
    const auto log = dir / "nolive.log";
    const int code = rb::wait_for(rb::spawn({"run", arch, "--episodes", "2", "--quiet", "--out",
                                             (dir / "c").string(), "--live-break", "death"},
                                            log));
    CHECK(code == 2);
    CHECK_THAT(rb::read_text(log), Catch::Contains("--live-break needs the live page"));
  }
}
