// Plays a wave variable that arrives as a running integral W(t) = ∫ w dt over a link that is
// delayed, lossy, jittery or slower than the control loop (10 Hz feedback, 1 kHz commands).
//
// Wave variables (Niemeyer & Slotine) make a delayed channel passive because the energy a side
// can take out, ∫ ½w² dt, is what the other side put in. Sending samples of w breaks that as soon
// as a sample is held for more than one tick or lost. Sending the integral instead, the receiver
// knows how much wave ΔW arrived over the sender's interval ΔT and plays it back as the constant
// ΔW/ΔT over ΔT of its own ticks: by Cauchy–Schwarz (ΔW)²/ΔT ≤ ∫ w² over that interval, so what
// is played never carries more energy than what was sent. A lost message merges its interval
// with the next; a message that arrives before the previous interval is played merges with it
// (the remainder and the new interval are played as one mean, again bounded); when nothing is
// left to play the wave is zero (a matched, silent end). update() never allocates, never throws.
#pragma once

#include <fictel/math/types.h>

namespace fictel::link {

class WaveReceiver {
 public:
  void reset();
  /// A new message: the sender's time [s] and its running integral. Older or non-finite samples
  /// (reordering, corruption) are ignored; the first one only sets the reference.
  void receive(double send_time_s, const Vec3& integral);
  /// The wave to apply over the next tick of length dt [s] (> 0).
  Vec3 play(double dt);

  /// ∫ ½|w|² dt played so far ([J] for a wave in √W, as u = (b·ẋ + F)/√(2b)).
  double playedEnergy() const { return played_energy_; }
  bool started() const { return has_reference_; }

 private:
  bool has_reference_ = false;
  double last_time_s_ = 0.0;
  Vec3 last_integral_ = Vec3::Zero();
  Vec3 pending_ = Vec3::Zero();  // wave integral still to play
  double pending_s_ = 0.0;       // over this much time
  double played_energy_ = 0.0;
};

}  // namespace fictel::link
