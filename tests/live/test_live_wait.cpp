// --live-wait, the real program: after `run` (and `evaluate`) ends, the live server keeps
// serving the run's last state until Ctrl-C. The page's requests then (the state, the
// architecture and a WebSocket of the stream) are answered from what the run left, never
// from its freed mind. Before: the first GET /api/state or WebSocket after the run ended
// was a segfault (LiveSession::frame_json), for run and evaluate (issue 26, item 3).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <regex>
#include <thread>

#include "../robustness/robustness_helpers.hpp"

namespace rb = mindgraph::robustness;
namespace fs = std::filesystem;

namespace {
/// Sends TEXT on a connection of its own and reads what comes back within `ms` (or until
/// the server closes it, or until `enough` bytes came).
std::string exchange(int port, const std::string& text, int ms, std::size_t enough = 1 << 20) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "no socket";
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return "connect failed";
  }
  (void)!::send(fd, text.data(), text.size(), MSG_NOSIGNAL);
  std::string got;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (got.size() < enough) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          until - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) break;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) break;
    char buf[4096];
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    got.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return got;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The program, killed if the test stops before it was waited for.
struct Child {
  pid_t pid = -1;
  bool reaped = false;
  ~Child() {
    if (pid > 0 && !reaped) {
      ::kill(pid, SIGKILL);
      (void)rb::wait_for(pid);
    }
  }
};

/// Waits until LOG holds `pattern`'s first match: its first group, or "" after ~20 s.
std::string wait_for_log(const fs::path& log, const std::regex& pattern) {
  for (int i = 0; i < 1000; ++i) {
    std::smatch m;
    const std::string text = rb::read_text(log);
    if (std::regex_search(text, m, pattern)) return m.size() > 1 ? m[1].str() : m[0].str();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return "";
}

/// Starts `mindgraph ARGS --live 0 --live-token wait-test --live-wait`, waits for the run to
/// end, then checks what the page asks for, stops the program with SIGINT and returns its
/// exit code.
int check_lingering_server(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all = args;
  for (const char* a : {"--live", "0", "--live-token", "wait-test", "--live-wait"})
    all.emplace_back(a);
  Child child;
  child.pid = rb::spawn(all, log);
  const std::string port_text =
      wait_for_log(log, std::regex(R"(live: http://127\.0\.0\.1:(\d+)/\?token=wait-test)"));
  INFO(rb::read_text(log));
  REQUIRE_FALSE(port_text.empty());
  const int port = std::stoi(port_text);
  REQUIRE_FALSE(wait_for_log(log, std::regex("the run has ended; serving its last state")).empty());

  const std::string auth = "Authorization: Bearer wait-test\r\nConnection: close\r\n";
  const std::string state =
      exchange(port, "GET /api/state HTTP/1.1\r\nHost: x\r\n" + auth + "\r\n", 5000);
  CHECK(has(state, "HTTP/1.1 200 OK"));
  CHECK(has(state, "\"done\":true"));
  const std::string arch =
      exchange(port, "GET /api/architecture HTTP/1.1\r\nHost: x\r\n" + auth + "\r\n", 5000);
  CHECK(has(arch, "HTTP/1.1 200 OK"));
  CHECK(has(arch, "\"world\""));
  // The stream: the upgrade is accepted and the last frame comes (a text frame, 0x81).
  const std::string ws = exchange(port,
                                  "GET /api/stream HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                  "Upgrade: websocket\r\nConnection: Upgrade\r\n"
                                  "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                                  "Sec-WebSocket-Version: 13\r\n"
                                  "Authorization: Bearer wait-test\r\n\r\n",
                                  3000, 64 * 1024);
  CHECK(has(ws, "HTTP/1.1 101 Switching Protocols"));
  const auto body = ws.find("\r\n\r\n");
  REQUIRE(body != std::string::npos);
  CHECK(ws.size() > body + 4);
  if (ws.size() > body + 4) CHECK(static_cast<unsigned char>(ws[body + 4]) == 0x81);
  // A control after the end is refused with what happened, not a crash.
  const std::string control_body = R"({"command":"pause"})";
  const std::string control =
      exchange(port,
               "POST /api/control HTTP/1.1\r\nHost: x\r\n" + auth +
                   "Content-Type: application/json\r\nContent-Length: " +
                   std::to_string(control_body.size()) + "\r\n\r\n" + control_body,
               5000);
  CHECK(has(control, "400 Bad Request"));
  CHECK(has(control, "the run has ended"));
  // Still serving: the program is alive until Ctrl-C.
  CHECK(::kill(child.pid, 0) == 0);
  ::kill(child.pid, SIGINT);
  const int code = rb::wait_for(child.pid);
  child.reaped = true;
  return code;
}
}  // namespace

TEST_CASE(
    "live wait: after run and evaluate end, the page's requests are served from the "
    "last state until Ctrl-C",
    "[live][robustness][fault]") {
  const auto dir = rb::scratch_dir("live_wait");
  const auto out = dir / "run";
  const std::string arch = rb::source_path("architectures/experiments/exp04.yaml").string();
  {
    const int code =
        check_lingering_server({"run", arch, "--episodes", "3", "--max-steps", "50",
                                "--test-episodes", "2", "--quiet", "--out", out.string()},
                               dir / "run.log");
    INFO(rb::read_text(dir / "run.log"));
    CHECK(code == 0);
    CHECK(has(rb::read_text(out / "run.json"), "\"completed\": true"));
    CHECK(fs::is_regular_file(out / "weights_last.csv"));
  }
  {
    const auto evaluated = dir / "evaluated";
    const int code =
        check_lingering_server({"evaluate", arch, "--weights", (out / "weights_last.csv").string(),
                                "--test-episodes", "2", "--out", evaluated.string()},
                               dir / "evaluate.log");
    INFO(rb::read_text(dir / "evaluate.log"));
    CHECK(code == 0);
    CHECK(fs::is_regular_file(evaluated / "test.csv"));
  }
}
