// Inspectors of the live page (issue 30, items 3 and 7): GET /api/memory gives a memory's
// whole value with its shape (a matrix as rows, a vector, a scalar) and its history over
// the last frames; GET /api/codelet gives parameters, counts, timing and activation;
// q_values, sized by its first write, has its real size in /api/architecture and in frames;
// unknown names and view mode are refused with a message; inspecting a run and breaking in
// it leaves its results bit for bit as without the page.
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "../agent/agent_helpers.hpp"
#include "live_session_helpers.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/live/server.hpp"
#include "mindgraph/live/session.hpp"

namespace ex = mindgraph::experiment;
namespace live = mindgraph::live;
using namespace std::chrono_literals;

namespace {

nlohmann::json memory_entry(const nlohmann::json& arch, const std::string& name) {
  for (const auto& m : arch["memories"])
    if (m["name"] == name) return m;
  return nullptr;
}
}  // namespace

TEST_CASE("memory and codelet inspectors show whole values, shapes, history and counts",
          "[live][threaded]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(1000));
  live::LiveSession session(live::SessionOptions{1000, 1, true});  // held after the first cycle
  session.attach(&exp);
  live_test::RunThread runner(exp);
  const live::Frame held =
      live_test::wait_for_frame(session, [](const live::Frame& f) { return f.paused; });

  // q_values is sized by its first write: the layout follows (it was size 0 before).
  const nlohmann::json arch = nlohmann::json::parse(session.architecture_json());
  CHECK(memory_entry(arch, "q_values")["value"]["size"] == 5);
  const nlohmann::json state = nlohmann::json::parse(session.state_json());
  CHECK(state["memories"]["q_values"].size() == 5);

  const nlohmann::json w = session.memory("weights");
  CHECK(w["kind"] == "matrix");
  CHECK(w["shape"] == nlohmann::json::array({5, 50}));
  REQUIRE(w["value"].size() == 5);
  CHECK(w["value"][0].size() == 50);
  CHECK(w["cycle"] == held.cycle);
  const nlohmann::json q = session.memory("q_values");
  CHECK(q["kind"] == "vector");
  CHECK(q["shape"] == nlohmann::json::array({5}));
  CHECK(q["value"].size() == 5);
  const nlohmann::json d = session.memory("drive");
  CHECK(d["kind"] == "scalar");
  CHECK(d["value"].is_number());
  CHECK(d["history"]["frames"] == live::kHistoryFrames);
  const auto before = d["history"]["values"].size();
  // Each frame from now on adds one to the history (stepping publishes a frame per step).
  for (int i = 0; i < 3; ++i) {
    const auto seq = session.latest().seq;
    session.step(1);
    live_test::wait_for_frame(session,
                              [&](const live::Frame& f) { return f.seq > seq && f.paused; });
  }
  const nlohmann::json d3 = session.memory("drive");
  CHECK(d3["history"]["values"].size() >= before + 3);
  CHECK(d3["history"]["cycles"].back() == held.cycle + 3);
  CHECK(d3["history"]["values"].back() == d3["value"]);
  // The grid's structs, field by field.
  const nlohmann::json p = session.memory("percept");
  CHECK(p["kind"] == "struct");
  CHECK(p["type"] == "station_percept");
  CHECK(p["value"]["inside"].is_number_integer());
  CHECK(p["value"]["sees"].size() == 4);
  const nlohmann::json world = session.memory("world");
  CHECK(world["value"]["levels"].size() == 1);
  CHECK(world["value"]["dead"] == false);
  CHECK(session.memory("position")["value"].contains("x"));

  const nlohmann::json c = session.codelet("learner");
  CHECK(c["type"] == "learning.linear_q");
  CHECK(c["params"]["alpha"] == 0.0001);
  CHECK(c["params"]["gamma"] == 0.9);
  CHECK(session.codelet("select")["runs"] == held.cycle + 3);
  CHECK(c["activation"] == 0.0);
  CHECK(c["threshold"] == 0.0);
  CHECK(c["timing"] == true);
  session.step(2);
  live_test::wait_for_frame(
      session, [&](const live::Frame& f) { return f.cycle == held.cycle + 5 && f.paused; });
  CHECK(session.codelet("learner")["proc_time_ns"].get<std::int64_t>() > 0);  // timed since

  CHECK_THROWS_WITH(session.memory("nope"),
                    Catch::StartsWith("no memory 'nope' in the mind (memories: world, battery"));
  CHECK_THROWS_WITH(session.codelet("nope"),
                    Catch::StartsWith("no codelet 'nope' in the mind (codelets: select"));
  CHECK_THROWS_WITH(session.memory(""), "GET /api/memory: expected ?name=MEMORY");
}

TEST_CASE("the inspector endpoints through the server, and refused without a mind",
          "[live][threaded]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(1000));
  live::LiveSession session(live::SessionOptions{1000, 1, true});
  session.attach(&exp);
  live_test::RunThread runner(exp);
  live_test::wait_for_frame(session, [](const live::Frame& f) { return f.paused; });
  const live::ServerOptions options{"127.0.0.1", 0, "tok", 30};
  const auto get = [&](const std::string& target) {
    return live::answer_raw_request(
               session, options,
               "GET " + target + " HTTP/1.1\r\nHost: h\r\nAuthorization: Bearer tok\r\n\r\n")
        .response;
  };
  CHECK_THAT(get("/api/memory?name=q_values"),
             Catch::StartsWith("HTTP/1.1 200 OK") && Catch::Contains("\"shape\":[5]"));
  CHECK_THAT(get("/api/memory?name=no%20such"),
             Catch::StartsWith("HTTP/1.1 400") && Catch::Contains("no memory 'no such'"));
  CHECK_THAT(get("/api/codelet?name=select"),
             Catch::Contains("\"type\":\"action.epsilon_greedy\""));
  CHECK_THAT(get("/api/breakpoints"), Catch::Contains("{\"breakpoints\":[]}"));
  CHECK_THAT(live::answer_raw_request(session, options,
                                      "GET /api/memory?name=drive HTTP/1.1\r\nHost: h\r\n\r\n")
                 .response,
             Catch::StartsWith("HTTP/1.1 401"));
  session.resume();
}

TEST_CASE("after the run the inspectors say there is no mind to ask", "[live][threaded]") {
  live::LiveSession session;
  {
    ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                       live_test::live_run(3));
    session.attach(&exp);
    exp.run();
    session.attach(nullptr);
  }
  CHECK_THROWS_WITH(session.memory("drive"), Catch::StartsWith("the run has ended"));
  CHECK_THROWS_WITH(session.edit({{"name", "drive"}, {"value", 1}}),
                    Catch::StartsWith("the run has ended"));
}

TEST_CASE("inspecting and breaking into a run does not change it", "[live][threaded]") {
  ex::Experiment plain(mindgraph::testing::source_path("architectures/m2.yaml"),
                       live_test::live_run(40));
  plain.run();
  ex::Experiment watched(mindgraph::testing::source_path("architectures/m2.yaml"),
                         live_test::live_run(40));
  live::SessionOptions o{1000, 1, false};
  o.breakpoints = {"death", "drive < -25"};
  live::LiveSession session(o);
  session.attach(&watched);
  {
    live_test::RunThread runner(watched);
    for (int i = 0; i < 6; ++i) {
      const live::Frame f = live_test::wait_for_frame(session, [&](const live::Frame& x) {
        return (x.paused && x.breakpoint_hits > i) || x.done || x.phase != ex::Phase::Train;
      });
      if (!f.paused) break;
      session.memory("weights");
      session.memory("q_values");
      session.codelet("learner");
      session.resume();
    }
    const nlohmann::json remove1 = {{"remove", 1}}, remove2 = {{"remove", 2}};
    session.breakpoints(&remove1);
    session.breakpoints(&remove2);
    session.resume();
    runner.thread.join();
  }
  const auto& a = dynamic_cast<ex::GridProtocol&>(plain.protocol());
  const auto& b = dynamic_cast<ex::GridProtocol&>(watched.protocol());
  CHECK(a.bindings().weights->value == b.bindings().weights->value);
  REQUIRE(a.test_record().tests.size() == b.test_record().tests.size());
  for (std::size_t i = 0; i < a.test_record().tests.size(); ++i)
    CHECK(a.test_record().tests[i].steps == b.test_record().tests[i].steps);
}
