// Every input in tests/fuzz/regression/ (inputs that once crashed, hung or tripped a
// sanitizer in a fuzzer, fixed since) replayed through the fuzzed entry points: the
// architecture loader (with a short run of what loads), the weight-file parser and, for
// regression/checkpoint/, the checkpoint reader; for multi_agent/ and live_request/, the
// multi-agent loader and the live server's request handling, with those targets' seeds
// (the answers to the request seeds checked against what the server says).
#include <catch2/catch.hpp>

#include "../fuzz/fuzz_entry.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "robustness_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::robustness;
namespace live = mindgraph::live;

TEST_CASE("fuzz regression inputs are handled cleanly by both entry points", "[robustness][fuzz]") {
  const auto scratch = scratch_dir("fuzz_regressions");
  const auto archs = fuzz::scratch_architectures(MINDGRAPH_SOURCE_DIR, scratch / "arch");
  std::vector<fs::path> inputs;
  for (const char* sub : {"architecture", "weights"}) {
    const auto dir = source_path("tests/fuzz/regression") / sub;
    if (!fs::exists(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file() && entry.path().filename() != "README.md")
        inputs.push_back(entry.path());
  }
  std::sort(inputs.begin(), inputs.end());
  CHECK(inputs.size() > 0);
  for (const auto& input : inputs) {
    INFO(input.string());
    const std::string bytes = read_text(input);
    REQUIRE_NOTHROW(fuzz::architecture_one(bytes, archs));
    REQUIRE_NOTHROW(fuzz::weights_one(bytes, scratch / "weights.csv"));
  }
}

TEST_CASE("fuzz regression checkpoints are handled cleanly by the checkpoint reader",
          "[robustness][fuzz]") {
  const auto scratch = scratch_dir("fuzz_regressions_checkpoint");
  const Architecture arch = load_architecture(source_path("architectures/m1.yaml").string());
  std::size_t inputs = 0;
  for (const auto& entry :
       fs::directory_iterator(source_path("tests/fuzz/regression/checkpoint"))) {
    INFO(entry.path().string());
    REQUIRE_NOTHROW(fuzz::checkpoint_one(read_text(entry.path()), scratch / "input.ckpt", arch));
    ++inputs;
  }
  CHECK(inputs > 0);
}

namespace {
/// The files of `dir` (none when it does not exist), sorted, README.md aside.
std::vector<fs::path> inputs_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename() != "README.md")
      out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST_CASE("the multi-agent fuzzer's seeds and regression inputs are handled cleanly",
          "[robustness][fuzz]") {
  const auto scratch = scratch_dir("fuzz_regressions_multi_agent");
  const auto archs = fuzz::scratch_multi_agent(MINDGRAPH_SOURCE_DIR, scratch / "arch");
  std::vector<fs::path> inputs = inputs_in(source_path("architectures/multi_agent"));
  const auto regression = inputs_in(source_path("tests/fuzz/regression/multi_agent"));
  inputs.insert(inputs.end(), regression.begin(), regression.end());
  CHECK(inputs.size() >= 7);
  for (const auto& input : inputs) {
    INFO(input.string());
    REQUIRE_NOTHROW(fuzz::multi_agent_one(read_text(input), archs));
  }
  // The fuzzed file sits beside the agent files: a seed's `extends:` reaches them, so that
  // its experiment builds (validate finds nothing) and runs.
  const std::string seed = read_text(source_path("architectures/multi_agent/two_m1_social.yaml"));
  REQUIRE_NOTHROW(fuzz::multi_agent_one(seed, archs));
  CHECK(validate_architecture((archs / "multi_agent" / "fuzz_input.yaml").string()).empty());
  // An agent that extends the fuzzed file itself: an extends cycle, reported by validate
  // and refused by the build, both naming it.
  const std::string cycle =
      "agents:\n  - {name: a, extends: fuzz_input.yaml}\n  - {name: b, extends: "
      "m1_social.yaml}\nrun: {protocol: multi_agent}\n";
  REQUIRE_NOTHROW(fuzz::multi_agent_one(cycle, archs));
  const auto problems = validate_architecture((archs / "multi_agent" / "fuzz_input.yaml").string());
  REQUIRE_FALSE(problems.empty());
  CHECK_THAT(problems.front().str(), Catch::Contains("extends cycle through agents"));
}

namespace {
/// The status line of the answer to the seed `name` of tests/fuzz/seeds/live_request/.
std::string seed_answer(fuzz::LiveFixture& fixture, live::Source& source, const std::string& name) {
  const auto out = live::answer_raw_request(
      source, fixture.options, read_text(source_path("tests/fuzz/seeds/live_request") / name));
  REQUIRE(out.kind == live::RawRequestOutcome::Kind::answered);
  return out.response;
}
std::string status_line(const std::string& response) {
  return response.substr(0, response.find("\r\n"));
}
}  // namespace

TEST_CASE("the live request fuzzer's seeds and regression inputs are handled cleanly",
          "[robustness][fuzz][live]") {
  fuzz::LiveFixture fixture(MINDGRAPH_SOURCE_DIR, scratch_dir("fuzz_live_request") / "fixture");
  std::vector<fs::path> inputs = inputs_in(source_path("tests/fuzz/seeds/live_request"));
  const auto regression = inputs_in(source_path("tests/fuzz/regression/live_request"));
  inputs.insert(inputs.end(), regression.begin(), regression.end());
  CHECK(inputs.size() >= 20);
  for (const auto& input : inputs) {
    INFO(input.string());
    REQUIRE_NOTHROW(fuzz::live_request_one(read_text(input), fixture));
  }
  // What the seeds are answered: the server's statuses and messages.
  live::Source& running = fixture.running;
  live::Source& folder = *fixture.folder;
  CHECK(status_line(seed_answer(fixture, running, "get_state_bearer.http")) == "HTTP/1.1 200 OK");
  const std::string page = seed_answer(fixture, running, "get_page_query_token.http");
  CHECK(status_line(page) == "HTTP/1.1 200 OK");
  CHECK_THAT(page, Catch::Contains("Set-Cookie: mindgraph_token=" +
                                   std::string(fuzz::LiveFixture::kToken)) &&
                       Catch::Contains("<!doctype html>"));
  CHECK(status_line(seed_answer(fixture, running, "get_app_js_cookie.http")) == "HTTP/1.1 200 OK");
  const std::string none = seed_answer(fixture, running, "get_no_token.http");
  CHECK(status_line(none) == "HTTP/1.1 401 Unauthorized");
  CHECK_THAT(none, Catch::Contains("missing or wrong token: add ?token=TOKEN"));
  CHECK(status_line(seed_answer(fixture, running, "get_wrong_token.http")) ==
        "HTTP/1.1 401 Unauthorized");
  CHECK(status_line(seed_answer(fixture, running, "post_control_no_token.http")) ==
        "HTTP/1.1 401 Unauthorized");
  const std::string pause = seed_answer(fixture, running, "post_pause.http");
  CHECK(status_line(pause) == "HTTP/1.1 200 OK");
  CHECK_THAT(pause, Catch::Contains(R"("command":"pause")") && Catch::Contains(R"("paused":true)"));
  CHECK_THAT(seed_answer(fixture, running, "post_resume.http"),
             Catch::Contains(R"("paused":false)"));
  CHECK_THAT(seed_answer(fixture, running, "post_speed.http"), Catch::Contains(R"("speed":12.5)"));
  CHECK_THAT(seed_answer(fixture, running, "post_chunked.http"),
             Catch::Contains(R"("paused":true)"));
  const std::string fly = seed_answer(fixture, running, "post_unknown_command.http");
  CHECK(status_line(fly) == "HTTP/1.1 400 Bad Request");
  CHECK_THAT(fly, Catch::Contains("unknown command 'fly'"));
  // Breakpoints, inspectors and edits (issue 30): the still mind answers no inspector (400
  // after the wait), a breakpoint is added, a foreign Origin may not edit.
  CHECK_THAT(seed_answer(fixture, running, "post_breakpoint.http"),
             Catch::StartsWith("HTTP/1.1 200 OK") && Catch::Contains(R"("expr":"drive < -5")"));
  CHECK_THAT(
      seed_answer(fixture, running, "get_memory.http"),
      Catch::StartsWith("HTTP/1.1 400") && Catch::Contains("did not reach the end of a cycle"));
  CHECK_THAT(seed_answer(fixture, folder, "get_codelet.http"),
             Catch::Contains("codelet inspectors need a running mind"));
  CHECK_THAT(seed_answer(fixture, fixture.ended, "get_memory.http"),
             Catch::Contains("the run has ended"));
  CHECK_THAT(seed_answer(fixture, running, "post_memory_foreign_origin.http"),
             Catch::StartsWith("HTTP/1.1 403") &&
                 Catch::Contains("POST /api/memory from a foreign Origin refused"));
  CHECK_THAT(seed_answer(fixture, running, "post_not_json.http"),
             Catch::Contains("the body is not JSON"));
  CHECK_THAT(seed_answer(fixture, running, "post_step_bad_cycles.http"),
             Catch::Contains("step: \\\"cycles\\\" must be an integer >= 1"));
  CHECK_THAT(seed_answer(fixture, fixture.ended, "post_pause.http"),
             Catch::Contains("the run has ended: there is nothing to control"));
  const std::string evil = seed_answer(fixture, running, "ws_upgrade_bad_origin.http");
  CHECK(status_line(evil) == "HTTP/1.1 403 Forbidden");
  CHECK_THAT(evil, Catch::Contains("WebSocket from a foreign Origin refused"));
  CHECK(status_line(seed_answer(fixture, running, "ws_upgrade_no_token.http")) ==
        "HTTP/1.1 401 Unauthorized");
  CHECK_THAT(seed_answer(fixture, running, "ws_upgrade_wrong_path.http"),
             Catch::Contains("the stream is at /api/stream"));
  for (const char* accepted : {"ws_upgrade.http", "ws_upgrade_no_origin_cookie.http"}) {
    INFO(accepted);
    CHECK(
        live::answer_raw_request(running, fixture.options,
                                 read_text(source_path("tests/fuzz/seeds/live_request") / accepted))
            .kind == live::RawRequestOutcome::Kind::upgraded);
  }
  // The run folder: its files, nothing else.
  const std::string train = seed_answer(fixture, folder, "get_file_train_csv.http");
  CHECK(status_line(train) == "HTTP/1.1 200 OK");
  CHECK_THAT(train, Catch::Contains("\r\n\r\nepisode,"));
  const std::string up = seed_answer(fixture, folder, "get_file_traversal.http");
  CHECK(status_line(up) == "HTTP/1.1 404 Not Found");
  CHECK_THAT(up, Catch::Contains("no file '../run.json' in this run"));
  CHECK(status_line(seed_answer(fixture, folder, "get_file_outside_contract.http")) ==
        "HTTP/1.1 404 Not Found");
  CHECK_THAT(seed_answer(fixture, folder, "post_pause.http"),
             Catch::Contains("a finished run (mindgraph view) has nothing running"));
  // Bytes that are not a whole request, or not HTTP.
  CHECK(live::answer_raw_request(running, fixture.options, "GET /api/state HTTP/1.1\r\nHo").kind ==
        live::RawRequestOutcome::Kind::incomplete);
  const auto bad = live::answer_raw_request(running, fixture.options, "NOT HTTP\r\n\r\n");
  CHECK(bad.kind == live::RawRequestOutcome::Kind::malformed);
  CHECK_FALSE(bad.error.empty());
  const std::string huge_header =
      "GET /api/state HTTP/1.1\r\nX-Pad: " + std::string(live::kMaxRequestHeaderBytes, 'a') +
      "\r\n\r\n";
  const auto big = live::answer_raw_request(running, fixture.options, huge_header);
  CHECK(big.kind == live::RawRequestOutcome::Kind::malformed);
  CHECK_THAT(big.error, Catch::Contains("header limit"));
}
