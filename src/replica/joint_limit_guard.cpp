#include <algorithm>
#include <cmath>

#include <fictel/math/param_check.h>
#include <fictel/replica/joint_limit_guard.h>

namespace fictel::replica {

std::string JointLimitGuardParams::validate(const std::string& prefix) const {
  if (std::string err = params::checkDeclared(*this, prefix); !err.empty()) return err;
  for (int i = 0; i < kArmDof; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    if (!(std::isfinite(q_min[i]) && std::isfinite(q_max[i]) && q_max[i] - q_min[i] > 2.0 * zone)) {
      return prefix + ".q_min/q_max" + idx + " must be finite and more than 2·zone apart";
    }
    if (!(std::isfinite(tau_max[i]) && tau_max[i] >= 0.0)) {
      return prefix + ".tau_max" + idx + " must be finite and >= 0";
    }
    if (!(std::isfinite(damping[i]) && damping[i] >= 0.0)) {
      return prefix + ".damping" + idx + " must be finite and >= 0";
    }
  }
  return {};
}

JointVec jointLimitGuardTorque(const JointLimitGuardParams& params, const JointVec& q,
                               const JointVec& qd) {
  JointVec tau = JointVec::Zero();
  for (int i = 0; i < kArmDof; ++i) {
    const double to_min = q[i] - params.q_min[i];
    const double to_max = params.q_max[i] - q[i];
    const bool near_min = to_min < to_max;
    const double d = near_min ? to_min : to_max;
    if (d >= params.zone) continue;
    const double s = std::min(1.0, (params.zone - d) / params.zone);
    const double away = near_min ? 1.0 : -1.0;  // direction of the push
    tau[i] = away * params.tau_max[i] * s * s;
    if (qd[i] * away < 0.0) tau[i] -= params.damping[i] * s * qd[i];  // moving toward the limit
  }
  return tau;
}

}  // namespace fictel::replica
