// Last stage before the robot: keeps every torque command inside what the Panda accepts in torque
// mode (|τ| ≤ τ_max, |dτ/dt| ≤ 1000 Nm/s, starting from τ = 0). A command the robot would refuse
// stops the arm, so the shaper, not the robot, is where limits are enforced.
#pragma once

#include <string>

#include <fictel/math/param_table.h>
#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::replica {

struct TorqueShaperParams {
  JointVec tau_max = JointVec::Constant(12.0);  ///< [Nm] per joint
  double tau_rate_max = 990.0;  ///< [Nm/s]; below the robot's 1000 so rounding never trips it
  double dt = 1e-3;             ///< [s] control period
  std::string validate(const std::string& prefix) const;
};

struct TorqueShaperStatus {
  bool saturated = false;     ///< some joint was clipped to τ_max this cycle
  bool rate_limited = false;  ///< some joint was slowed by the rate limit this cycle
  bool non_finite = false;    ///< the input had NaN/Inf; the previous command was kept
};

class TorqueShaper {
 public:
  /// Validates and installs the limits (docs/contract.md); `prefix` is the configuration path
  /// of the parameters (the IC's are "interaction.torque").
  Status configure(const TorqueShaperParams& params, const std::string& prefix = "torque_shaper");
  /// The command the shaper starts from (τ = 0 at activation, as the robot requires).
  void reset(const JointVec& tau_start = JointVec::Zero());
  /// Shapes the desired torques into the next command. Never returns NaN.
  const JointVec& update(const JointVec& tau_desired, TorqueShaperStatus& status);
  const JointVec& last() const { return tau_; }

 private:
  TorqueShaperParams params_;
  double max_step_ = 0.0;  // [Nm] per cycle
  JointVec tau_ = JointVec::Zero();
};

/// The torque shaper's parameters (math/param_table.h); the period is the controller's.
template <class P, class V>
requires params::Describes<P, TorqueShaperParams>
void describeParams(P& p, V& v) {
  v(p.tau_max, {"max", "Nm", params::kPositive, "|τ| per joint is clipped to this"});
  v(p.tau_rate_max,
    {"rate_max", "Nm/s", params::kPositive, "|dτ/dt| bound, under the robot's 1000 Nm/s reflex"});
}

}  // namespace fictel::replica
