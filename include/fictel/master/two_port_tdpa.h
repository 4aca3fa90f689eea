// Master side of the two-port time-domain passivity approach (TDPA) on a position–force channel
// (Ryu, Artigas, Preusche, IEEE T-RO 2010; Artigas et al. 2011), a peer of the local-model
// feedback (REFERENCE §4).
//
// The channel carries the command position one way and the replica's force the other. Each port
// books the power its side actually exchanges:
//   master port: flow v_c = ẋ_d (the command rate, W, replica metres), effort g·f_c: f_c the
//   feedback force the channel would deliver (W, newtons), g = w·K_H·S/s the operator-side gain
//   (freshness weight, haptic gain, force scale over the translation scale), so g·f_c·v_c is the
//   power on the operator's hand. P > 0: the channel does work on the operator (E_out grows);
//   P < 0: the operator does work on the channel (E_in grows). Booking the rendered force and not
//   f_c matters when g < 1: a hand that feels half the force supplies half the energy.
// E_in travels to the replica with every command; the replica's E_in arrives with every feedback.
// The channel is passive when what each port puts out never exceeds what the other port has put
// in, as last heard: E_obs = E_in_remote − E_out ≥ 0. Whenever this tick's output would break
// that, the passivity controller adds a damper β along v_c (impedance type: the force is
// corrected) that dissipates exactly the shortfall, g·β·|v_c|²Δt = −E_obs, clipped to
// max_damping (counted; only then may E_obs dip below 0).
//
// Energy exchanged as cumulative totals is robust to loss and reordering (the latest total wins)
// and to any delay. update() never allocates and never throws.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::master {

struct TwoPortTdpaParams {
  /// [N·s/m] > 0, in channel (replica) units. The added force β·v never exceeds the part of f_c
  /// along v_c, so the bound only matters against chatter at very low speeds.
  double max_damping = 1e6;

  std::string validate(std::string_view prefix = "two_port_tdpa") const;
};

class TwoPortTdpaMaster {
 public:
  Status configure(const TwoPortTdpaParams& params, double dt,
                   std::string_view prefix = "two_port_tdpa");
  void reset();
  /// The corrected force [N] for the force f_c the channel would deliver and the command rate
  /// v_c [m/s] (both W), rendered at the operator-side gain g ≥ 0; remote_in_j: the replica
  /// port's E_in as last received [J].
  Vec3 update(const Vec3& f_c, const Vec3& v_c, double gain, double remote_in_j);

  double energyIn() const { return in_j_; }    ///< E_in of this port [J], sent to the replica
  double energyOut() const { return out_j_; }  ///< E_out of this port [J]
  /// E_in_remote − E_out after the last tick [J]: ≥ 0 unless the damper clip bound.
  double observedEnergy() const { return remote_in_j_ - out_j_; }
  double lowestObservedEnergy() const { return lowest_; }
  std::uint64_t clippedTicks() const { return clipped_; }
  double dissipated() const { return dissipated_j_; }  ///< energy the damper took out [J]

 private:
  TwoPortTdpaParams params_{};
  double dt_ = 1e-3;
  double in_j_ = 0.0, out_j_ = 0.0, remote_in_j_ = 0.0, lowest_ = 0.0, dissipated_j_ = 0.0;
  std::uint64_t clipped_ = 0;
};

}  // namespace fictel::master
