// A 3Dconnexion space mouse as a haptic-device backend of the console (it renders no force: the
// page draws the felt force). libspnav talks to the spacenavd daemon over its UNIX socket
// ($SPNAV_SOCKET, else /var/run/spnav.sock); a thread of this class waits on that socket and turns
// each motion event into a drive and each button into the clutch or the engage gesture, handed to
// the 1 kHz loop through a lock-free queue (the loop never waits on the device). The drive is
// summed with the page's (ConsoleInput::source).
//
// Axes: spacenavd reports x right, y up, z away from the user (left-handed, the cap's frame);
// the operator faces the device's +x, so the drive in D is v = (z, −x, y), ω = (rz, −rx, ry),
// each over the full-scale count, with a dead zone. Buttons: 0 held = clutch, 1 = engage.
// A cap left alone makes spacenavd fall silent rather than always send a zero: with no motion
// event for `release_s` the drive returns to zero, so a lost event never leaves the hand moving.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include <fictel/console/console_input.h>
#include <fictel/console/spsc_queue.h>

namespace fictel::console {

struct SpaceMouseParams {
  double full_scale = 350.0;  ///< the count of a full deflection (SpaceNavigator: ≈ 350) > 0
  double deadzone = 0.05;     ///< of full scale, [0, 1): smaller deflections drive nothing
  double release_s = 0.2;     ///< [s] > 0 without a motion event: the drive is zero
  std::string socket;         ///< spacenavd's socket; empty: $SPNAV_SOCKET or libspnav's default

  /// Empty when valid, else a message naming "<prefix>.<field>".
  std::string validate(const std::string& prefix = "spacemouse") const;
};

/// One motion event [x y z rx ry rz] (spacenavd counts) as a drive of the console (source
/// kSourceSpaceMouse), each component in [−1, 1].
ConsoleInput spaceMouseDrive(const std::array<int, 6>& motion, const SpaceMouseParams& p);
/// A button event: 0 → the clutch (held while pressed), 1 → engage, others → false (ignored).
bool spaceMouseButton(int bnum, bool press, ConsoleInput& out);

struct SpaceMouseCounters {
  std::atomic<std::uint64_t> motion_events{0};
  std::atomic<std::uint64_t> button_events{0};
  std::atomic<std::uint64_t> releases{0};  ///< drives zeroed by the release timeout
  std::atomic<std::uint64_t> dropped{0};   ///< the loop's queue was full
};

/// The connection to spacenavd (libspnav keeps one per process: a second instance throws).
class SpaceMouse {
 public:
  /// Connects; throws std::runtime_error naming the socket when no daemon answers there.
  explicit SpaceMouse(const SpaceMouseParams& params);
  ~SpaceMouse();
  SpaceMouse(const SpaceMouse&) = delete;
  SpaceMouse& operator=(const SpaceMouse&) = delete;

  /// The loop's side: the next input, if any. Never blocks, never allocates.
  bool pop(ConsoleInput& out) { return queue_.pop(out); }
  const SpaceMouseCounters& counters() const { return counters_; }
  const std::string& socketPath() const { return socket_; }

 private:
  void run();
  void push(const ConsoleInput& in);

  SpaceMouseParams params_;
  std::string socket_;
  SpscQueue<ConsoleInput, 1024> queue_;
  SpaceMouseCounters counters_;
  std::atomic<bool> done_{false};
  std::thread reader_;
};

}  // namespace fictel::console
