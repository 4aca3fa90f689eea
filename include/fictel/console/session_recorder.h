// Records what the operator's hand did at the console so that the session can be replayed
// against any controller, feedback method or link: `fictel console --record FILE` writes FILE as
// a config overlay of `teleop.keyframes` (+ `teleop.duration`), and
// `fictel run SCENARIO --operator-from FILE` (or `--config FILE`) runs the scenario with it. Each
// keyframe also carries the operator's other controls (scenarios/operator_controls.h: the
// switches, STOP and Reset, the FC's push, the link's delay and loss), kept like the buttons.
//
// The console's intent is piecewise linear in time (a drive is a constant velocity between two
// inputs) with steps of grasp and buttons, and the keyframe script interpolates linearly with
// buttons held from one keyframe to the next: KeyframeTrace keeps the keyframes where the rate,
// the grasp, the buttons or the controls change (the cycle before and the cycle of the change) and
// one every 0.25 s while moving (the orientation is slerped: shorter arcs), so the replayed intent
// equals the recorded one at every cycle. Orientation is kept as a heading about the device's z
// (the keyframes' 7th column); a roll or pitch is not, and is reported.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>

#include <fictel/console/spsc_queue.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/sim/operator_hand.h>

namespace fictel::console {

struct RecordedKeyframe {
  double time_s = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;  ///< intended handle position [m], D
  double grasp = 0.0;
  std::uint32_t buttons = 0;
  double yaw_rad = 0.0;  ///< heading about D's z [rad]
  scenarios::OperatorControls controls;
};

/// Which cycles' intents become keyframes. No allocation.
class KeyframeTrace {
 public:
  static constexpr double kMaxSpacing_s = 0.25;

  /// The intent and controls of the cycle at t_s (a press bit set in the cycle of the press);
  /// returns how many keyframes to keep (0, 1 or 2) in `out`.
  int observe(double t_s, const sim::OperatorIntent& intent,
              const scenarios::OperatorControls& controls, std::array<RecordedKeyframe, 2>& out);
  /// The last cycle's keyframe if it was not kept yet (0 or 1), at the end of the session.
  int finish(std::array<RecordedKeyframe, 2>& out);
  /// Some intent had a roll or pitch, which keyframes cannot hold.
  bool tiltSeen() const { return tilt_seen_; }

 private:
  static RecordedKeyframe keyframe(double t_s, const sim::OperatorIntent& intent,
                                   const scenarios::OperatorControls& controls);

  bool started_ = false, prev_kept_ = false, tilt_seen_ = false;
  double prev_t_ = 0.0, last_kept_t_ = 0.0;
  sim::OperatorIntent prev_{};
  scenarios::OperatorControls prev_controls_{};
};

/// A KeyframeTrace streamed to a file by a thread of its own (every 50 ms, whole lines): the
/// 1 kHz loop only pushes into a lock-free queue.
class SessionRecorder {
 public:
  /// Creates `path` and writes its header. Throws std::runtime_error naming the path.
  SessionRecorder(const std::string& path, const std::string& scenario);
  ~SessionRecorder();  ///< finishes if finish() was not called
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;

  /// The 1 kHz loop's side: never blocks, never allocates.
  void record(double t_s, const sim::OperatorIntent& intent,
              const scenarios::OperatorControls& controls);
  /// Ends the recording at t_end_s: the last keyframe, `duration`, the file closed.
  void finish(double t_end_s);

  const std::string& path() const { return path_; }
  std::uint64_t keyframes() const { return written_.load(); }
  std::uint64_t lost() const { return lost_.load(); }  ///< the queue was full (a stalled disk)
  bool tiltSeen() const { return trace_.tiltSeen(); }

 private:
  void push(const std::array<RecordedKeyframe, 2>& kfs, int n);
  void drain();

  std::string path_;
  std::FILE* file_ = nullptr;
  KeyframeTrace trace_;
  SpscQueue<RecordedKeyframe, 8192> queue_;
  std::atomic<bool> done_{false};
  std::atomic<std::uint64_t> written_{0}, lost_{0};
  std::thread writer_;
  bool finished_ = false;
};

}  // namespace fictel::console
