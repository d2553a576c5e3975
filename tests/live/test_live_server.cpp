// The live server's HTTP and WebSocket API (docs/live.md), driven by a Beast client: the
// token is required (query, Bearer header or the page's cookie), refusals say why, the
// page and the JSON API are served, controls reach the session, the stream sends frames,
// and a WebSocket with a foreign Origin is refused (403).
// clang-format off
#include <utility>  // first: Boost 1.74's asio/awaitable.hpp uses std::exchange without it
// clang-format on
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../agent/agent_helpers.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/live/run_folder.hpp"
#include "mindgraph/live/server.hpp"
#include "mindgraph/live/session.hpp"

namespace ex = mindgraph::experiment;
namespace live = mindgraph::live;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using namespace std::chrono_literals;

namespace {
struct Reply {
  unsigned status = 0;
  std::string body;
  std::string cookie;
};

Reply request(std::uint16_t port, http::verb verb, const std::string& target,
              const std::string& bearer = {}, const std::string& body = {},
              const std::string& cookie = {}) {
  net::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  http::request<http::string_body> req{verb, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  if (!bearer.empty()) req.set(http::field::authorization, "Bearer " + bearer);
  if (!cookie.empty()) req.set(http::field::cookie, cookie);
  if (!body.empty()) {
    req.set(http::field::content_type, "application/json");
    req.body() = body;
    req.prepare_payload();
  }
  http::write(stream, req);
  beast::flat_buffer buffer;
  http::response<http::string_body> res;
  http::read(stream, buffer, res);
  beast::error_code ec;
  stream.socket().shutdown(tcp::socket::shutdown_both, ec);
  Reply r{res.result_int(), res.body(), {}};
  if (auto it = res.find(http::field::set_cookie); it != res.end())
    r.cookie = std::string(it->value());
  return r;
}

/// The status of a WebSocket handshake (101 accepted), and the first frame when accepted.
std::pair<unsigned, std::string> stream_once(std::uint16_t port, const std::string& target,
                                             const std::string& origin) {
  net::io_context ioc;
  websocket::stream<beast::tcp_stream> ws(ioc);
  beast::get_lowest_layer(ws).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  ws.set_option(websocket::stream_base::decorator([origin](websocket::request_type& req) {
    if (!origin.empty()) req.set(http::field::origin, origin);
  }));
  websocket::response_type res;
  beast::error_code ec;
  ws.handshake(res, "127.0.0.1:" + std::to_string(port), target, ec);
  if (ec) return {res.result_int(), {}};
  beast::flat_buffer buffer;
  ws.read(buffer);
  std::string frame = beast::buffers_to_string(buffer.data());
  ws.close(websocket::close_code::normal, ec);
  return {101, frame};
}

/// The status of a bare WebSocket upgrade request (what a browser sends), read as HTTP.
unsigned upgrade_status(std::uint16_t port, const std::string& target, const std::string& origin) {
  net::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  http::request<http::empty_body> req{http::verb::get, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  req.set(http::field::upgrade, "websocket");
  req.set(http::field::connection, "Upgrade");
  req.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
  req.set(http::field::sec_websocket_version, "13");
  if (!origin.empty()) req.set(http::field::origin, origin);
  http::write(stream, req);
  beast::flat_buffer buffer;
  http::response_parser<http::empty_body> parser;
  parser.skip(true);  // headers only: a 101 has no body, a refusal's body is not needed
  http::read_header(stream, buffer, parser);
  beast::error_code ec;
  stream.socket().shutdown(tcp::socket::shutdown_both, ec);
  return parser.get().result_int();
}

}  // namespace

TEST_CASE("the live server needs the token, serves the page and the API",
          "[live][threaded][fault]") {
  ex::ExperimentOptions o;
  o.run_values = {{"episodes", "100000"}, {"max_steps", "400"}};
  ex::Experiment exp(mindgraph::testing::source_path("architectures/extensions/two_drives.yaml"),
                     o);
  live::LiveSession session;
  session.attach(&exp);
  live::Server server(session, {"127.0.0.1", 0, "secret42", 30});
  const std::uint16_t port = server.port();
  CHECK(port != 0);
  CHECK(server.url() == "http://127.0.0.1:" + std::to_string(port) + "/?token=secret42");
  std::thread mind([&] { exp.run(); });

  SECTION("no token, a wrong token: 401 with how to give it") {
    const Reply none = request(port, http::verb::get, "/api/state");
    CHECK(none.status == 401);
    CHECK_THAT(none.body, Catch::Contains("?token=TOKEN") && Catch::Contains("Bearer"));
    CHECK(request(port, http::verb::get, "/api/state?token=secret4").status == 401);
    CHECK(request(port, http::verb::get, "/api/state", "nope").status == 401);
    CHECK(request(port, http::verb::get, "/?token=wrong").status == 401);
    CHECK(request(port, http::verb::post, "/api/control", {}, R"({"command":"pause"})").status ==
          401);
    CHECK_FALSE(session.latest().paused);
  }
  SECTION("the page, with the token kept as a cookie") {
    const Reply page = request(port, http::verb::get, "/?token=secret42");
    CHECK(page.status == 200);
    CHECK_THAT(page.body, Catch::Contains("<!doctype html>"));
    CHECK_THAT(page.cookie,
               Catch::Contains("mindgraph_token=secret42") && Catch::Contains("HttpOnly"));
    const Reply script =
        request(port, http::verb::get, "/app.js", {}, {}, "mindgraph_token=secret42");
    CHECK(script.status == 200);
    CHECK_THAT(script.body, Catch::Contains("/api/stream"));
    CHECK(request(port, http::verb::get, "/nothing", "secret42").status == 404);
  }
  SECTION("architecture and state") {
    const auto arch =
        nlohmann::json::parse(request(port, http::verb::get, "/api/architecture", "secret42").body);
    CHECK(arch["name"] == "TWO_DRIVES");
    CHECK(arch["world"]["needs"].size() == 2);
    CHECK(arch["roles"].size() > 3);
    CHECK(arch["run_order"].size() == arch["codelets"].size());
    CHECK(arch["edges"].size() > 10);
    bool labelled = true;
    for (const auto& e : arch["edges"])
      labelled = labelled && !e["label"].get<std::string>().empty();
    CHECK(labelled);
    // The frame published at attach() comes before the first episode (no world yet).
    auto state =
        nlohmann::json::parse(request(port, http::verb::get, "/api/state", "secret42").body);
    for (int i = 0; i < 500 && state["cycle"] == 0; ++i) {
      std::this_thread::sleep_for(10ms);
      state = nlohmann::json::parse(request(port, http::verb::get, "/api/state", "secret42").body);
    }
    for (const char* key : {"phase", "episode", "cycle", "memories", "world", "codelets"})
      CHECK(state.contains(key));
    CHECK(state["world"]["needs"].size() == 2);
  }
  SECTION("controls: pause holds, step advances by one, errors are 400 with the message") {
    const Reply paused =
        request(port, http::verb::post, "/api/control", "secret42", R"({"command":"pause"})");
    CHECK(paused.status == 200);
    std::uint64_t cycle = 0;
    for (int i = 0; i < 500; ++i) {
      const auto s =
          nlohmann::json::parse(request(port, http::verb::get, "/api/state", "secret42").body);
      if (s["paused"] == true) {
        cycle = s["cycle"];
        break;
      }
      std::this_thread::sleep_for(10ms);
    }
    REQUIRE(cycle > 0);
    std::this_thread::sleep_for(150ms);
    auto s = nlohmann::json::parse(request(port, http::verb::get, "/api/state", "secret42").body);
    CHECK(s["cycle"] == cycle);
    CHECK(request(port, http::verb::post, "/api/control", "secret42", R"({"command":"step"})")
              .status == 200);
    for (int i = 0; i < 500 && s["cycle"] == cycle; ++i) {
      std::this_thread::sleep_for(5ms);
      s = nlohmann::json::parse(request(port, http::verb::get, "/api/state", "secret42").body);
    }
    CHECK(s["cycle"] == cycle + 1);
    const Reply bad =
        request(port, http::verb::post, "/api/control", "secret42", R"({"command":"fly"})");
    CHECK(bad.status == 400);
    CHECK_THAT(bad.body, Catch::Contains("unknown command 'fly'"));
    const Reply not_json = request(port, http::verb::post, "/api/control", "secret42", "{oops");
    CHECK(not_json.status == 400);
    CHECK_THAT(not_json.body, Catch::Contains("not JSON"));
    session.resume();
  }
  SECTION("the stream: frames with the token; a foreign Origin is refused") {
    const auto [status, frame] = stream_once(port, "/api/stream?token=secret42", "");
    CHECK(status == 101);
    const auto f = nlohmann::json::parse(frame);
    CHECK(f.contains("cycle"));
    CHECK(f["mode"] == "live");
    CHECK(
        stream_once(port, "/api/stream?token=secret42", "http://127.0.0.1:" + std::to_string(port))
            .first == 101);
    CHECK(upgrade_status(port, "/api/stream?token=secret42", "http://evil.example") == 403);
    CHECK(upgrade_status(port, "/api/stream?token=secret42", "http://127.0.0.1:1") == 403);
    CHECK(upgrade_status(port, "/api/stream", "") == 401);
    CHECK(upgrade_status(port, "/api/elsewhere?token=secret42", "") == 404);
    CHECK(upgrade_status(port, "/api/stream?token=secret42", "") == 101);
  }
  exp.request_stop();
  session.resume();
  mind.join();
}

TEST_CASE("the server says which address it cannot use", "[live][threaded]") {
  ex::ExperimentOptions o;
  o.run_values = {{"episodes", "1"}};
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m2.yaml"), o);
  live::LiveSession session;
  session.attach(&exp);
  live::Server first(session, {"127.0.0.1", 0, "t", 30});
  CHECK_THROWS_WITH(live::Server(session, {"127.0.0.1", first.port(), "t", 30}),
                    Catch::Contains("cannot bind 127.0.0.1:" + std::to_string(first.port())));
  CHECK_THROWS_WITH(live::Server(session, {"localhost:80", 0, "t", 30}),
                    Catch::Contains("is not an IP address"));
  CHECK(live::random_token().size() == 32);
  CHECK(live::random_token() != live::random_token());
}

TEST_CASE("a run folder is served for mindgraph view", "[live]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "mindgraph_test_live_view";
  fs::remove_all(dir);
  CHECK_THROWS_AS(live::RunFolder(dir.string()), mindgraph::InputError);
  ex::RunRequest r;
  r.architecture = mindgraph::testing::source_path("architectures/extensions/m2_mood.yaml");
  r.episodes = 5;
  r.test_episodes = 2;
  r.test_max_steps = 50;
  r.checkpoint_every = 0;
  r.out_dir = dir.string();
  r.record = "mood";
  ex::execute_run(r);
  live::RunFolder folder(dir.string());
  const auto arch = nlohmann::json::parse(folder.architecture_json());
  CHECK_FALSE(arch.contains("error"));
  CHECK(arch["codelets"].size() > 10);
  CHECK(arch["recorded"] == nlohmann::json::array({"mood"}));
  const auto state = nlohmann::json::parse(folder.state_json());
  CHECK(state["mode"] == "view");
  CHECK(state["files"].size() >= 7);
  CHECK(folder.file("test_trace.csv").value().rfind("test,step,x,y", 0) == 0);
  CHECK_FALSE(folder.file("../run.json"));
  CHECK_FALSE(folder.file("checkpoint.bin"));
  CHECK_THROWS_AS(folder.control({{"command", "pause"}}), live::ControlError);
  fs::remove_all(dir);
}

namespace {
/// Everything the server sends back on a connection given `bytes`, until it closes.
std::string raw_exchange(std::uint16_t port, const std::string& bytes) {
  net::io_context ioc;
  tcp::socket socket(ioc);
  socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  beast::error_code written;
  net::write(socket, net::buffer(bytes), written);  // the server may close before reading all
  std::string got;
  beast::error_code ec;
  char chunk[4096];
  while (!ec) {
    const std::size_t n = socket.read_some(net::buffer(chunk), ec);
    got.append(chunk, n);
  }
  return got;
}
}  // namespace

TEST_CASE("a request given as bytes is answered as the server answers it", "[live][threaded]") {
  ex::ExperimentOptions o;
  o.run_values = {{"episodes", "2"}, {"max_steps", "50"}};
  ex::Experiment exp(mindgraph::testing::source_path("architectures/m1.yaml"), o);
  live::LiveSession session;
  session.attach(&exp);
  const live::ServerOptions options{"127.0.0.1", 0, "secret42", 30};
  live::Server server(session, options);
  const std::string host = "Host: 127.0.0.1:" + std::to_string(server.port()) + "\r\n";
  const std::string close = "Connection: close\r\n";
  const std::string pause = R"({"command":"pause"})";
  const std::string fly = R"({"command":"fly"})";
  const std::vector<std::string> requests = {
      "GET /?token=secret42 HTTP/1.1\r\n" + host + close + "\r\n",
      "GET /api/info HTTP/1.1\r\n" + host + "Authorization: Bearer secret42\r\n" + close + "\r\n",
      "GET /api/state HTTP/1.1\r\n" + host + close + "\r\n",
      "POST /api/control?token=secret42 HTTP/1.1\r\n" + host + close +
          "Content-Length: " + std::to_string(pause.size()) + "\r\n\r\n" + pause,
      "POST /api/control HTTP/1.1\r\n" + host + "Cookie: mindgraph_token=secret42\r\n" + close +
          "Content-Length: " + std::to_string(fly.size()) + "\r\n\r\n" + fly,
      "GET /api/stream?token=secret42 HTTP/1.1\r\n" + host + close +
          "Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: "
          "dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\nOrigin: "
          "http://evil.example\r\n\r\n",
  };
  for (const std::string& bytes : requests) {
    INFO(bytes);
    const std::string served = raw_exchange(server.port(), bytes);
    const live::RawRequestOutcome answer = live::answer_raw_request(session, options, bytes);
    REQUIRE(answer.kind == live::RawRequestOutcome::Kind::answered);
    CHECK(served == answer.response);
    CHECK(served.rfind("HTTP/1.1 ", 0) == 0);
  }
  // A path that is not UTF-8, quoted by the 404's message: replaced there, the server
  // goes on (found by fuzz_live_request: the JSON of the message threw on the server's
  // thread, which ended the process).
  const std::string bad_path =
      "GET /nothing\xb4\xb4?token=secret42 HTTP/1.1\r\n" + host + close + "\r\n";
  const std::string served = raw_exchange(server.port(), bad_path);
  CHECK(served.rfind("HTTP/1.1 404 Not Found\r\n", 0) == 0);
  CHECK_THAT(served, Catch::Contains("no page at /nothing\xef\xbf\xbd\xef\xbf\xbd"));
  CHECK(served == live::answer_raw_request(session, options, bad_path).response);
  CHECK(raw_exchange(server.port(), requests[1]).rfind("HTTP/1.1 200 OK\r\n", 0) == 0);
  // Not HTTP, or a header beyond the server's limit: the server closes without an answer.
  const std::string padded = "GET /api/state HTTP/1.1\r\n" + host +
                             "X-Pad: " + std::string(live::kMaxRequestHeaderBytes, 'a') +
                             "\r\n\r\n";
  for (const std::string& bytes : {std::string("NOT HTTP\r\n\r\n"), padded}) {
    CHECK(raw_exchange(server.port(), bytes).empty());
    CHECK(live::answer_raw_request(session, options, bytes).kind ==
          live::RawRequestOutcome::Kind::malformed);
  }
}
