// The server: one io_context on one thread, asynchronous Beast sessions (the pattern of
// Boost.Beast's advanced server example, without SSL). Everything runs on that thread; the
// source is the only thing shared with the mind's thread.
// clang-format off
#include <utility>  // first: Boost 1.74's asio/awaitable.hpp uses std::exchange without it
// clang-format on
#include "mindgraph/live/server.hpp"

#include <fmt/format.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cctype>
#include <chrono>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "mindgraph/live/assets.hpp"

namespace mindgraph::live {
namespace {
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

std::string_view sv(beast::string_view s) { return {s.data(), s.size()}; }

/// The value of query parameter `key` in `target` ("/api/state?token=abc"), undecoded
/// (tokens are hex).
std::string query_value(std::string_view target, std::string_view key) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return {};
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    const auto eq = pair.find('=');
    if (pair.substr(0, eq) == key && eq != std::string_view::npos)
      return std::string(pair.substr(eq + 1));
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return {};
}

/// %XX and '+' decoded (names in a query: memories, codelets).
std::string url_decoded(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size() &&
               std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
               std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(std::string(s.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string cookie_value(std::string_view cookies, std::string_view key) {
  while (!cookies.empty()) {
    const auto semi = cookies.find(';');
    std::string_view pair = cookies.substr(0, semi);
    while (!pair.empty() && pair.front() == ' ') pair.remove_prefix(1);
    const auto eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == key)
      return std::string(pair.substr(eq + 1));
    if (semi == std::string_view::npos) break;
    cookies = cookies.substr(semi + 1);
  }
  return {};
}

/// Equal strings, in a time that does not depend on where they differ.
bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

constexpr std::string_view kCookie = "mindgraph_token";
}  // namespace

std::string random_token() {
  std::random_device rd;
  std::string t;
  for (int i = 0; i < 4; ++i) t += fmt::format("{:08x}", rd());
  return t;
}

/// The request handling of the server, apart from its sockets: authorisation, the API,
/// the page, the refusals of a WebSocket upgrade. Server::Impl is one; answer_raw_request()
/// makes one of its own for a request given as bytes.
struct RequestHandler {
  Source& source;
  ServerOptions options;

  RequestHandler(Source& s, ServerOptions o) : source(s), options(std::move(o)) {}

  /// Which way the request carries the token; empty when it does not.
  bool authorised(const Request& req, bool& by_query) const {
    by_query = false;
    const std::string q = query_value(sv(req.target()), "token");
    if (!q.empty() && same_secret(q, options.token)) {
      by_query = true;
      return true;
    }
    const auto auth = req.find(http::field::authorization);
    if (auth != req.end()) {
      const std::string_view v = sv(auth->value());
      if (v.substr(0, 7) == "Bearer " && same_secret(std::string(v.substr(7)), options.token))
        return true;
    }
    const auto cookie = req.find(http::field::cookie);
    if (cookie != req.end() &&
        same_secret(cookie_value(sv(cookie->value()), kCookie), options.token))
      return true;
    return false;
  }

  /// A WebSocket's Origin, when there is one, must be this server as the page saw it (the
  /// request's Host): another site's page may not open the stream.
  static bool origin_allowed(const Request& req) {
    const auto origin = req.find(http::field::origin);
    if (origin == req.end()) return true;  // not a browser: a script
    const auto host = req.find(http::field::host);
    if (host == req.end()) return false;
    const std::string_view o = sv(origin->value());
    const std::string_view h = sv(host->value());
    return o == "http://" + std::string(h);
  }

  Response reply(const Request& req, http::status status, std::string body,
                 std::string_view type = "application/json") const {
    Response res{status, req.version()};
    res.set(http::field::server, "mindgraph-live");
    res.set(http::field::content_type, std::string(type));
    res.set(http::field::cache_control, "no-store");
    res.set("X-Content-Type-Options", "nosniff");
    res.keep_alive(req.keep_alive());
    res.body() = std::move(body);
    res.prepare_payload();
    return res;
  }

  /// Messages quote the request (its path, a file name), whose bytes need not be UTF-8:
  /// those are replaced (U+FFFD), where dump() would throw and the exception end the
  /// server's thread and the process with it.
  static std::string error_body(const std::string& message) {
    return nlohmann::json{{"error", message}}.dump(-1, ' ', false,
                                                   nlohmann::json::error_handler_t::replace);
  }

  /// A WebSocket upgrade the server refuses (no token, a foreign Origin, not the stream's
  /// path): the refusal; nullopt when the stream may open.
  std::optional<Response> refuse_upgrade(const Request& req) const {
    bool by_query = false;
    std::string_view path = sv(req.target());
    path = path.substr(0, path.find('?'));
    if (!authorised(req, by_query))
      return reply(req, http::status::unauthorized, error_body("missing or wrong token"));
    if (!origin_allowed(req))
      return reply(req, http::status::forbidden,
                   error_body("WebSocket from a foreign Origin refused"));
    if (path != "/api/stream")
      return reply(req, http::status::not_found, error_body("the stream is at /api/stream"));
    return std::nullopt;
  }

  Response handle(const Request& req) {
    bool by_query = false;
    if (!authorised(req, by_query))
      return reply(req, http::status::unauthorized,
                   error_body("missing or wrong token: add ?token=TOKEN (printed by mindgraph "
                              "on start) or the header Authorization: Bearer TOKEN"));
    std::string_view path = sv(req.target());
    path = path.substr(0, path.find('?'));
    try {
      if (req.method() == http::verb::get || req.method() == http::verb::head) {
        if (path == "/api/architecture")
          return reply(req, http::status::ok, source.architecture_json());
        if (path == "/api/state") return reply(req, http::status::ok, source.state_json());
        if (path == "/api/info")
          return reply(
              req, http::status::ok,
              nlohmann::json{{"mode", source.mode()}, {"stream_fps", options.stream_fps}}.dump());
        if (path == "/api/memory")
          return reply(req, http::status::ok,
                       source.memory(url_decoded(query_value(sv(req.target()), "name"))).dump());
        if (path == "/api/codelet")
          return reply(req, http::status::ok,
                       source.codelet(url_decoded(query_value(sv(req.target()), "name"))).dump());
        if (path == "/api/breakpoints")
          return reply(req, http::status::ok, source.breakpoints(nullptr).dump());
        if (path.substr(0, 11) == "/api/files/") {
          if (auto text = source.file(path.substr(11)))
            return reply(req, http::status::ok, std::move(*text), "text/plain; charset=utf-8");
          return reply(req, http::status::not_found,
                       error_body("no file '" + std::string(path.substr(11)) + "' in this run"));
        }
        if (const Asset* a = find_asset(path)) {
          Response res = reply(req, http::status::ok, std::string(a->data), a->content_type);
          // The page keeps the token: its scripts and the stream send it back as a cookie.
          if (by_query)
            res.set(http::field::set_cookie, std::string(kCookie) + "=" + options.token +
                                                 "; Path=/; HttpOnly; SameSite=Strict");
          return res;
        }
        return reply(req, http::status::not_found, error_body("no page at " + std::string(path)));
      }
      if (req.method() == http::verb::post &&
          (path == "/api/control" || path == "/api/memory" || path == "/api/breakpoints")) {
        // What changes the run is refused to another site's page (a browser sends the
        // Origin of a POST; scripts send none and need only the token).
        if (!origin_allowed(req))
          return reply(req, http::status::forbidden,
                       error_body("POST " + std::string(path) + " from a foreign Origin refused"));
        const auto body = nlohmann::json::parse(req.body(), nullptr, false);
        if (body.is_discarded())
          return reply(req, http::status::bad_request,
                       error_body("the body is not JSON: expected a JSON object (docs/live.md)"));
        if (path == "/api/memory") return reply(req, http::status::ok, source.edit(body).dump());
        if (path == "/api/breakpoints")
          return reply(req, http::status::ok, source.breakpoints(&body).dump());
        return reply(req, http::status::ok, source.control(body).dump());
      }
      return reply(
          req, http::status::method_not_allowed,
          error_body(std::string(sv(req.method_string())) + " " + std::string(path) +
                     ": expected GET (or POST /api/control, /api/memory, /api/breakpoints)"));
    } catch (const ControlError& e) {
      return reply(req, http::status::bad_request, error_body(e.what()));
    } catch (const SourceIOError& e) {
      return reply(req, http::status::internal_server_error, error_body(e.what()));
    }
  }
};

namespace {
/// Every request is read with these limits (Beast's defaults for a request, named): a
/// larger header or body is not answered, the connection is closed.
void limit_request(http::request_parser<http::string_body>& parser) {
  parser.header_limit(static_cast<std::uint32_t>(kMaxRequestHeaderBytes));
  parser.body_limit(kMaxRequestBodyBytes);
}

/// The options as the server uses them: a random token when none is given, the defaults
/// for a rate or limit of 0.
ServerOptions with_defaults(ServerOptions o) {
  if (o.token.empty()) o.token = random_token();
  if (!(o.stream_fps > 0)) o.stream_fps = 30;
  if (o.max_connections == 0) o.max_connections = kDefaultMaxConnections;
  if (!(o.request_timeout_seconds > 0)) o.request_timeout_seconds = kDefaultRequestTimeoutSeconds;
  return o;
}
}  // namespace

struct Server::Impl : RequestHandler {
  // Open connections (sessions alive). Declared before ioc, so that it outlives the
  // sessions that ioc's pending handlers still own when it is destroyed.
  std::size_t open_connections = 0;
  std::size_t refused_connections = 0;  // closed at once, beyond the limit
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  net::steady_timer accept_pause{ioc};
  std::uint16_t port = 0;
  std::thread thread;

  Impl(Source& s, ServerOptions o) : RequestHandler(s, with_defaults(std::move(o))) {}
};

namespace {

/// One open connection counted against ServerOptions::max_connections, for as long as its
/// session lives (moved from the HTTP session to the WebSocket one it becomes).
class ConnectionSlot {
 public:
  explicit ConnectionSlot(Server::Impl& server) : server_(&server) { ++server_->open_connections; }
  ConnectionSlot(ConnectionSlot&& other) noexcept
      : server_(std::exchange(other.server_, nullptr)) {}
  ConnectionSlot& operator=(ConnectionSlot&&) = delete;
  ConnectionSlot(const ConnectionSlot&) = delete;
  ConnectionSlot& operator=(const ConnectionSlot&) = delete;
  ~ConnectionSlot() {
    if (server_ != nullptr) --server_->open_connections;
  }

 private:
  Server::Impl* server_;
};

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& socket, Server::Impl& server, ConnectionSlot slot)
      : ws_(std::move(socket)),
        timer_(ws_.get_executor()),
        server_(server),
        slot_(std::move(slot)) {}

  void run(Request req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->read();
      self->tick();
    });
  }

 private:
  void read() {
    // Only to see the client's close; what it sends is ignored (controls are POSTs).
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        self->closed_ = true;
        self->timer_.cancel();
        return;
      }
      self->in_.consume(self->in_.size());
      self->read();
    });
  }
  void tick() {
    if (closed_) return;
    timer_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / server_.options.stream_fps)));
    timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (ec || self->closed_) return;
      if (!self->server_.source.frame_since(self->seen_, self->out_)) return self->tick();
      self->ws_.text(true);
      self->ws_.async_write(net::buffer(self->out_), [self](beast::error_code wec, std::size_t) {
        if (wec) {
          self->closed_ = true;
          return;
        }
        self->tick();
      });
    });
  }

  websocket::stream<beast::tcp_stream> ws_;
  net::steady_timer timer_;
  Server::Impl& server_;
  ConnectionSlot slot_;
  beast::flat_buffer in_;
  std::string out_;
  std::uint64_t seen_ = 0;
  bool closed_ = false;
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, Server::Impl& server)
      : stream_(std::move(socket)), server_(server), slot_(server) {}
  void run() { read(); }

 private:
  void read() {
    parser_.emplace();
    limit_request(*parser_);
    stream_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(server_.options.request_timeout_seconds)));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       if (ec) return self->close();
                       self->req_ = self->parser_->release();
                       self->on_request();
                     });
  }
  void on_request() {
    if (websocket::is_upgrade(req_)) {
      if (auto refusal = server_.refuse_upgrade(req_)) return send(std::move(*refusal));
      stream_.expires_never();
      std::make_shared<WsSession>(stream_.release_socket(), server_, std::move(slot_))
          ->run(std::move(req_));
      return;
    }
    send(server_.handle(req_));
  }
  void send(Response res) {
    auto shared = std::make_shared<Response>(std::move(res));
    http::async_write(stream_, *shared,
                      [self = shared_from_this(), shared](beast::error_code ec, std::size_t) {
                        if (ec || shared->need_eof()) return self->close();
                        self->read();
                      });
  }
  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  beast::tcp_stream stream_;
  Server::Impl& server_;
  ConnectionSlot slot_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  Request req_;
};

/// A connection beyond the limit: a 503 written without waiting (into the new socket's
/// empty send buffer; whatever does not fit is dropped), then closed. Never read from, so it
/// costs the server nothing after this call.
void refuse(tcp::socket& socket, std::size_t limit) {
  const std::string body =
      Server::Impl::error_body("too many open connections to the live page (at most " +
                               std::to_string(limit) + "): close some and try again");
  const std::string busy = fmt::format(
      "HTTP/1.1 503 Service Unavailable\r\nServer: mindgraph-live\r\nContent-Type: "
      "application/json\r\nConnection: close\r\nContent-Length: {}\r\n\r\n{}",
      body.size(), body);
  beast::error_code ec;
  socket.non_blocking(true, ec);
  if (!ec) socket.write_some(net::buffer(busy), ec);
  socket.shutdown(tcp::socket::shutdown_both, ec);
  socket.close(ec);
}

void accept(Server::Impl& impl) {
  impl.acceptor.async_accept(net::make_strand(impl.ioc),
                             [&impl](beast::error_code ec, tcp::socket socket) {
                               if (ec == net::error::operation_aborted) return;
                               if (ec) {
                                 // Out of file descriptors (EMFILE, ENFILE) or memory: accepting
                                 // again at once would spin on the same error. Wait a little; the
                                 // run goes on meanwhile.
                                 impl.accept_pause.expires_after(std::chrono::milliseconds(50));
                                 impl.accept_pause.async_wait([&impl](beast::error_code wait_ec) {
                                   if (!wait_ec) accept(impl);
                                 });
                                 return;
                               }
                               if (impl.open_connections >= impl.options.max_connections) {
                                 ++impl.refused_connections;
                                 refuse(socket, impl.options.max_connections);
                               } else {
                                 std::make_shared<HttpSession>(std::move(socket), impl)->run();
                               }
                               accept(impl);
                             });
}

}  // namespace

Server::Server(Source& source, ServerOptions options)
    : impl_(std::make_unique<Impl>(source, std::move(options))) {
  Impl& s = *impl_;
  beast::error_code ec;
  const auto address = net::ip::make_address(s.options.host, ec);
  if (ec)
    throw std::runtime_error("--live-host '" + s.options.host +
                             "' is not an IP address (expected e.g. 127.0.0.1 or 0.0.0.0)");
  const tcp::endpoint endpoint{address, s.options.port};
  const auto fail = [&](const char* what) {
    throw std::runtime_error(fmt::format("live: cannot {} {}:{}: {}", what, s.options.host,
                                         s.options.port, ec.message()));
  };
  s.acceptor.open(endpoint.protocol(), ec);
  if (ec) fail("open");
  s.acceptor.set_option(net::socket_base::reuse_address(true), ec);
  s.acceptor.bind(endpoint, ec);
  if (ec) fail("bind");
  s.acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) fail("listen on");
  s.port = s.acceptor.local_endpoint().port();
  accept(s);
  s.thread = std::thread([&s] { s.ioc.run(); });
}

Server::~Server() { stop(); }

void Server::stop() {
  if (!impl_ || !impl_->thread.joinable()) return;
  impl_->ioc.stop();
  impl_->thread.join();
}

std::uint16_t Server::port() const { return impl_->port; }
const std::string& Server::token() const { return impl_->options.token; }
std::string Server::url() const {
  return fmt::format("http://{}:{}/?token={}", impl_->options.host, impl_->port,
                     impl_->options.token);
}

RawRequestOutcome answer_raw_request(Source& source, const ServerOptions& options,
                                     std::string_view bytes) {
  RawRequestOutcome out;
  http::request_parser<http::string_body> parser;
  limit_request(parser);
  parser.eager(true);
  net::const_buffer rest(bytes.data(), bytes.size());
  beast::error_code ec;
  while (!parser.is_done()) {
    const std::size_t used = parser.put(rest, ec);
    rest += used;
    if (ec == http::error::need_more) ec = {};
    if (ec) {
      out.kind = RawRequestOutcome::Kind::malformed;
      out.error = ec.message();
      return out;
    }
    if (used == 0) return out;  // incomplete: the server would wait for more
  }
  const Request req = parser.release();
  RequestHandler handler(source, with_defaults(options));
  std::optional<Response> res;
  if (websocket::is_upgrade(req)) {
    res = handler.refuse_upgrade(req);
    if (!res) {
      out.kind = RawRequestOutcome::Kind::upgraded;
      return out;
    }
  } else {
    res = handler.handle(req);
  }
  std::ostringstream text;
  text << *res;
  out.kind = RawRequestOutcome::Kind::answered;
  out.response = text.str();
  return out;
}

}  // namespace mindgraph::live
