// The space mouse backend against a stand-in for spacenavd on a scratch UNIX socket (the daemon's
// protocol v0: 8 int32 per event): motion becomes the console's drive in the device frame, the
// buttons the clutch and the engage gesture, a silent or vanished daemon stops the hand, and the
// page's drive and the space mouse's add up in the operator.
#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <sys/un.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fictel/console/console_operator.h>
#include <fictel/console/space_mouse.h>

namespace fictel::console {
namespace {

using namespace std::chrono_literals;

// Accepts one client, answers its protocol request with version 0, then sends what it is told.
class FakeSpacenavd {
 public:
  FakeSpacenavd()
      : path_((std::filesystem::temp_directory_path() /
               ("fictel_spnav_" + std::to_string(::getpid()) + ".sock"))
                  .string()) {
    std::filesystem::remove(path_);
    listen_ = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    path_.copy(addr.sun_path, sizeof addr.sun_path - 1);
    if (::bind(listen_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::listen(listen_, 1) != 0) {
      throw std::runtime_error("cannot listen at " + path_);
    }
    // The client is the connection that asks for a protocol (a probe connects and hangs up).
    acceptor_ = std::thread([this] {
      for (;;) {
        const int c = ::accept(listen_, nullptr, nullptr);
        if (c < 0) return;
        std::int32_t request = 0;
        if (::read(c, &request, sizeof request) == sizeof request) {
          const std::int32_t version0 = 0x7faa0000;  // the low byte is the protocol version
          (void)::write(c, &version0, sizeof version0);
          client_ = c;
          return;
        }
        ::close(c);
        ++probes_;
      }
    });
  }
  ~FakeSpacenavd() {
    hangUp();
    ::close(listen_);
    std::filesystem::remove(path_);
  }
  const std::string& path() const { return path_; }
  int probes() {
    waitForClient();
    return probes_;
  }
  void waitForClient() {
    if (acceptor_.joinable()) acceptor_.join();
  }
  void send(const std::array<std::int32_t, 8>& event) {
    waitForClient();
    ASSERT_EQ(::write(client_, event.data(), sizeof event), static_cast<ssize_t>(sizeof event));
  }
  void motion(int x, int y, int z, int rx, int ry, int rz) { send({0, x, y, z, rx, ry, rz, 8}); }
  void button(int bnum, bool press) { send({press ? 1 : 2, bnum, 0, 0, 0, 0, 0, 0}); }
  void hangUp() {
    waitForClient();
    if (client_ >= 0) ::close(client_);
    client_ = -1;
  }

 private:
  std::string path_;
  int listen_ = -1, client_ = -1;
  int probes_ = 0;
  std::thread acceptor_;
};

// The next input of the space mouse within `timeout`.
bool next(SpaceMouse& sm, ConsoleInput& in, std::chrono::milliseconds timeout = 2000ms) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (sm.pop(in)) return true;
    std::this_thread::sleep_for(1ms);
  }
  return false;
}

TEST(SpaceMouse, TheCapsAxesMapOntoTheDeviceFrameWithADeadZone) {
  const SpaceMouseParams p;
  const double half = (0.5 - p.deadzone) / (1.0 - p.deadzone);
  // Pushed away (spacenavd +z) is the device's +x; right (+x) is −y; up (+y) is +z.
  ConsoleInput in = spaceMouseDrive({0, 0, 175, 0, 0, 0}, p);
  EXPECT_EQ(in.kind, InputKind::kDrive);
  EXPECT_EQ(in.source, kSourceSpaceMouse);
  EXPECT_NEAR(in.v[0], half, 1e-12);
  in = spaceMouseDrive({350, 700, 0, 0, 0, 0}, p);
  EXPECT_DOUBLE_EQ(in.v[1], -1.0);
  EXPECT_DOUBLE_EQ(in.v[2], 1.0);  // beyond full scale: clamped
  in = spaceMouseDrive({0, 0, 0, -350, 350, 175}, p);
  EXPECT_DOUBLE_EQ(in.w[1], 1.0);                    // rx → −ω_y
  EXPECT_DOUBLE_EQ(in.w[2], 1.0);                    // ry → ω_z
  EXPECT_NEAR(in.w[0], half, 1e-12);                 // rz → ω_x
  in = spaceMouseDrive({10, -10, 15, 5, -5, 0}, p);  // inside the dead zone (17.5 counts)
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(in.v[static_cast<std::size_t>(i)], 0.0);
    EXPECT_EQ(in.w[static_cast<std::size_t>(i)], 0.0);
  }
  ConsoleInput b;
  ASSERT_TRUE(spaceMouseButton(0, true, b));
  EXPECT_EQ(b.button, ConsoleButton::kClutch);
  EXPECT_TRUE(b.on);
  ASSERT_TRUE(spaceMouseButton(1, true, b));
  EXPECT_EQ(b.button, ConsoleButton::kEngage);
  EXPECT_FALSE(spaceMouseButton(2, true, b));
  SpaceMouseParams bad;
  bad.deadzone = 1.0;
  EXPECT_NE(bad.validate().find("spacemouse.deadzone"), std::string::npos);
}

TEST(SpaceMouse, ItsEventsReachTheLoopAndASilentOrLostDaemonStopsTheHand) {
  FakeSpacenavd daemon;
  SpaceMouseParams p;
  p.socket = daemon.path();
  p.release_s = 0.1;
  SpaceMouse sm(p);
  EXPECT_EQ(sm.socketPath(), daemon.path());
  EXPECT_EQ(daemon.probes(), 1) << "probed, then connected";
  EXPECT_THROW(SpaceMouse second(p), std::runtime_error) << "libspnav: one connection a process";

  daemon.motion(0, 0, 350, 0, 0, 0);
  ConsoleInput in;
  ASSERT_TRUE(next(sm, in));
  EXPECT_EQ(in.kind, InputKind::kDrive);
  EXPECT_DOUBLE_EQ(in.v[0], 1.0);
  // No further motion event: after release_s the drive is zero.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(next(sm, in));
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(in.v[0], 0.0);
  EXPECT_GT(waited, 0.05);
  EXPECT_EQ(sm.counters().releases.load(), 1u);

  daemon.button(0, true);
  ASSERT_TRUE(next(sm, in));
  EXPECT_EQ(in.kind, InputKind::kButton);
  EXPECT_EQ(in.button, ConsoleButton::kClutch);
  EXPECT_TRUE(in.on);
  daemon.button(1, true);
  ASSERT_TRUE(next(sm, in));
  EXPECT_EQ(in.button, ConsoleButton::kEngage);
  EXPECT_EQ(sm.counters().button_events.load(), 2u);

  // The daemon goes away while the cap is pushed and the clutch held: the hand stops, lets go.
  daemon.motion(-350, 0, 0, 0, 0, 0);
  ASSERT_TRUE(next(sm, in));
  EXPECT_DOUBLE_EQ(in.v[1], 1.0);
  daemon.hangUp();
  ASSERT_TRUE(next(sm, in));
  EXPECT_EQ(in.kind, InputKind::kDrive);
  EXPECT_EQ(in.v[1], 0.0);
  ASSERT_TRUE(next(sm, in));
  EXPECT_EQ(in.button, ConsoleButton::kClutch);
  EXPECT_FALSE(in.on);
  EXPECT_EQ(sm.counters().dropped.load(), 0u);
}

TEST(SpaceMouse, NoDaemonIsAnErrorNamingTheSocket) {
  if (std::filesystem::exists("/var/run/spnav.sock")) GTEST_SKIP() << "a real spacenavd runs here";
  SpaceMouseParams p;
  p.socket = "/nonexistent/fictel-spnav.sock";
  try {
    SpaceMouse sm(p);
    ADD_FAILURE() << "connected to nothing";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/fictel-spnav.sock"), std::string::npos)
        << e.what();
  }
}

TEST(SpaceMouse, ThePagesDriveAndTheSpaceMousesAddUpInTheOperator) {
  ConsoleOperatorParams p;
  p.workspace_radius_m = 1.0;
  ConsoleOperator op(p);
  ConsoleInput page;
  page.v = {0.5, 0.0, 0.0};
  op.apply(page, 0.0);
  op.apply(spaceMouseDrive({0, 0, 175, 0, 0, 0}, SpaceMouseParams{}), 0.0);  // +x, ≈ 0.47
  for (int k = 0; k < 1000; ++k) (void)op.intent(k * 1e-3, 1e-3);
  const double both = op.intendedPose().p.x();
  EXPECT_NEAR(both, p.speed_linear_m_s * (0.5 + (0.5 - 0.05) / 0.95), 1e-9);
  op.apply(spaceMouseDrive({0, 0, 700, 0, 0, 0}, SpaceMouseParams{}), 1.0);  // the sum clamps
  for (int k = 0; k < 1000; ++k) (void)op.intent(1.0 + k * 1e-3, 1e-3);
  EXPECT_NEAR(op.intendedPose().p.x() - both, p.speed_linear_m_s, 1e-9);
  // The clutch is held while either source holds it.
  ConsoleInput clutch;
  ASSERT_TRUE(spaceMouseButton(0, true, clutch));
  op.apply(clutch, 2.0);
  ConsoleInput page_clutch;
  page_clutch.kind = InputKind::kButton;
  page_clutch.button = ConsoleButton::kClutch;
  page_clutch.on = false;
  op.apply(page_clutch, 2.0);
  EXPECT_TRUE(op.clutchHeld());
  ASSERT_TRUE(spaceMouseButton(0, false, clutch));
  op.apply(clutch, 2.0);
  EXPECT_FALSE(op.clutchHeld());
}

}  // namespace
}  // namespace fictel::console
