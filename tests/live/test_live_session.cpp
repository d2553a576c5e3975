// The live session between a running experiment and the server: frames are published
// while the mind runs; pause holds the mind's thread between two cycles; step advances by
// exactly the cycles asked; step_episode runs to the episode's end; resume runs on; speed
// slows the cycles down; bad controls are refused with a message; and watching a run does
// not change it (same bits as without the page).
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "../agent/agent_helpers.hpp"
#include "live_session_helpers.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/live/session.hpp"

namespace ex = mindgraph::experiment;
namespace live = mindgraph::live;
using namespace std::chrono_literals;

TEST_CASE("a live session publishes frames of the running mind", "[live][threaded]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(200, 3));
  live::LiveSession session;
  session.attach(&exp);
  const live::Frame first = session.latest();
  CHECK(first.seq == 1);
  REQUIRE(first.world);  // the grid protocol's snapshot
  {
    nlohmann::json j;
    first.world.get()->to_json(j);
    CHECK(j["world"]["open"].size() == 4);
    CHECK(j["visits"].size() == 400);
  }
  { live_test::RunThread runner(exp, false); }
  session.attach(nullptr);
  const live::Frame last = session.latest();
  CHECK(last.done);
  CHECK(last.seq >= 2);
  CHECK(last.phase == ex::Phase::Done);
  CHECK(last.episodes_ended == 203);
  const nlohmann::json state = nlohmann::json::parse(session.state_json());
  CHECK(state["phase"] == "done");
  CHECK(state["memories"].contains("drive"));
  CHECK(state["memories"]["features"].is_array());
  CHECK(state["world"]["open"].size() == 4);
  CHECK(state["codelets"].size() == exp.mind().nodes().size());
  CHECK(state["last_episode"]["phase"] == "test");
  // A control after the run's end is refused.
  CHECK_THROWS_WITH(session.control({{"command", "pause"}}), Catch::Contains("the run has ended"));
}

TEST_CASE("a live session serves the last state after the run and its mind are gone",
          "[live][threaded]") {
  // --live-wait: the page asks for state, architecture and the stream after the run ended
  // and the experiment (its mind, memories and protocol) was destroyed. A frame owns what
  // it shows, so nothing reads freed memory (ASan checks this test).
  live::LiveSession session;
  {
    ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                       live_test::live_run(20, 3));
    session.attach(&exp);
    { live_test::RunThread runner(exp, false); }
    session.attach(nullptr);
  }
  const nlohmann::json state = nlohmann::json::parse(session.state_json());
  CHECK(state["done"] == true);
  CHECK(state["memories"].contains("drive"));
  CHECK(state["world"]["open"].size() == 4);
  CHECK(state["last_episode"]["phase"] == "test");
  CHECK(state["last_episode"].contains("mean_drive"));  // the protocol's measures, by name
  const nlohmann::json arch = nlohmann::json::parse(session.architecture_json());
  CHECK(arch["world"]["stations"].size() == 4);
  std::uint64_t seen = 0;
  std::string frame;
  REQUIRE(session.frame_since(seen, frame));
  CHECK(nlohmann::json::parse(frame)["done"] == true);
}

TEST_CASE("pause holds the mind, step advances by exactly one cycle, resume runs on",
          "[live][threaded]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(100000, 3));
  live::LiveSession session;
  session.attach(&exp);
  live_test::RunThread runner(exp, false);
  live_test::wait_for_frame(session, [](const live::Frame& f) { return f.cycle > 1000; });

  session.control({{"command", "pause"}});
  const live::Frame held =
      live_test::wait_for_frame(session, [](const live::Frame& f) { return f.paused; });
  std::this_thread::sleep_for(200ms);
  CHECK(session.latest().cycle == held.cycle);
  CHECK(exp.mind().context().cycle == held.cycle);  // the mind itself waits

  session.control({{"command", "step"}});
  live::Frame one =
      live_test::wait_for_frame(session, [&](const live::Frame& f) { return f.seq > held.seq; });
  CHECK(one.paused);
  CHECK(one.cycle == held.cycle + 1);
  std::this_thread::sleep_for(100ms);
  CHECK(session.latest().cycle == held.cycle + 1);

  // The steps end held: the frame to look at is the paused one. (The first cycle after a
  // hold publishes at once, unpaused: on a slow machine, such as under ASan, the test saw
  // that frame of the second cycle before the fifth had run.)
  session.control({{"command", "step"}, {"cycles", 5}});
  const live::Frame five = live_test::wait_for_frame(
      session, [&](const live::Frame& f) { return f.seq > one.seq && f.paused; });
  CHECK(five.cycle == held.cycle + 6);

  session.control({{"command", "step_episode"}});
  const live::Frame ended = live_test::wait_for_frame(
      session, [&](const live::Frame& f) { return f.seq > five.seq && f.paused; });
  CHECK(ended.episodes_ended == five.episodes_ended + 1);
  CHECK_FALSE(exp.protocol().in_episode());

  session.control({{"command", "resume"}});
  const live::Frame running = live_test::wait_for_frame(
      session, [&](const live::Frame& f) { return f.cycle > ended.cycle + 10000; });
  CHECK_FALSE(running.paused);
  exp.request_stop();
}

TEST_CASE("speed slows the mind down to the cycles per second asked", "[live][threaded]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(100000, 3));
  live::LiveSession session;
  session.set_speed(200);
  session.attach(&exp);
  const auto t0 = std::chrono::steady_clock::now();
  live_test::RunThread runner(exp, false);
  std::this_thread::sleep_for(500ms);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cycles = static_cast<double>(session.latest().cycle);
  CHECK(cycles < 200 * seconds + 60);  // paced (the first frame may lag a little)
  CHECK(cycles > 20);
  session.control({{"command", "speed"}, {"cycles_per_second", 0}});
  live_test::wait_for_frame(session, [](const live::Frame& f) { return f.cycle > 20000; });
  exp.request_stop();
}

TEST_CASE("bad controls are refused with what was expected", "[live]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(3, 3));
  live::LiveSession session;
  session.attach(&exp);
  CHECK_THROWS_WITH(session.control({{"command", "jump"}}),
                    "unknown command 'jump': expected pause, resume, step, step_episode or speed");
  CHECK_THROWS_WITH(session.control(nlohmann::json::array()), Catch::Contains("{\"command\""));
  CHECK_THROWS_WITH(session.control({{"command", "step"}, {"cycles", 0}}),
                    "step: \"cycles\" must be an integer >= 1");
  CHECK_THROWS_WITH(session.control({{"command", "speed"}, {"cycles_per_second", -1}}),
                    Catch::Contains("a number >= 0"));
  CHECK_THROWS_WITH(session.control({{"command", "speed"}}), Catch::Contains("cycles_per_second"));
  const auto reply = session.control({{"command", "pause"}});
  CHECK(reply["paused"] == true);
  session.resume();
  exp.run();
}

TEST_CASE("watching a run does not change it", "[live][threaded]") {
  ex::Experiment plain(mindgraph::testing::source_path("architectures/m2.yaml"),
                       live_test::live_run(60, 3));
  plain.run();
  ex::Experiment watched(mindgraph::testing::source_path("architectures/m2.yaml"),
                         live_test::live_run(60, 3));
  live::LiveSession session(live::SessionOptions{1000, 1, true});  // starts paused
  session.attach(&watched);
  {
    live_test::RunThread runner(watched, false);
    const live::Frame held =
        live_test::wait_for_frame(session, [](const live::Frame& f) { return f.paused; });
    CHECK(held.cycle == 1);  // held after its first cycle
    session.step(3);
    const live::Frame three = live_test::wait_for_frame(
        session, [&](const live::Frame& f) { return f.seq > held.seq && f.paused; });
    CHECK(three.cycle == 4);
    session.step_episode();
    live_test::wait_for_frame(session,
                              [&](const live::Frame& f) { return f.seq > three.seq && f.paused; });
    session.set_speed(5000);
    session.resume();
    std::this_thread::sleep_for(20ms);
    session.set_speed(0);
  }
  const auto& a = dynamic_cast<ex::GridProtocol&>(plain.protocol());
  const auto& b = dynamic_cast<ex::GridProtocol&>(watched.protocol());
  CHECK(a.bindings().weights->value == b.bindings().weights->value);
  REQUIRE(a.test_record().tests.size() == b.test_record().tests.size());
  for (std::size_t i = 0; i < a.test_record().tests.size(); ++i)
    CHECK(a.test_record().tests[i].steps == b.test_record().tests[i].steps);
}
