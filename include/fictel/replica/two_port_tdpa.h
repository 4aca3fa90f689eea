// Replica side of the two-port TDPA on the position–force channel (master/two_port_tdpa.h holds
// the master side and the energy conventions).
//
// Replica port: effort f_r = −h_e, the force the replica exerts on its environment (W), flow
// v = ẋ'_d, the rate of the command the replica's controllers follow. P = f_r·v > 0: the channel
// delivers energy to the environment side (E_out); P < 0: the environment returns energy to the
// channel (E_in, sent to the master with every feedback).
//
// The passivity controller is of admittance type: it shortens the command's step along f_r so
// that E_out never exceeds the master port's E_in as last received. What it withholds becomes a
// drift x'_d − x_d; the command returns to x_d at up to drift_rate_max, over drift_time_s, each
// return step subject to the same energy check (Artigas et al.'s drift compensation, bounded).
// update() never allocates and never throws.
#pragma once

#include <string>
#include <string_view>

#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::replica {

struct TwoPortTdpaReplicaParams {
  double drift_time_s = 0.2;     ///< [s] > 0: time constant of the return to the received command
  double drift_rate_max = 0.05;  ///< [m/s] > 0: its speed limit

  std::string validate(std::string_view prefix = "two_port_tdpa") const;
};

class TwoPortTdpaReplica {
 public:
  Status configure(const TwoPortTdpaReplicaParams& params, double dt,
                   std::string_view prefix = "two_port_tdpa");
  /// Ledgers to zero, command at x0 [m].
  void reset(const Vec3& x0);
  /// The command position to follow [m] for the received one x_d, the force on the environment
  /// f_r = −h_e [N] and the master port's E_in as last received [J] (all W).
  Vec3 update(const Vec3& x_d, const Vec3& f_r, double remote_in_j);

  double energyIn() const { return in_j_; }  ///< E_in of this port [J], sent to the master
  double energyOut() const { return out_j_; }
  /// E_in_remote − E_out after the last tick [J]; never negative.
  double observedEnergy() const { return remote_in_j_ - out_j_; }
  double lowestObservedEnergy() const { return lowest_; }
  Vec3 drift() const { return x_prime_ - x_received_; }  ///< x'_d − x_d [m]

 private:
  TwoPortTdpaReplicaParams params_{};
  double dt_ = 1e-3;
  Vec3 x_prime_ = Vec3::Zero(), x_received_ = Vec3::Zero();
  double in_j_ = 0.0, out_j_ = 0.0, remote_in_j_ = 0.0, lowest_ = 0.0;
};

}  // namespace fictel::replica
