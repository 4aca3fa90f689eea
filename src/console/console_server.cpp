#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/console/asio_beast.h>
#include <fictel/console/console_server.h>
#include <fictel/console/scene_json.h>

namespace fictel::console {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

bool isLoopback(const std::string& address) {
  if (address == "localhost") return true;
  boost::system::error_code ec;
  const asio::ip::address a = asio::ip::make_address(address, ec);
  return !ec && a.is_loopback();
}

namespace {

// The value of `key` in a request target's query ("/ws?token=abc" → "abc"), if present.
std::optional<std::string> queryValue(std::string_view target, std::string_view key) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return std::nullopt;
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    const auto eq = pair.find('=');
    if (pair.substr(0, eq) == key) {
      return std::string(eq == std::string_view::npos ? std::string_view{} : pair.substr(eq + 1));
    }
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return std::nullopt;
}

// Same length and bytes, in time independent of where they differ.
bool sameSecret(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  }
  return diff == 0;
}

std::string readWhole(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in)
    throw ConsoleServerError("web_root: cannot read '" + p.string() +
                             "' (is the console "
                             "page built? scripts/setup.sh bundles it)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct StaticFile {
  std::string content_type;
  std::string body;
};

}  // namespace

class WsSession;

struct ConsoleServer::Impl {
  Impl(ConsoleServer& o, const ConsoleServerOptions& options, std::string scene_text)
      : owner(o), opt(options), scene(std::make_shared<const std::string>(std::move(scene_text))) {}

  void accept();
  void tick();
  void onHttpRequest(tcp::socket socket, http::request<http::string_body> req);
  void onInput(WsSession& from, const std::string& text);
  void onClientGone();
  void closeAll();
  ConsoleServerCounters& counters() { return owner.counters_; }

  ConsoleServer& owner;
  ConsoleServerOptions opt;
  std::shared_ptr<const std::string> scene;
  std::map<std::string, StaticFile> files;
  asio::io_context io{1};
  tcp::acceptor acceptor{io};
  asio::steady_timer timer{io};
  std::vector<std::shared_ptr<WsSession>> sessions;  // the server thread's
  ConsoleFrame frame;                                // the server thread's copy
  std::thread thread;
};

// One page's WebSocket: the scene first, then frames while the previous one has gone; the page's
// messages become inputs for the loop.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket socket, ConsoleServer::Impl& server)
      : ws_(std::move(socket)), server_(server) {}

  void start(http::request<http::string_body> req) {
    req_ = std::move(req);  // kept until the handshake's handler has run
    beast::error_code ignored;
    ws_.next_layer().set_option(asio::socket_base::send_buffer_size(server_.opt.send_buffer_bytes),
                                ignored);
    ws_.read_message_max(4096);
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& res) { res.set(http::field::server, "fictel-console"); }));
    ws_.async_accept(req_, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return self->close();
      self->open_ = true;
      self->server_.sessions.push_back(self);
      ++self->server_.counters().clients_connected;
      ++self->server_.counters().clients_total;
      self->send(self->server_.scene);
      self->read();
    });
  }

  bool open() const { return open_; }
  bool busy() const { return writing_; }
  double sendingFor_s() const {
    return std::chrono::duration<double>(Clock::now() - write_start_).count();
  }

  void send(std::shared_ptr<const std::string> message) {
    if (!open_) return;
    if (writing_) {  // only the error replies queue (one, the newest): frames are skipped instead
      pending_ = std::move(message);
      return;
    }
    writing_ = true;
    write_start_ = Clock::now();
    out_ = std::move(message);
    ws_.text(true);
    ws_.async_write(asio::buffer(*out_),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      self->writing_ = false;
                      self->out_.reset();
                      if (ec) return self->close();
                      if (self->pending_) {
                        auto next = std::move(self->pending_);
                        self->pending_.reset();
                        self->send(std::move(next));
                      }
                    });
  }

  void close() {
    if (open_) {
      --server_.counters().clients_connected;
      server_.onClientGone();
    }
    open_ = false;
    beast::error_code ec;
    ws_.next_layer().shutdown(tcp::socket::shutdown_both, ec);
    ws_.next_layer().close(ec);
  }

 private:
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->close();
      const std::string text = beast::buffers_to_string(self->in_.data());
      self->in_.consume(self->in_.size());
      self->server_.onInput(*self, text);
      self->read();
    });
  }

  websocket::stream<tcp::socket> ws_;
  ConsoleServer::Impl& server_;
  http::request<http::string_body> req_;
  beast::flat_buffer in_;
  std::shared_ptr<const std::string> out_, pending_;
  bool writing_ = false, open_ = false;
  Clock::time_point write_start_{};
};

// One HTTP request (the page's files, or the WebSocket handshake), then the connection closes.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, ConsoleServer::Impl& server)
      : socket_(std::move(socket)), server_(server), deadline_(server.io) {}

  void start() {
    parser_.emplace();
    parser_->header_limit(8192);
    parser_->body_limit(4096);
    // A client that never completes its request is cut after 10 s.
    deadline_.expires_after(std::chrono::seconds(10));
    deadline_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (!ec) {
        beast::error_code ignored;
        self->socket_.close(ignored);
      }
    });
    http::async_read(socket_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       self->deadline_.cancel();
                       if (ec) return;
                       self->server_.onHttpRequest(std::move(self->socket_), parser_release(*self));
                     });
  }

  static http::request<http::string_body> parser_release(HttpSession& s) {
    return s.parser_->release();
  }

 private:
  tcp::socket socket_;
  ConsoleServer::Impl& server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  asio::steady_timer deadline_;
};

namespace {

// Writes one response and closes the connection.
void respond(tcp::socket socket, http::status status, const std::string& content_type,
             std::string body, bool head) {
  struct Writer : std::enable_shared_from_this<Writer> {
    tcp::socket socket;
    http::response<http::string_body> res;
    explicit Writer(tcp::socket s) : socket(std::move(s)) {}
  };
  auto w = std::make_shared<Writer>(std::move(socket));
  w->res.version(11);
  w->res.result(status);
  w->res.set(http::field::server, "fictel-console");
  w->res.set(http::field::content_type, content_type);
  w->res.set(http::field::cache_control, "no-store");
  w->res.set("X-Content-Type-Options", "nosniff");
  w->res.keep_alive(false);
  const std::size_t size = body.size();
  if (!head) w->res.body() = std::move(body);
  w->res.content_length(size);
  http::async_write(w->socket, w->res, [w](beast::error_code, std::size_t) {
    beast::error_code ignored;
    w->socket.shutdown(tcp::socket::shutdown_send, ignored);
  });
}

}  // namespace

void ConsoleServer::Impl::accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec) {
      if (ec == asio::error::operation_aborted || !acceptor.is_open()) return;
    } else {
      std::make_shared<HttpSession>(std::move(socket), *this)->start();
    }
    accept();
  });
}

void ConsoleServer::Impl::onHttpRequest(tcp::socket socket, http::request<http::string_body> req) {
  ++counters().http_requests;
  const std::string target(req.target());
  const std::string path = target.substr(0, target.find('?'));
  const auto refuse = [&](http::status s, const std::string& why) {
    ++counters().http_refused;
    respond(std::move(socket), s, "text/plain; charset=utf-8", why + "\n",
            req.method() == http::verb::head);
  };
  if (!opt.token.empty()) {
    const auto given = queryValue(target, "token");
    if (!given || !sameSecret(*given, opt.token)) {
      return refuse(http::status::forbidden, "this console needs its token: ?token=...");
    }
  }
  if (websocket::is_upgrade(req)) {
    if (path != "/ws") return refuse(http::status::not_found, "no WebSocket at " + path);
    const std::string origin(req[http::field::origin]);
    const std::string host(req[http::field::host]);
    if (!origin.empty() && origin != "http://" + host) {
      return refuse(http::status::forbidden, "origin " + origin + " may not drive this console");
    }
    const auto open = static_cast<std::size_t>(
        std::count_if(sessions.begin(), sessions.end(), [](const auto& s) { return s->open(); }));
    if (open >= opt.max_clients) {
      return refuse(http::status::service_unavailable, "too many consoles connected");
    }
    std::make_shared<WsSession>(std::move(socket), *this)->start(std::move(req));
    return;
  }
  if (req.method() != http::verb::get && req.method() != http::verb::head) {
    return refuse(http::status::method_not_allowed, "GET only");
  }
  const auto it = files.find(path);
  if (it == files.end()) return refuse(http::status::not_found, "not found: " + path);
  respond(std::move(socket), http::status::ok, it->second.content_type, it->second.body,
          req.method() == http::verb::head);
}

void ConsoleServer::Impl::onInput(WsSession& from, const std::string& text) {
  const ParsedInput p = parseConsoleInput(text);
  if (!p.ok) {
    ++counters().inputs_refused;
    from.send(std::make_shared<const std::string>(
        nlohmann::json{{"type", "error"}, {"message", p.error}}.dump()));
    return;
  }
  if (owner.inputs_.push(p.input)) {
    ++counters().inputs;
  } else {
    ++counters().inputs_overflow;
  }
}

// A page that goes away (closed, crashed, dropped) can no longer release a key it held: the hand
// stops where it is (the clutch and every switch stay as they were).
void ConsoleServer::Impl::onClientGone() {
  ConsoleInput stop_driving;
  stop_driving.kind = InputKind::kDrive;
  if (!owner.inputs_.push(stop_driving)) ++counters().inputs_overflow;
}

void ConsoleServer::Impl::tick() {
  timer.expires_after(std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / opt.frame_hz)));
  timer.async_wait([this](beast::error_code ec) {
    if (!ec) tick();
  });
  std::erase_if(sessions, [](const auto& s) { return !s->open(); });
  if (!owner.frames_.take(frame)) return;
  const auto message = std::make_shared<const std::string>(frameJson(frame));
  for (const auto& s : sessions) {
    if (!s->busy()) {
      s->send(message);
      ++counters().frames_sent;
    } else if (s->sendingFor_s() > opt.send_timeout_s) {
      ++counters().clients_dropped;
      s->close();
    } else {
      ++counters().frames_skipped;
    }
  }
}

void ConsoleServer::Impl::closeAll() {
  beast::error_code ec;
  acceptor.close(ec);
  timer.cancel();
  for (const auto& s : sessions) s->close();
  sessions.clear();
}

ConsoleServer::ConsoleServer(const ConsoleServerOptions& options, std::string scene_json)
    : impl_(std::make_unique<Impl>(*this, options, std::move(scene_json))) {
  Impl& s = *impl_;
  if (!(std::isfinite(options.frame_hz) && options.frame_hz > 0.0 && options.frame_hz <= 200.0)) {
    throw ConsoleServerError("frame_hz must be in (0, 200]");
  }
  if (!(std::isfinite(options.send_timeout_s) && options.send_timeout_s > 0.0)) {
    throw ConsoleServerError("send_timeout_s must be > 0");
  }
  if (options.send_buffer_bytes < 4096)
    throw ConsoleServerError("send_buffer_bytes must be ≥ 4096");
  if (options.max_clients == 0) throw ConsoleServerError("max_clients must be ≥ 1");
  if (!isLoopback(options.bind) && options.token.empty()) {
    throw ConsoleServerError("--bind " + options.bind +
                             ": a console on a non-loopback address needs --token");
  }
  s.files["/"] = {"text/html; charset=utf-8", readWhole(options.web_root / "index.html")};
  s.files["/console.js"] = {"text/javascript; charset=utf-8",
                            readWhole(options.web_root / "console.js")};
  s.files["/console.css"] = {"text/css; charset=utf-8",
                             readWhole(options.web_root / "console.css")};

  boost::system::error_code ec;
  const asio::ip::address address =
      asio::ip::make_address(options.bind == "localhost" ? "127.0.0.1" : options.bind, ec);
  if (ec) throw ConsoleServerError("--bind '" + options.bind + "': not an IP address");
  const tcp::endpoint endpoint(address, options.port);
  s.acceptor.open(endpoint.protocol(), ec);
  if (!ec) s.acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) s.acceptor.bind(endpoint, ec);
  if (!ec) s.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw ConsoleServerError("--port " + std::to_string(options.port) + " on " + options.bind +
                             ": " + ec.message());
  }
  port_ = s.acceptor.local_endpoint().port();
  s.accept();
  s.tick();
  s.thread = std::thread([&s] { s.io.run(); });
}

ConsoleServer::~ConsoleServer() {
  Impl& s = *impl_;
  asio::post(s.io, [&s] {
    s.closeAll();
    s.io.stop();
  });
  if (s.thread.joinable()) s.thread.join();
}

std::string ConsoleServer::url() const {
  const std::string& bind = impl_->opt.bind;
  const std::string host = bind.find(':') != std::string::npos ? "[" + bind + "]" : bind;
  std::string u = "http://" + host + ":" + std::to_string(port_) + "/";
  if (!impl_->opt.token.empty()) u += "?token=" + impl_->opt.token;
  return u;
}

}  // namespace fictel::console
