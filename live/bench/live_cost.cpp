// What watching costs: the steps per second of a full-speed training phase without the
// live page, and with a LiveSession, the server and a WebSocket client reading every frame
// it is sent (30 frames/s). Runs alternate (plain, live, plain, live, ...) so that a
// machine's drift hits both; the medians are compared. docs/live.md quotes the result.
//
//   mindgraph_live_cost [ARCH [EPISODES [PAIRS]]]   (default architectures/m2.yaml 1000 5)
// clang-format off
#include <utility>  // first: Boost 1.74's asio/awaitable.hpp uses std::exchange without it
// clang-format on
#include <algorithm>
#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/experiment/standard_library.hpp"
#include "mindgraph/live/server.hpp"
#include "mindgraph/live/session.hpp"

namespace ex = mindgraph::experiment;
namespace live = mindgraph::live;

namespace {
ex::ExperimentOptions options(const std::string& episodes) {
  ex::ExperimentOptions o;
  o.run_values = {{"episodes", episodes}, {"test_episodes", "0"}};
  return o;
}

double steps_per_second(ex::Experiment& e) {
  const auto t0 = std::chrono::steady_clock::now();
  e.run_phase();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(e.protocol().train_steps()) / s;
}

/// A WebSocket client reading frames until `stop`; counts them.
void stream_client(std::uint16_t port, const std::string& token, std::atomic<bool>& stop,
                   std::atomic<long>& frames) {
  namespace beast = boost::beast;
  namespace net = boost::asio;
  net::io_context ioc;
  beast::websocket::stream<beast::tcp_stream> ws(ioc);
  beast::get_lowest_layer(ws).connect(
      net::ip::tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  ws.handshake("127.0.0.1:" + std::to_string(port), "/api/stream?token=" + token);
  beast::flat_buffer buffer;
  while (!stop.load()) {
    beast::get_lowest_layer(ws).expires_after(std::chrono::milliseconds(300));
    beast::error_code ec;
    ws.read(buffer, ec);
    if (ec == beast::error::timeout) continue;
    if (ec) break;
    buffer.consume(buffer.size());
    ++frames;
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int run_live_cost(int argc, char** argv);

// Bad arguments (a file that is not there, a count that is not a number) are exit 2 with
// the reason, as for the CLI; never an uncaught exception.
int main(int argc, char** argv) {
  try {
    return run_live_cost(argc, argv);
  } catch (const mindgraph::InputError& e) {
    std::fprintf(stderr, "%s\nusage: mindgraph_live_cost [ARCH [EPISODES [PAIRS]]]\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr,
                 "not a number (%s)\nusage: mindgraph_live_cost [ARCH [EPISODES [PAIRS]]]\n",
                 e.what());
    return 2;
  }
}

int run_live_cost(int argc, char** argv) {
  mindgraph::experiment::StandardRegistry registry;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each pair's line as it is measured
  const std::string arch = argc > 1 ? argv[1] : "architectures/m2.yaml";
  const std::string episodes = argc > 2 ? argv[2] : "1000";
  const int pairs = argc > 3 ? std::stoi(argv[3]) : 5;
  std::vector<double> plain, watched;
  long total_frames = 0;
  for (int i = 0; i < pairs; ++i) {
    {
      ex::Experiment e(arch, options(episodes));
      plain.push_back(steps_per_second(e));
    }
    {
      ex::Experiment e(arch, options(episodes));
      live::LiveSession session;
      session.attach(&e);
      live::Server server(session, {});
      std::atomic<bool> stop{false};
      std::atomic<long> frames{0};
      std::thread client([&] { stream_client(server.port(), server.token(), stop, frames); });
      // The client is connected and reading before the clock starts.
      while (frames.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      watched.push_back(steps_per_second(e));
      stop = true;
      // The run's last frame (done) wakes the client's blocking read, which then sees stop
      // (a synchronous read has no timeout: without a frame after stop it waited forever).
      session.attach(nullptr);
      client.join();
      total_frames += frames.load();
    }
    std::printf("pair %d: %.3f M steps/s without the page, %.3f M steps/s with it\n", i + 1,
                plain.back() / 1e6, watched.back() / 1e6);
  }
  const double a = median(plain), b = median(watched);
  const double loss = 100.0 * (a - b) / a;
  std::printf(
      "%s, %s training episodes, %d pairs: median %.3f M steps/s without the live "
      "page, %.3f M steps/s with a streaming client (%ld frames received): %.1f%% %s\n",
      arch.c_str(), episodes.c_str(), pairs, a / 1e6, b / 1e6, total_frames,
      loss >= 0 ? loss : -loss, loss >= 0 ? "slower" : "faster");
  std::printf("%s: the cost is %s the 5%% budget\n", loss <= 5.0 ? "PASS" : "FAIL",
              loss <= 5.0 ? "within" : "beyond");
  return loss <= 5.0 ? 0 : 1;
}
