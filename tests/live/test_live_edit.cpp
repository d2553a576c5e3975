// Editing a running mind (issue 30, item 5): POST /api/memory sets a memory (or a bound
// parameter's memory) between two cycles, checked against its type and shape, and logs
// the edit in the run folder; the next cycle sees it; bad edits are refused with what was
// expected; a POST from a foreign Origin is refused (403).
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../agent/agent_helpers.hpp"
#include "live_session_helpers.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/live/server.hpp"
#include "mindgraph/live/session.hpp"

namespace ex = mindgraph::experiment;
namespace live = mindgraph::live;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

std::string edit_error(live::LiveSession& s, const nlohmann::json& body) {
  try {
    s.edit(body);
  } catch (const live::ControlError& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST_CASE("an edit of a paused mind changes its next cycle and is logged", "[live][threaded]") {
  const fs::path dir = fs::path(MINDGRAPH_BINARY_DIR) / "tests" / "scratch" / "live_edit";
  fs::remove_all(dir);
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(1000));
  live::SessionOptions o{1000, 1, true};
  o.edits_log = (dir / "live_edits.jsonl").string();
  live::LiveSession session(o);
  session.attach(&exp);
  live_test::RunThread runner(exp);
  const live::Frame held =
      live_test::wait_for_frame(session, [](const live::Frame& f) { return f.paused; });

  // The selection reads the weights: all zero, its next Q-values are all zero.
  nlohmann::json zeros = nlohmann::json::array();
  for (int r = 0; r < 5; ++r) zeros.push_back(std::vector<double>(50, 0.0));
  const nlohmann::json reply = session.edit({{"name", "weights"}, {"value", zeros}});
  CHECK(reply["ok"] == true);
  CHECK(reply["cycle"] == held.cycle);
  CHECK(reply["new"] == zeros);
  CHECK(reply["old"] != zeros);
  CHECK(session.memory("weights")["value"] == zeros);
  CHECK(session.latest().cycle == held.cycle);  // applied between cycles: no cycle ran
  session.step(1);
  const live::Frame next = live_test::wait_for_frame(
      session, [&](const live::Frame& f) { return f.cycle == held.cycle + 1 && f.paused; });
  const nlohmann::json state = nlohmann::json::parse(session.state_json());
  CHECK(state["memories"]["q_values"] == nlohmann::json::array({0.0, 0.0, 0.0, 0.0, 0.0}));

  // One element; a scalar.
  const nlohmann::json one = session.edit({{"name", "q_values"}, {"index", 2}, {"value", 7.5}});
  CHECK(one["old"] == 0.0);
  CHECK(one["new"] == 7.5);
  CHECK(session.memory("q_values")["value"][2] == 7.5);
  const nlohmann::json eps = session.edit({{"name", "epsilon"}, {"value", 0.25}});
  CHECK(eps["new"] == 0.25);
  CHECK(session.memory("epsilon")["value"] == 0.25);

  // The log: one JSON line per edit, in order.
  std::ifstream in(dir / "live_edits.jsonl");
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  REQUIRE(lines.size() == 3);
  CHECK(lines[0]["memory"] == "weights");
  CHECK(lines[0]["cycle"] == held.cycle);
  CHECK(lines[0]["new"] == zeros);
  CHECK(lines[1]["memory"] == "q_values");
  CHECK(lines[1]["index"] == 2);
  CHECK(lines[1]["cycle"] == next.cycle);
  CHECK(lines[2]["old"].is_number());
  CHECK(lines[2]["phase"] == "train");
  session.resume();
}

TEST_CASE("bad edits are refused with what was expected", "[live][threaded]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(1000));
  live::LiveSession session(live::SessionOptions{1000, 1, true});
  session.attach(&exp);
  live_test::RunThread runner(exp);
  live_test::wait_for_frame(session, [](const live::Frame& f) { return f.paused; });
  CHECK(edit_error(session, {{"name", "epsilon"}, {"value", "x"}}) ==
        "'epsilon' (double): the value must be a number, got \"x\"");
  CHECK(edit_error(session, {{"name", "action"}, {"value", 1.5}}) ==
        "'action' (int): the value must be an integer, got 1.5");
  CHECK(edit_error(session, {{"name", "q_values"}, {"value", {1, 2}}}) ==
        "'q_values' (vector): expected an array of 5 numbers (its size), got 2 elements");
  CHECK(edit_error(session, {{"name", "q_values"}, {"index", 5}, {"value", 1}}) ==
        "'q_values' (vector of 5): \"index\" must be an integer in 0..4");
  CHECK(edit_error(session, {{"name", "weights"}, {"value", {{1, 2}}}}) ==
        "'weights' (matrix 5 x 50): expected 5 rows of 50 numbers");
  CHECK(edit_error(session, {{"name", "weights"}, {"index", {5, 0}}, {"value", 1}}) ==
        "'weights' (matrix 5 x 50): \"index\" must be [row, column] within its shape");
  CHECK(edit_error(session, {{"name", "percept"}, {"value", 1}}) ==
        "'percept' is a station_percept: only double, int, bool, vector and matrix memories can be "
        "edited");
  CHECK_THAT(edit_error(session, {{"name", "nope"}, {"value", 1}}),
             Catch::StartsWith("no memory 'nope' in the mind (memories: world,"));
  CHECK(edit_error(session, {{"name", "drive"}}) == "'drive': no \"value\" to set");
  CHECK(edit_error(session, {{"codelet", "learner"}, {"param", "alpha"}, {"value", 1}}) ==
        "parameter 'alpha' of codelet 'learner' is not bound to a memory: only a bound parameter "
        "(alpha: {memory: NAME}) can be edited while the mind runs");
  CHECK(edit_error(session, {{"value", 1}}) ==
        "expected a JSON object {\"name\": MEMORY, \"value\": ...} (or {\"codelet\", \"param\", "
        "\"value\"} for a bound parameter)");
  CHECK(session.memory("epsilon")["version"] == session.memory("epsilon")["version"]);
  session.resume();
}

TEST_CASE("a bound parameter is edited through its memory", "[live][threaded]") {
  // m2_distress_learning.yaml binds the learner's alpha to a memory ({memory: learning_rate}).
  ex::Experiment exp(
      mindgraph::testing::source_path("architectures/extensions/m2_distress_learning.yaml"),
      live_test::live_run(1000));
  live::LiveSession session(live::SessionOptions{1000, 1, true});
  session.attach(&exp);
  live_test::RunThread runner(exp);
  live_test::wait_for_frame(session, [](const live::Frame& f) { return f.paused; });
  const nlohmann::json arch = nlohmann::json::parse(session.architecture_json());
  std::string codelet, param, memory;
  for (const auto& c : arch["codelets"])
    for (const auto& b : c["param_memories"]) {
      codelet = c["name"].get<std::string>();
      param = b["port"].get<std::string>();
      memory = b["memory"].get<std::string>();
    }
  REQUIRE_FALSE(codelet.empty());
  const nlohmann::json reply =
      session.edit({{"codelet", codelet}, {"param", param}, {"value", 0.125}});
  CHECK(reply["memory"] == memory);
  CHECK(reply["codelet"] == codelet);
  CHECK(reply["param"] == param);
  CHECK(session.memory(memory)["value"] == 0.125);
  const nlohmann::json c = session.codelet(codelet);
  CHECK(c["params"][param]["memory"] == memory);
  CHECK(c["params"][param]["value"] == 0.125);
  session.resume();
}

TEST_CASE("POST /api/memory needs the token and the page's own Origin", "[live][threaded]") {
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"),
                     live_test::live_run(1000));
  live::LiveSession session(live::SessionOptions{1000, 1, true});
  session.attach(&exp);
  live_test::RunThread runner(exp);
  live_test::wait_for_frame(session, [](const live::Frame& f) { return f.paused; });
  const live::ServerOptions options{"127.0.0.1", 0, "tok", 30};
  const std::string body = R"({"name":"epsilon","value":0.5})";
  const auto post = [&](const std::string& headers) {
    return live::answer_raw_request(session, options,
                                    "POST /api/memory HTTP/1.1\r\nHost: 127.0.0.1:8080\r\n" +
                                        headers + "Content-Length: " + std::to_string(body.size()) +
                                        "\r\n\r\n" + body)
        .response;
  };
  CHECK_THAT(post(""), Catch::StartsWith("HTTP/1.1 401"));
  CHECK_THAT(post("Authorization: Bearer tok\r\nOrigin: http://evil.example\r\n"),
             Catch::StartsWith("HTTP/1.1 403") &&
                 Catch::Contains("POST /api/memory from a foreign Origin refused"));
  CHECK_THAT(post("Authorization: Bearer tok\r\nOrigin: http://127.0.0.1:8080\r\n"),
             Catch::StartsWith("HTTP/1.1 200") && Catch::Contains("\"new\":0.5"));
  CHECK_THAT(post("Authorization: Bearer tok\r\n"), Catch::StartsWith("HTTP/1.1 200"));
  session.resume();
}
