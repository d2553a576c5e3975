// The live server bounds its connections (docs/live.md, "Security"): at most 64 open at
// once; one beyond is answered 503 and closed at once, so no number of idle, unauthenticated
// connections can use up the run's file descriptors. The real program, under `ulimit -n 96`,
// paused (--live-paused), meets 300 idle connections on its live port: the server closes
// those beyond the limit, the flood once closed an authorised request works, and the run,
// resumed by it, finishes with exit 0 and its files. Before: 1,100 connections under
// `ulimit -n 1024` made the run exit 5 (too many open files).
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
int connect_local(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

/// What the peer sent before closing, or waiting at most `ms`; `closed` says whether it did.
std::string read_until_closed(int fd, int ms, bool& closed) {
  std::string got;
  closed = false;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          until - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) return got;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) return got;
    char buf[512];
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) {
      closed = true;
      return got;
    }
    got.append(buf, static_cast<std::size_t>(n));
  }
}

/// One request on a connection of its own: the whole reply (the server closes after it).
std::string request(int port, const std::string& text) {
  const int fd = connect_local(port);
  if (fd < 0) return "connect failed";
  (void)!::send(fd, text.data(), text.size(), 0);
  bool closed = false;
  std::string reply = read_until_closed(fd, 5000, closed);
  ::close(fd);
  return reply;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The paused program, killed if the test stops before it was waited for (never left
/// running paused).
struct PausedRun {
  pid_t pid = -1;
  bool reaped = false;
  ~PausedRun() {
    if (pid > 0 && !reaped) {
      ::kill(pid, SIGKILL);
      (void)rb::wait_for(pid);
    }
  }
};
}  // namespace

TEST_CASE("live connection limit: a flood of idle connections never stops the run",
          "[live][robustness]") {
  const auto dir = rb::scratch_dir("live_connection_flood");
  const auto out = dir / "run";
  const auto log = dir / "log.txt";
  // A limit of descriptors the flood alone would pass (300 > 96), none the bounded server
  // can (64 sessions, the run's files, the program's own).
  const std::string command =
      "ulimit -n 96; exec " + rb::mindgraph_binary().string() + " run " +
      rb::source_path("architectures/experiments/exp04.yaml").string() +
      " --episodes 20 --max-steps 100 --test-episodes 2 --live 0 --live-token flood-test "
      "--live-paused --quiet --out " +
      out.string();
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string redirected = command + " >" + log.string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", redirected.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  REQUIRE(pid > 0);
  PausedRun guard{pid};
  int port = 0;
  const std::regex url(R"(live: http://127\.0\.0\.1:(\d+)/\?token=flood-test)");
  for (int i = 0; i < 500 && port == 0; ++i) {
    std::smatch m;
    const std::string text = rb::read_text(log);
    if (std::regex_search(text, m, url))
      port = std::stoi(m[1]);
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  INFO(rb::read_text(log));
  REQUIRE(port > 0);

  // 300 idle connections, none sending anything.
  std::vector<int> flood;
  for (int i = 0; i < 300; ++i) {
    const int fd = connect_local(port);
    if (fd >= 0) flood.push_back(fd);
  }
  CHECK(flood.size() == 300);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::size_t refused = 0, busy = 0;
  for (const int fd : flood) {
    bool closed = false;
    const std::string got = read_until_closed(fd, 20, closed);
    if (closed) ++refused;
    if (has(got, "HTTP/1.1 503 Service Unavailable") &&
        has(got, "too many open connections to the live page (at most 64)"))
      ++busy;
  }
  // Every connection beyond the 64 held is closed at once (a 503 first), none of the 64.
  CHECK(refused == 300 - 64);
  CHECK(busy == 300 - 64);
  // While the 64 are held, a request is refused too, with the same 503: the run goes on.
  CHECK(has(request(port, "GET /api/info?token=flood-test HTTP/1.1\r\nHost: x\r\n\r\n"),
            "503 Service Unavailable"));
  for (const int fd : flood) ::close(fd);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));

  // The flood closed: an authorised request works, and resumes the paused run.
  const std::string info =
      request(port,
              "GET /api/info?token=flood-test HTTP/1.1\r\nHost: x\r\nConnection: "
              "close\r\n\r\n");
  CHECK(has(info, "HTTP/1.1 200 OK"));
  CHECK(has(info, "\"mode\":\"live\""));
  const std::string body = R"({"command":"resume"})";
  const std::string resumed =
      request(port,
              "POST /api/control HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer flood-test\r\n"
              "Connection: close\r\nContent-Type: application/json\r\nContent-Length: " +
                  std::to_string(body.size()) + "\r\n\r\n" + body);
  CHECK(has(resumed, "\"ok\":true"));
  const int code = rb::wait_for(pid);
  guard.reaped = true;
  INFO(rb::read_text(log));
  CHECK(code == 0);
  CHECK_FALSE(has(rb::read_text(log), "Too many open files"));
  CHECK(fs::is_regular_file(out / "weights_last.csv"));
  CHECK(has(rb::read_text(out / "run.json"), "\"completed\": true"));
}
