#pragma once
// The live page's flags on `run` and `evaluate` (docs/live.md): --live [PORT], --live-port,
// --live-host, --live-token, --live-paused, --live-wait; and what they start: a
// LiveSession attached to the run's experiment and a Server over it.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/live/breakpoint.hpp"
#include "mindgraph/live/server.hpp"
#include "mindgraph/live/session.hpp"

namespace mindgraph::cli {

struct LiveRequest {
  std::string live;  // --live [PORT]: "" when given without a port
  std::optional<int> port;
  std::string host = "127.0.0.1";
  std::string token;
  bool paused = false;
  bool wait = false;
  std::vector<std::string> breaks;  // --live-break EXPR (repeatable)
  bool given = false;               // --live or --live-port was given
};

inline void add_server_options(CLI::App& sub, LiveRequest& r, const std::string& prefix) {
  sub.add_option("--" + prefix + "host", r.host,
                 "address the page listens on (default 127.0.0.1: this machine only; anything "
                 "else exposes the run to the network, docs/live.md)");
  sub.add_option("--" + prefix + "token", r.token,
                 "the token every request must carry (default: random per process)");
}

inline void add_live_options(CLI::App& sub, LiveRequest& r) {
  sub.add_option("--live", r.live,
                 "serve the live page while running, on PORT (0 or none: a free port); prints "
                 "its URL on stderr (docs/live.md)")
      ->expected(0, 1);
  sub.add_option("--live-port", r.port, "the live page's port (0: a free one); implies --live")
      ->check(CLI::Range(0, 65535));
  add_server_options(sub, r, "live-");
  sub.add_flag("--live-paused", r.paused, "with --live: start paused (the page resumes it)");
  sub.add_flag("--live-wait", r.wait,
               "with --live: after the run, keep serving its last state until Ctrl-C");
  sub.add_option("--live-break", r.breaks,
                 "with --live: pause the mind when EXPR holds (repeatable): death, episode_end, "
                 "station [NAME], or MEMORY OP NUMBER such as 'drive < -5' (docs/live.md)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

/// --live-break's texts parsed (InputError naming the flag and what was expected); the
/// names they use are checked against the mind when it is built.
inline void check_breaks(const LiveRequest& r) {
  for (const std::string& text : r.breaks) {
    try {
      live::parse_breakpoint(text);
    } catch (const live::BreakpointError& e) {
      throw InputError(diagnostic_at("--live-break", std::string("--live-break: ") + e.what(),
                                     "--live-break EXPR, EXPR one of death, episode_end, "
                                     "station [NAME], MEMORY OP NUMBER"));
    }
  }
}

/// The port of --live PORT / --live-port (InputError for a bad one).
inline std::uint16_t live_port(const LiveRequest& r) {
  if (r.port) return static_cast<std::uint16_t>(*r.port);
  if (r.live.empty()) return 0;
  int port = -1;
  const char* end = r.live.data() + r.live.size();
  const auto [stop, ec] = std::from_chars(r.live.data(), end, port);
  const bool used = ec == std::errc() && stop == end;  // the whole text is a number
  if (!used || port < 0 || port > 65535)
    throw InputError(diagnostic_at("--live", "--live '" + r.live + "' is not a port",
                                   "--live, --live 0 (a free port) or --live PORT (1..65535)"));
  return static_cast<std::uint16_t>(port);
}

/// Starts a server over `source` and prints its URL, or throws InputError naming the flag.
inline std::unique_ptr<live::Server> serve(live::Source& source, const LiveRequest& r,
                                           std::uint16_t port, const char* flag) {
  live::ServerOptions o;
  o.host = r.host;
  o.port = port;
  o.token = r.token;
  std::unique_ptr<live::Server> server;
  try {
    server = std::make_unique<live::Server>(source, o);
  } catch (const std::runtime_error& e) {
    throw InputError(
        diagnostic_at(flag, e.what(), "a free port (0 picks one) on an address of this machine"));
  }
  std::cerr << "live: " << server->url() << std::endl;
  return server;
}

/// A run with the live page: the session attaches when the experiment is built, and the
/// server starts then (so its first answer already describes the architecture).
struct LiveRun {
  live::SessionOptions options;
  std::unique_ptr<live::LiveSession> session;
  std::unique_ptr<live::Server> server;

  /// Sets request.observe when the live page was asked for; nullptr otherwise.
  static std::unique_ptr<LiveRun> start(CLI::App& sub, const LiveRequest& r,
                                        experiment::RunRequest& request) {
    if (sub.count("--live") == 0 && sub.count("--live-port") == 0) {
      if (!r.breaks.empty())
        throw InputError(diagnostic_at("--live-break", "--live-break needs the live page",
                                       "--live (or --live-port PORT) with --live-break"));
      return nullptr;
    }
    const std::uint16_t port = live_port(r);
    check_breaks(r);
    auto run = std::make_unique<LiveRun>();
    run->options.start_paused = r.paused;
    run->options.breakpoints = r.breaks;
    LiveRun* self = run.get();
    const LiveRequest options = r;
    const std::string out_dir = request.resume_dir.empty() ? request.out_dir : request.resume_dir;
    const bool resuming = !request.resume_dir.empty();
    request.observe = [self, options, port, out_dir, resuming](experiment::Experiment* exp) {
      if (exp != nullptr && !self->session) {
        // Edits are logged in the run folder (the default one when --out was not given).
        const std::string dir =
            out_dir.empty() ? experiment::default_out_dir(exp->architecture().name, exp->seed())
                            : out_dir;
        self->options.edits_log = (std::filesystem::path(dir) / "live_edits.jsonl").string();
        // A new run's log starts empty (a resumed run's goes on).
        std::error_code ec;
        if (!resuming) std::filesystem::remove(self->options.edits_log, ec);
        if (ec)
          throw std::runtime_error("live: cannot remove the previous run's " +
                                   self->options.edits_log + ": " + ec.message());
        self->session = std::make_unique<live::LiveSession>(self->options);
      }
      if (!self->session) return;
      self->session->attach(exp);
      if (exp != nullptr && !self->server)
        self->server = serve(*self->session, options, port, "--live");
    };
    return run;
  }

  /// --live-wait: serve the last state until *stop (Ctrl-C).
  void linger(const LiveRequest& r, const std::atomic<bool>& stop) {
    if (!r.wait || !server) return;
    std::cerr << "live: the run has ended; serving its last state until Ctrl-C" << std::endl;
    while (!stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
};

}  // namespace mindgraph::cli
