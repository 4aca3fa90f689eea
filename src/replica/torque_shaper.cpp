#include <cmath>

#include <fictel/math/param_check.h>
#include <fictel/replica/torque_shaper.h>

namespace fictel::replica {

std::string TorqueShaperParams::validate(const std::string& prefix) const {
  if (std::string err = params::checkDeclared(*this, prefix); !err.empty()) return err;
  if (!std::isfinite(dt) || dt <= 0.0) return prefix + ".dt must be finite and > 0";
  return {};
}

Status TorqueShaper::configure(const TorqueShaperParams& params, const std::string& prefix) {
  if (auto err = params.validate(prefix); !err.empty()) return Status::invalid(err);
  params_ = params;
  max_step_ = params.tau_rate_max * params.dt;
  tau_.setZero();
  return {};
}

void TorqueShaper::reset(const JointVec& tau_start) {
  if (tau_start.allFinite()) {
    tau_ = tau_start.cwiseMax(-params_.tau_max).cwiseMin(params_.tau_max);
  } else {
    tau_.setZero();
  }
}

const JointVec& TorqueShaper::update(const JointVec& tau_desired, TorqueShaperStatus& status) {
  status = {};
  if (!tau_desired.allFinite()) {
    status.non_finite = true;
    return tau_;
  }
  for (int i = 0; i < kArmDof; ++i) {
    double target = tau_desired[i];
    if (std::abs(target) > params_.tau_max[i]) {
      target = std::copysign(params_.tau_max[i], target);
      status.saturated = true;
    }
    const double step = target - tau_[i];
    if (std::abs(step) > max_step_) {
      tau_[i] += std::copysign(max_step_, step);
      status.rate_limited = true;
    } else {
      tau_[i] = target;
    }
  }
  return tau_;
}

}  // namespace fictel::replica
