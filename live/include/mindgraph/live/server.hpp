#pragma once
// The live page's HTTP and WebSocket server (Boost.Beast), on its own thread: the page
// (compiled into the program), the JSON API of docs/live.md, and the stream of frames.
//
// Security: binds 127.0.0.1 unless told otherwise; every request carries the token (query
// `token`, `Authorization: Bearer TOKEN`, or the cookie the page gets on its first load);
// a WebSocket upgrade whose Origin is not the server's own is refused (403); at most
// ServerOptions::max_connections connections are open at once (more are closed at once).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "mindgraph/live/source.hpp"

namespace mindgraph::live {

/// Connections the server holds open at once, by default (docs/live.md, "Security").
inline constexpr std::size_t kDefaultMaxConnections = 64;
/// Seconds an HTTP connection may take to send a whole request, counted from its opening or
/// from the server's last reply on it; then it is closed. With the connection limit, this
/// bounds what idle or slowly written (slowloris) connections can hold, in number and time.
inline constexpr double kDefaultRequestTimeoutSeconds = 10;

struct ServerOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;  // 0: a free port
  std::string token;       // empty: a random one (std::random_device)
  double stream_fps = 30;  // frames sent per second to each WebSocket client, at most
  /// Open connections (HTTP and WebSocket, authorised or not) at most; one beyond is
  /// answered 503 and closed at once, so that no number of connections can use up the
  /// process's file descriptors (the run's outputs need them). 0: the default.
  std::size_t max_connections = kDefaultMaxConnections;
  /// kDefaultRequestTimeoutSeconds unless set (tests shorten it); <= 0: the default.
  double request_timeout_seconds = kDefaultRequestTimeoutSeconds;
};

/// The largest request header and body the server reads (Beast's defaults for a request);
/// a request beyond either is not answered: the connection is closed.
inline constexpr std::size_t kMaxRequestHeaderBytes = 8 * 1024;
inline constexpr std::uint64_t kMaxRequestBodyBytes = 1024 * 1024;

/// What the server does with the bytes of one request (answer_raw_request()).
struct RawRequestOutcome {
  enum class Kind {
    incomplete,  // not a whole request yet: the server waits for more (then times out)
    malformed,   // the parser refused it (or a limit): the server closes, answering nothing
    answered,    // `response` is what the server writes back
    upgraded,    // a WebSocket upgrade it accepts: the stream's handshake takes over
  };
  Kind kind = Kind::incomplete;
  std::string response;  // answered: the serialized HTTP response (status line, headers, body)
  std::string error;     // malformed: the parser's message
};

/// One request given as bytes (what a client sends on a connection), parsed with the
/// server's parser and limits and answered by the server's own code (the same
/// authorisation, API, page and refusals as Server; the first request only). The sockets
/// aside, this is the server: the request fuzzer's and the tests' way in. `options` as for
/// Server (an empty token becomes a random one).
RawRequestOutcome answer_raw_request(Source& source, const ServerOptions& options,
                                     std::string_view bytes);

/// 32 hex digits from std::random_device.
std::string random_token();

class Server {
 public:
  /// Binds and listens (std::runtime_error naming host:port when it cannot), then serves
  /// `source` on a thread of its own until stop() or destruction.
  Server(Source& source, ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t port() const;
  const std::string& token() const;
  /// "http://127.0.0.1:PORT/?token=TOKEN"
  std::string url() const;
  void stop();

  struct Impl;  // server.cpp's (public only for its session classes)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace mindgraph::live
