// The console's web server: the page (index.html, console.js, console.css) over HTTP and one
// WebSocket per page at /ws, on a thread of its own (Boost.Asio/Beast). The 1 kHz loop never
// waits on it: it publishes frames into a LatestSlot and pops the page's inputs from an SpscQueue.
// Every 1/frame_hz the server takes the newest frame and sends it to each client whose previous
// frame has gone; a client still sending gets none (counted as dropped), so a slow client gets
// fewer frames and never stalls the loop or the other clients. A client whose send has not gone
// for send_timeout_s is dropped.
//
// Security: it binds to 127.0.0.1 unless told otherwise; any other address needs a token, which
// every request must carry (?token=...). A WebSocket handshake whose Origin is not this server's
// own page is refused (a page of another site in the operator's browser cannot drive the robot).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include <fictel/console/console_frame.h>
#include <fictel/console/console_input.h>
#include <fictel/console/latest_slot.h>
#include <fictel/console/spsc_queue.h>

namespace fictel::console {

class ConsoleServerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ConsoleServerOptions {
  std::string bind = "127.0.0.1";  ///< address to listen on
  std::uint16_t port = 8765;       ///< 0: any free port (port() tells which)
  std::string token;               ///< required unless `bind` is a loopback address
  std::filesystem::path web_root;  ///< holds index.html, console.js, console.css
  double frame_hz = 30.0;          ///< frames sent per second, (0, 200]
  double send_timeout_s = 5.0;     ///< a client whose frame has not gone by then is dropped
  std::size_t max_clients = 8;     ///< more WebSocket connections are refused
  /// The kernel's send buffer per WebSocket [bytes]: frames never queue there for long, so a
  /// client gets fresh ones, and a client that stops reading is seen within a few frames.
  int send_buffer_bytes = 64 * 1024;
};

struct ConsoleServerCounters {
  std::atomic<std::uint64_t> clients_connected{0};  ///< WebSocket clients now
  std::atomic<std::uint64_t> clients_total{0};
  std::atomic<std::uint64_t> clients_dropped{0};  ///< closed for a send that did not go
  std::atomic<std::uint64_t> frames_sent{0};      ///< frame messages handed to a client
  std::atomic<std::uint64_t> frames_skipped{0};   ///< not sent: that client was still sending
  std::atomic<std::uint64_t> inputs{0};           ///< page inputs queued for the loop
  std::atomic<std::uint64_t> inputs_refused{0};   ///< malformed (the client is told why)
  std::atomic<std::uint64_t> inputs_overflow{0};  ///< the loop's queue was full
  std::atomic<std::uint64_t> http_requests{0};
  std::atomic<std::uint64_t> http_refused{0};  ///< bad token, origin, path or method
};

/// True for 127.0.0.0/8 and ::1 (and "localhost").
bool isLoopback(const std::string& address);

class ConsoleServer {
 public:
  /// Listens and starts the server thread. `scene_json` is sent to each client first.
  /// Throws ConsoleServerError naming the option (bind, port, token, web_root, frame_hz).
  ConsoleServer(const ConsoleServerOptions& options, std::string scene_json);
  ~ConsoleServer();  ///< closes every connection and joins the thread
  ConsoleServer(const ConsoleServer&) = delete;
  ConsoleServer& operator=(const ConsoleServer&) = delete;

  /// The 1 kHz loop's side: never blocks, never allocates.
  void publish(const ConsoleFrame& f) { frames_.write(f); }
  bool pollInput(ConsoleInput& in) { return inputs_.pop(in); }

  std::uint16_t port() const { return port_; }
  /// http://<bind>:<port>/ (with ?token=... when there is one).
  std::string url() const;
  const ConsoleServerCounters& counters() const { return counters_; }

  struct Impl;  // the Asio side (console_server.cpp)

 private:
  LatestSlot<ConsoleFrame> frames_;
  SpscQueue<ConsoleInput, 1024> inputs_;
  ConsoleServerCounters counters_;
  std::uint16_t port_ = 0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fictel::console
