#include <algorithm>
#include <cmath>

#include <fictel/math/param_check.h>
#include <fictel/replica/joint_speed_guard.h>

namespace fictel::replica {

std::string JointSpeedGuardParams::validate(const std::string& prefix) const {
  if (std::string err = params::checkDeclared(*this, prefix); !err.empty()) return err;
  if (!(onset_ratio < full_ratio)) {
    return params::fieldMessage(prefix, "onset_ratio", onset_ratio, "must be below full_ratio");
  }
  for (int i = 0; i < kArmDof; ++i) {
    if (!(std::isfinite(qd_max[i]) && qd_max[i] > 0.0)) {
      return prefix + ".qd_max[" + std::to_string(i) + "] must be finite and > 0";
    }
    if (!(std::isfinite(tau_max[i]) && tau_max[i] >= 0.0)) {
      return prefix + ".tau_max[" + std::to_string(i) + "] must be finite and >= 0";
    }
  }
  return {};
}

JointVec jointSpeedGuardTorque(const JointSpeedGuardParams& params, const JointVec& qd) {
  JointVec tau = JointVec::Zero();
  const double span = params.full_ratio - params.onset_ratio;
  for (int i = 0; i < kArmDof; ++i) {
    const double ratio = std::abs(qd[i]) / params.qd_max[i];
    if (ratio <= params.onset_ratio) continue;
    const double s = std::min(1.0, (ratio - params.onset_ratio) / span);
    tau[i] = -std::copysign(params.tau_max[i] * s * s, qd[i]);
  }
  return tau;
}

}  // namespace fictel::replica
