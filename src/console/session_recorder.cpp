#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fictel/console/session_recorder.h>

namespace fictel::console {

RecordedKeyframe KeyframeTrace::keyframe(double t_s, const sim::OperatorIntent& intent,
                                         const scenarios::OperatorControls& controls) {
  RecordedKeyframe k;
  k.time_s = t_s;
  k.x = intent.pose_D.p.x();
  k.y = intent.pose_D.p.y();
  k.z = intent.pose_D.p.z();
  k.grasp = intent.grasp;
  k.buttons = intent.buttons;
  const Quat& q = intent.pose_D.q;
  k.yaw_rad = 2.0 * std::atan2(q.z(), q.w());
  k.controls = controls;
  return k;
}

int KeyframeTrace::observe(double t_s, const sim::OperatorIntent& intent,
                           const scenarios::OperatorControls& controls,
                           std::array<RecordedKeyframe, 2>& out) {
  const Quat& q = intent.pose_D.q;
  if (std::abs(q.x()) > 1e-9 || std::abs(q.y()) > 1e-9) tilt_seen_ = true;
  int n = 0;
  if (!started_) {
    out[n++] = keyframe(t_s, intent, controls);
    started_ = true;
  } else {
    const bool changed = intent.twist_D != prev_.twist_D || intent.grasp != prev_.grasp ||
                         intent.buttons != prev_.buttons || !(controls == prev_controls_);
    const bool moving = intent.twist_D.squaredNorm() > 0.0;
    if (changed) {
      if (!prev_kept_) {  // the end of the last segment
        out[n++] = keyframe(prev_t_, prev_, prev_controls_);
      }
      out[n++] = keyframe(t_s, intent, controls);
    } else if (moving && t_s - last_kept_t_ >= kMaxSpacing_s) {
      out[n++] = keyframe(t_s, intent, controls);
    }
  }
  prev_ = intent;
  prev_controls_ = controls;
  prev_t_ = t_s;
  prev_kept_ = n > 0;
  if (n > 0) last_kept_t_ = t_s;
  return n;
}

int KeyframeTrace::finish(std::array<RecordedKeyframe, 2>& out) {
  if (!started_ || prev_kept_) return 0;
  out[0] = keyframe(prev_t_, prev_, prev_controls_);
  prev_kept_ = true;
  return 1;
}

SessionRecorder::SessionRecorder(const std::string& path, const std::string& scenario)
    : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("--record: cannot write '" + path + "'");
  std::fprintf(file_,
               "# The operator's hand at `fictel console %s`, recorded. Replay it against any\n"
               "# controller or link: fictel run %s --operator-from THIS_FILE [--set ...]\n"
               "# Rows [t s, x, y, z m (device frame), grasp 0..1, buttons, heading rad,\n"
               "# controls, fc N, delay s, loss]: controls bits FC 1, load compensation 2,\n"
               "# postural PD 4, dynamics compensation 8, haptic feedback 16, limit feedback 32,\n"
               "# velocity mode 64, STOP pressed 128, Reset pressed 256 (docs/console.md).\n"
               "teleop:\n  keyframes:\n",
               scenario.c_str(), scenario.c_str());
  std::fflush(file_);
  writer_ = std::thread([this] {
    while (!done_.load()) {
      drain();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    drain();
  });
}

SessionRecorder::~SessionRecorder() {
  if (!finished_) finish(0.0);
}

void SessionRecorder::push(const std::array<RecordedKeyframe, 2>& kfs, int n) {
  for (int i = 0; i < n; ++i) {
    if (!queue_.push(kfs[static_cast<std::size_t>(i)])) lost_.fetch_add(1);
  }
}

void SessionRecorder::record(double t_s, const sim::OperatorIntent& intent,
                             const scenarios::OperatorControls& controls) {
  std::array<RecordedKeyframe, 2> kfs;
  push(kfs, trace_.observe(t_s, intent, controls, kfs));
}

void SessionRecorder::drain() {
  RecordedKeyframe k;
  bool any = false;
  while (queue_.pop(k)) {
    // %.17g: the times and positions read back as the same doubles (the replay is exact).
    const scenarios::OperatorControls& c = k.controls;
    std::fprintf(file_,
                 "    - [%.17g, %.17g, %.17g, %.17g, %.17g, %u, %.17g, %u, %.17g, %.17g, %.17g]\n",
                 k.time_s, k.x, k.y, k.z, k.grasp, k.buttons, k.yaw_rad, c.bits, c.force_target_N,
                 c.delay_s, c.loss);
    written_.fetch_add(1);
    any = true;
  }
  if (any) std::fflush(file_);
}

void SessionRecorder::finish(double t_end_s) {
  if (finished_) return;
  finished_ = true;
  std::array<RecordedKeyframe, 2> kfs;
  push(kfs, trace_.finish(kfs));
  done_ = true;
  writer_.join();
  if (written_.load() > 0 && t_end_s > 0.0) {
    std::fprintf(file_, "  duration: %.17g\n", t_end_s);
  }
  std::fclose(file_);
  file_ = nullptr;
}

}  // namespace fictel::console
