#include <cmath>

#include <fictel/link/wave_receiver.h>

namespace fictel::link {

void WaveReceiver::reset() {
  *this = WaveReceiver{};
}

void WaveReceiver::receive(double send_time_s, const Vec3& integral) {
  if (!std::isfinite(send_time_s) || !integral.allFinite()) return;
  if (!has_reference_) {
    has_reference_ = true;
    last_time_s_ = send_time_s;
    last_integral_ = integral;
    return;
  }
  if (!(send_time_s > last_time_s_)) return;
  pending_ += integral - last_integral_;
  pending_s_ += send_time_s - last_time_s_;
  last_time_s_ = send_time_s;
  last_integral_ = integral;
}

Vec3 WaveReceiver::play(double dt) {
  if (!(dt > 0.0) || !(pending_s_ > 0.0)) return Vec3::Zero();
  Vec3 w;
  if (pending_s_ <= dt + 1e-12) {  // (the remainder of a sum of ticks is not exactly 0)
    // The rest fits in this tick: |ΔW|²/dt ≤ |ΔW|²/pending_s_, still within what was sent.
    w = pending_ / dt;
    pending_.setZero();
    pending_s_ = 0.0;
  } else {
    w = pending_ / pending_s_;
    pending_ -= w * dt;
    pending_s_ -= dt;
  }
  played_energy_ += 0.5 * w.squaredNorm() * dt;
  return w;
}

}  // namespace fictel::link
