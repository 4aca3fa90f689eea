// Replica side of wave-variable teleoperation (Niemeyer & Slotine, IJRR 2004), a peer of the
// local-model feedback (REFERENCE §4); master/virtual_feedback.h runs the master side.
//
// The forward wave u_s (the master's u_m, delayed) and the force the replica exerts on its
// environment F_s = −h_e (tared when the channel starts: a constant sensor bias would otherwise
// drive the command at F_bias/b) give the replica's command rate and the returning wave:
//   ẋ_sd = (√(2b)·u_s − F_s)/b,      v_s = u_s − √(2/b)·F_s,
// so the power the channel delivers here, ẋ_sd·F_s, is ½u_s² − ½v_s²: the channel is passive for
// any constant delay, and with the waves sent as running integrals (link/wave_receiver.h) for
// loss, jitter and a 10 Hz return too. The command position integrates ẋ_sd: it drifts from the
// master's (wave reflections, lost intervals) — the method's known price, measured in the
// tracking error. update() never allocates and never throws.
#pragma once

#include <string>
#include <string_view>

#include <fictel/link/wave_receiver.h>
#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::replica {

struct WaveCommandParams {
  double wave_impedance = 40.0;  ///< b [N·s/m] > 0, the same on both sides

  std::string validate(std::string_view prefix = "wave") const;
};

class WaveCommand {
 public:
  Status configure(const WaveCommandParams& params, double dt, std::string_view prefix = "wave");
  /// Starts the channel: command at x0 [m], force reading f_tare [N] taken as zero.
  void reset(const Vec3& x0, const Vec3& f_tare);
  /// One tick. fresh: a new command arrived, with its send time [s] and forward-wave integral;
  /// f_r = −h_e [N] (W). Returns the command position to follow [m].
  Vec3 update(bool fresh, double send_time_s, const Vec3& wave_integral, const Vec3& f_r);

  /// ∫ v_s dt, sent back to the master with every feedback.
  const Vec3& returnIntegral() const { return return_integral_; }
  /// Energy ledgers [J]: ∫½u_s² played in, ∫½v_s² sent back, ∫ẋ_sd·F_s delivered.
  double waveEnergyIn() const { return rx_.playedEnergy(); }
  double waveEnergyOut() const { return energy_back_; }
  double deliveredEnergy() const { return delivered_; }
  const Vec3& command() const { return x_; }

 private:
  WaveCommandParams params_{};
  double dt_ = 1e-3;
  link::WaveReceiver rx_;
  Vec3 x_ = Vec3::Zero(), tare_ = Vec3::Zero(), return_integral_ = Vec3::Zero();
  double energy_back_ = 0.0, delivered_ = 0.0;
};

}  // namespace fictel::replica
