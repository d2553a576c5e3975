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

/// Starts `mindgraph run` of exp04, paused, live on a free port with TOKEN, under `ulimit -n
/// 96`, logging to LOG; returns its port (0 when it never printed its address).
int start_paused_live_run(const fs::path& out, const fs::path& log, const std::string& token,
                          PausedRun& guard) {
  const std::string command =
      "ulimit -n 96; exec " + rb::mindgraph_binary().string() + " run " +
      rb::source_path("architectures/experiments/exp04.yaml").string() +
      " --episodes 20 --max-steps 100 --test-episodes 2 --live 0 --live-token " + token +
      " --live-paused --quiet --out " + out.string();
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string redirected = command + " >" + log.string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", redirected.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  guard.pid = pid;
  if (pid < 0) return 0;
  const std::regex url(R"(live: http://127\.0\.0\.1:(\d+)/\?token=)" + token);
  for (int i = 0; i < 500; ++i) {
    std::smatch m;
    const std::string text = rb::read_text(log);
    if (std::regex_search(text, m, url)) return std::stoi(m[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}

/// Resumes the paused run through the API and waits for it: its exit code.
int resume_and_wait(int port, const std::string& token, PausedRun& guard) {
  const std::string body = R"({"command":"resume"})";
  const std::string resumed =
      request(port, "POST /api/control HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer " + token +
                        "\r\nConnection: close\r\nContent-Type: application/json\r\n"
                        "Content-Length: " +
                        std::to_string(body.size()) + "\r\n\r\n" + body);
  CHECK(has(resumed, "\"ok\":true"));
  const int code = rb::wait_for(guard.pid);
  guard.reaped = true;
  return code;
}
}  // namespace

TEST_CASE("live connection limit: a flood of idle connections never stops the run",
          "[live][robustness][fault]") {
  const auto dir = rb::scratch_dir("live_connection_flood");
  const auto out = dir / "run";
  const auto log = dir / "log.txt";
  // A limit of descriptors the flood alone would pass (300 > 96), none the bounded server
  // can (64 sessions, the run's files, the program's own).
  PausedRun guard;
  const int port = start_paused_live_run(out, log, "flood-test", guard);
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
  const int code = resume_and_wait(port, "flood-test", guard);
  INFO(rb::read_text(log));
  CHECK(code == 0);
  CHECK_FALSE(has(rb::read_text(log), "Too many open files"));
  CHECK(fs::is_regular_file(out / "weights_last.csv"));
  CHECK(has(rb::read_text(out / "run.json"), "\"completed\": true"));
}

TEST_CASE(
    "live connection limit: idle and slowly written connections are closed after the "
    "request timeout, freeing their places",
    "[live][robustness][fault]") {
  const auto dir = rb::scratch_dir("live_connection_slowloris");
  const auto out = dir / "run";
  const auto log = dir / "log.txt";
  PausedRun guard;
  const int port = start_paused_live_run(out, log, "slow-test", guard);
  INFO(rb::read_text(log));
  REQUIRE(port > 0);
  // The 64 places taken: 63 idle connections and one writing a request a byte at a time.
  std::vector<int> held;
  for (int i = 0; i < 64; ++i) {
    const int fd = connect_local(port);
    if (fd >= 0) held.push_back(fd);
  }
  REQUIRE(held.size() == 64);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  CHECK(has(request(port, "GET /api/info?token=slow-test HTTP/1.1\r\nHost: x\r\n\r\n"),
            "503 Service Unavailable"));
  const auto opened = std::chrono::steady_clock::now();
  const std::string dribble = "GET /api/info?token=slow-test HTTP/1.1\r\nHost: x\r\nX-Pad: ";
  // Within the 10 s timeout the server holds them all (none closed early)...
  for (int i = 0; i < 16; ++i) {
    (void)!::send(held.back(), &dribble[static_cast<std::size_t>(i) % dribble.size()], 1,
                  MSG_NOSIGNAL);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  bool closed = false;
  (void)read_until_closed(held.front(), 10, closed);
  CHECK_FALSE(closed);
  // ...and closes every one, the slowly written one too, soon after it.
  std::size_t closed_count = 0;
  for (const int fd : held) {
    // (a byte more on the dribbling connection: the slowloris keeps writing)
    if (fd == held.back()) (void)!::send(fd, "a", 1, MSG_NOSIGNAL);
    const auto waited = std::chrono::steady_clock::now() - opened;
    const int left_ms = std::max<int>(
        10, 14000 - static_cast<int>(
                        std::chrono::duration_cast<std::chrono::milliseconds>(waited).count()));
    bool c = false;
    (void)read_until_closed(fd, left_ms, c);
    if (c) ++closed_count;
  }
  CHECK(closed_count == 64);
  CHECK(std::chrono::steady_clock::now() - opened < std::chrono::seconds(15));
  for (const int fd : held) ::close(fd);
  // The places freed, an authorised request works and the run finishes.
  CHECK(has(request(port,
                    "GET /api/info?token=slow-test HTTP/1.1\r\nHost: x\r\nConnection: "
                    "close\r\n\r\n"),
            "HTTP/1.1 200 OK"));
  const int code = resume_and_wait(port, "slow-test", guard);
  INFO(rb::read_text(log));
  CHECK(code == 0);
  CHECK(has(rb::read_text(out / "run.json"), "\"completed\": true"));
}
