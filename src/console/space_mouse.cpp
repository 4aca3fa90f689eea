#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <poll.h>
#include <spnav.h>
#include <stdexcept>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <fictel/console/space_mouse.h>

namespace fictel::console {
namespace {

// libspnav holds one connection per process.
std::atomic<bool> g_open{false};

bool canConnect(const std::string& path) {
  sockaddr_un addr{};
  if (path.size() >= sizeof addr.sun_path) return false;
  addr.sun_family = AF_UNIX;
  path.copy(addr.sun_path, sizeof addr.sun_path - 1);
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  if (s < 0) return false;
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  ::close(s);
  return ok;
}

double axis(int count, const SpaceMouseParams& p) {
  const double u = std::clamp(count / p.full_scale, -1.0, 1.0);
  const double a = std::abs(u);
  if (a <= p.deadzone) return 0.0;
  // Rescaled past the dead zone, so a full deflection is still full speed.
  return std::copysign((a - p.deadzone) / (1.0 - p.deadzone), u);
}

}  // namespace

std::string SpaceMouseParams::validate(const std::string& prefix) const {
  if (!(std::isfinite(full_scale) && full_scale > 0.0)) return prefix + ".full_scale must be > 0";
  if (!(deadzone >= 0.0 && deadzone < 1.0)) return prefix + ".deadzone must be in [0, 1)";
  if (!(std::isfinite(release_s) && release_s > 0.0)) return prefix + ".release_s must be > 0";
  return {};
}

ConsoleInput spaceMouseDrive(const std::array<int, 6>& m, const SpaceMouseParams& p) {
  ConsoleInput in;
  in.kind = InputKind::kDrive;
  in.source = kSourceSpaceMouse;
  in.v = {axis(m[2], p), -axis(m[0], p), axis(m[1], p)};
  in.w = {axis(m[5], p), -axis(m[3], p), axis(m[4], p)};
  return in;
}

bool spaceMouseButton(int bnum, bool press, ConsoleInput& out) {
  if (bnum != 0 && bnum != 1) return false;
  out = ConsoleInput{};
  out.kind = InputKind::kButton;
  out.source = kSourceSpaceMouse;
  out.button = bnum == 0 ? ConsoleButton::kClutch : ConsoleButton::kEngage;
  out.on = press;
  return true;
}

SpaceMouse::SpaceMouse(const SpaceMouseParams& params) : params_(params) {
  if (const std::string e = params.validate(); !e.empty()) throw std::invalid_argument(e);
  if (g_open.exchange(true)) throw std::runtime_error("spacemouse: already connected");
  if (!params.socket.empty()) ::setenv("SPNAV_SOCKET", params.socket.c_str(), 1);
  const char* env = std::getenv("SPNAV_SOCKET");
  socket_ = env != nullptr && *env != '\0' ? env : "/var/run/spnav.sock";
  // Probed first: libspnav 1.0 leaks its event queue when spnav_open() finds no daemon.
  if (!canConnect(socket_) || spnav_open() == -1) {
    g_open = false;
    throw std::runtime_error("spacemouse: no spacenavd answers at '" + socket_ +
                             "' (start spacenavd, or name its socket with --spacemouse-socket)");
  }
  reader_ = std::thread([this] { run(); });
}

SpaceMouse::~SpaceMouse() {
  done_ = true;
  reader_.join();
  spnav_close();
  g_open = false;
}

void SpaceMouse::push(const ConsoleInput& in) {
  if (!queue_.push(in)) counters_.dropped.fetch_add(1);
}

void SpaceMouse::run() {
  using Clock = std::chrono::steady_clock;
  bool moving = false;
  Clock::time_point last_motion = Clock::now();
  const auto release = std::chrono::duration<double>(params_.release_s);
  while (!done_.load()) {
    pollfd fd{spnav_fd(), POLLIN, 0};
    const int ready = ::poll(&fd, 1, 20);
    if (ready > 0 && (fd.revents & (POLLHUP | POLLERR)) != 0) break;  // the daemon went away
    spnav_event ev;
    while (ready > 0 && spnav_poll_event(&ev) > 0) {
      if (ev.type == SPNAV_EVENT_MOTION) {
        const ConsoleInput in = spaceMouseDrive(
            {ev.motion.x, ev.motion.y, ev.motion.z, ev.motion.rx, ev.motion.ry, ev.motion.rz},
            params_);
        counters_.motion_events.fetch_add(1);
        last_motion = Clock::now();
        moving = true;
        push(in);
      } else if (ev.type == SPNAV_EVENT_BUTTON) {
        ConsoleInput in;
        counters_.button_events.fetch_add(1);
        if (spaceMouseButton(ev.button.bnum, ev.button.press != 0, in)) push(in);
      }
    }
    if (moving && Clock::now() - last_motion > release) {
      moving = false;
      counters_.releases.fetch_add(1);
      push(spaceMouseDrive({0, 0, 0, 0, 0, 0}, params_));
    }
  }
  // A lost daemon (or the end): the hand stops and lets go of the clutch.
  push(spaceMouseDrive({0, 0, 0, 0, 0, 0}, params_));
  ConsoleInput clutch;
  if (spaceMouseButton(0, false, clutch)) push(clutch);
}

}  // namespace fictel::console
