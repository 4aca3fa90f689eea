// The console's web server over the loopback: the page, the WebSocket's scene → frames → inputs,
// the refusals (path, method, token, origin), and a client that stops reading, which must be
// dropped without stalling the loop's side or the other clients.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/socket.h>
#include <sys/time.h>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fictel/console/asio_beast.h>
#include <fictel/console/console_server.h>

namespace fictel::console {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
namespace fs = std::filesystem;

fs::path webRoot() {
  static const fs::path dir = [] {
    const fs::path d =
        fs::temp_directory_path() / ("fictel_console_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::ofstream(d / "index.html") << "<!doctype html><title>console</title>";
    std::ofstream(d / "console.js") << "console.log('page');";
    std::ofstream(d / "console.css") << "body{}";
    return d;
  }();
  return dir;
}

ConsoleServerOptions options() {
  ConsoleServerOptions o;
  o.port = 0;
  o.web_root = webRoot();
  return o;
}

void receiveTimeout(tcp::socket& s, int seconds) {
  timeval tv{seconds, 0};
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
}

// One HTTP request; returns the status code and fills `body`.
int get(std::uint16_t port, const std::string& target, std::string* body = nullptr,
        http::verb verb = http::verb::get) {
  asio::io_context io;
  tcp::socket s(io);
  s.connect({asio::ip::make_address("127.0.0.1"), port});
  receiveTimeout(s, 5);
  http::request<http::empty_body> req{verb, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  http::write(s, req);
  beast::flat_buffer buf;
  http::response<http::string_body> res;
  http::read(s, buf, res);
  if (body) *body = res.body();
  return res.result_int();
}

struct Client {
  asio::io_context io;
  websocket::stream<tcp::socket> ws{io};
  beast::flat_buffer buf;

  // Connects and shakes hands; `receive_buffer` > 0 shrinks the socket's receive buffer first.
  void open(std::uint16_t port, const std::string& target = "/ws", const std::string& origin = "",
            int receive_buffer = 0) {
    tcp::socket& s = ws.next_layer();
    s.open(tcp::v4());
    if (receive_buffer > 0) s.set_option(asio::socket_base::receive_buffer_size(receive_buffer));
    s.connect({asio::ip::make_address("127.0.0.1"), port});
    receiveTimeout(s, 5);
    const std::string host = "127.0.0.1:" + std::to_string(port);
    ws.set_option(websocket::stream_base::decorator([origin](websocket::request_type& r) {
      if (!origin.empty()) r.set(http::field::origin, origin);
    }));
    ws.handshake(host, target);
  }
  nlohmann::json read() {
    buf.consume(buf.size());
    ws.read(buf);
    return nlohmann::json::parse(beast::buffers_to_string(buf.data()));
  }
  void send(const std::string& text) { ws.write(asio::buffer(text)); }
};

ConsoleFrame frameNumber(std::uint64_t n, int bodies = 3) {
  ConsoleFrame f;
  f.cycle = n;
  f.time_s = 1e-3 * static_cast<double>(n);
  f.body_count = bodies;
  for (int b = 0; b < bodies; ++b)
    f.bodies[static_cast<std::size_t>(b)] = {0.1f * b, 0, 0, 1, 0, 0, 0};
  return f;
}

TEST(ConsoleServer, ServesThePageAndNothingElse) {
  ConsoleServer server(options(), R"({"type":"scene"})");
  std::string body;
  EXPECT_EQ(get(server.port(), "/", &body), 200);
  EXPECT_NE(body.find("<title>console</title>"), std::string::npos);
  EXPECT_EQ(get(server.port(), "/console.js", &body), 200);
  EXPECT_EQ(get(server.port(), "/../../etc/passwd"), 404);
  EXPECT_EQ(get(server.port(), "/index.html.bak"), 404);
  EXPECT_EQ(get(server.port(), "/", nullptr, http::verb::post), 405);
  EXPECT_GE(server.counters().http_refused.load(), 3u);
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/");
}

TEST(ConsoleServer, OffLoopbackItNeedsATokenAndEveryRequestCarriesIt) {
  ConsoleServerOptions o = options();
  o.bind = "0.0.0.0";
  try {
    ConsoleServer refused(o, "{}");
    FAIL() << "a console on every interface without a token";
  } catch (const ConsoleServerError& e) {
    EXPECT_NE(std::string(e.what()).find("--token"), std::string::npos) << e.what();
  }
  o.bind = "127.0.0.1";
  o.token = "s3cret";
  ConsoleServer server(o, R"({"type":"scene"})");
  EXPECT_EQ(get(server.port(), "/"), 403);
  EXPECT_EQ(get(server.port(), "/?token=wrong"), 403);
  EXPECT_EQ(get(server.port(), "/?token=s3cret"), 200);
  Client bad;
  EXPECT_THROW(bad.open(server.port(), "/ws"), beast::system_error);
  Client good;
  good.open(server.port(), "/ws?token=s3cret");
  EXPECT_EQ(good.read()["type"], "scene");
  EXPECT_NE(server.url().find("?token=s3cret"), std::string::npos);
}

TEST(ConsoleServer, RefusesAHandshakeFromAnotherSitesPage) {
  ConsoleServer server(options(), R"({"type":"scene"})");
  Client evil;
  EXPECT_THROW(evil.open(server.port(), "/ws", "http://evil.example"), beast::system_error);
  Client own;
  own.open(server.port(), "/ws", "http://127.0.0.1:" + std::to_string(server.port()));
  EXPECT_EQ(own.read()["type"], "scene");
}

TEST(ConsoleServer, BadOptionsAreRefusedNamingThem) {
  ConsoleServerOptions o = options();
  o.bind = "not-an-address";
  o.token = "t";
  EXPECT_THROW(ConsoleServer(o, "{}"), ConsoleServerError);
  o = options();
  o.frame_hz = 0.0;
  EXPECT_THROW(ConsoleServer(o, "{}"), ConsoleServerError);
  o = options();
  o.web_root = "/nonexistent";
  try {
    ConsoleServer s(o, "{}");
    FAIL();
  } catch (const ConsoleServerError& e) {
    EXPECT_NE(std::string(e.what()).find("web_root"), std::string::npos);
  }
}

TEST(ConsoleServer, SendsTheSceneThenTheNewestFramesAndQueuesTheInputs) {
  ConsoleServer server(options(), R"({"type":"scene","geoms":[]})");
  Client c;
  c.open(server.port());
  EXPECT_EQ(c.read()["type"], "scene");
  for (std::uint64_t n = 1; n <= 5; ++n) server.publish(frameNumber(n));  // only 5 is new
  const nlohmann::json f = c.read();
  EXPECT_EQ(f["type"], "frame");
  EXPECT_EQ(f["cycle"], 5u);
  EXPECT_EQ(f["bodies"].size(), 3u);

  c.send(R"({"type":"drive","v":[0,1,0],"w":[0,0,0]})");
  c.send(R"({"type":"drive","v":[0,7,0],"w":[0,0,0]})");  // out of range: refused, explained
  const nlohmann::json error = c.read();
  EXPECT_EQ(error["type"], "error");
  EXPECT_NE(error["message"].get<std::string>().find("'v[1]'"), std::string::npos);
  ConsoleInput in;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!server.pollInput(in) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(in.kind, InputKind::kDrive);
  EXPECT_DOUBLE_EQ(in.v[1], 1.0);
  EXPECT_FALSE(server.pollInput(in));  // the refused one never reaches the loop
  EXPECT_EQ(server.counters().inputs.load(), 1u);
  EXPECT_EQ(server.counters().inputs_refused.load(), 1u);
}

TEST(ConsoleServer, AClientThatStopsReadingIsDroppedAndNeverStallsTheLoopOrTheOthers) {
  ConsoleServerOptions o = options();
  o.frame_hz = 200.0;
  o.send_timeout_s = 0.5;
  o.send_buffer_bytes = 16 * 1024;
  ConsoleServer server(o, R"({"type":"scene"})");
  Client stalled;  // shakes hands, then never reads again
  stalled.open(server.port(), "/ws", "", 4096);
  Client reader;
  reader.open(server.port());
  ASSERT_EQ(reader.read()["type"], "scene");

  // The loop's side: a frame every 1 ms until the reader has read for 3 s, each large (64 bodies)
  // so that the stalled client's buffers fill within a fraction of a second. (Publishing goes on
  // while the reader reads: a blocking read always has a frame coming.)
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> published{0};
  std::thread loop([&] {
    const auto start = std::chrono::steady_clock::now();
    for (std::uint64_t n = 1; !stop.load(); ++n) {
      server.publish(frameNumber(n, kMaxConsoleBodies));
      published = n;
      std::this_thread::sleep_until(start + std::chrono::milliseconds(n));
    }
  });
  std::uint64_t frames = 0, last_cycle = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (std::chrono::steady_clock::now() < until) {
    const nlohmann::json f = reader.read();
    ASSERT_EQ(f["type"], "frame");
    const auto cycle = f["cycle"].get<std::uint64_t>();
    EXPECT_GT(cycle, last_cycle);
    last_cycle = cycle;
    ++frames;
  }
  stop = true;
  loop.join();
  // 200 Hz for 3 s is 600 frames; the reader keeps getting them while the other is stalled (the
  // bound leaves room for a loaded machine).
  EXPECT_GT(frames, 100u);
  EXPECT_GT(published.load(), 500u);
  EXPECT_EQ(server.counters().clients_dropped.load(), 1u);
  EXPECT_GT(server.counters().frames_skipped.load(), 0u);
  EXPECT_EQ(server.counters().clients_connected.load(), 1u);
}

TEST(ConsoleServer, APageThatGoesAwayStopsTheDrive) {
  ConsoleServer server(options(), R"({"type":"scene"})");
  {
    Client c;
    c.open(server.port());
    ASSERT_EQ(c.read()["type"], "scene");
    c.send(R"({"type":"drive","v":[1,0,0],"w":[0,0,0]})");
    ConsoleInput in;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!server.pollInput(in) && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_DOUBLE_EQ(in.v[0], 1.0);
  }  // the page's connection closes with the key still held
  ConsoleInput in;
  in.v = {9.0, 9.0, 9.0};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!server.pollInput(in) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(in.kind, InputKind::kDrive);
  EXPECT_EQ(in.v, (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_EQ(in.w, (std::array<double, 3>{0.0, 0.0, 0.0}));
}

TEST(ConsoleServer, LoopbackAddresses) {
  EXPECT_TRUE(isLoopback("127.0.0.1"));
  EXPECT_TRUE(isLoopback("127.3.2.1"));
  EXPECT_TRUE(isLoopback("::1"));
  EXPECT_TRUE(isLoopback("localhost"));
  EXPECT_FALSE(isLoopback("0.0.0.0"));
  EXPECT_FALSE(isLoopback("10.1.2.3"));
  EXPECT_FALSE(isLoopback("example.org"));
}

}  // namespace
}  // namespace fictel::console
