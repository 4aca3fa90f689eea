#include <algorithm>
#include <cmath>

#include <fictel/math/param_check.h>
#include <fictel/replica/momentum_observer.h>

namespace fictel::replica {

std::string MomentumObserverParams::validate(std::string_view prefix) const {
  return params::checkDeclared(*this, prefix);
}

Status MomentumObserver::configure(const MomentumObserverParams& params, double dt,
                                   std::string_view prefix) {
  if (auto e = params.validate(prefix); !e.empty()) return Status::fromMessage(e);
  if (auto e = params::checkNonNegative(prefix, "dt", dt, true); !e.empty()) {
    return Status::fromMessage(e);
  }
  // The discrete residual r_k = (1 − K_O·dt)·r_{k−1} + K_O·dt·τ_ext: monotone for K_O·dt < 1.
  if (!(params.gain * dt < 1.0)) {
    return Status::fromMessage(
        params::fieldMessage(prefix, "gain", params.gain, "times the period must be < 1"));
  }
  params_ = params;
  dt_ = dt;
  filter_alpha_ = params.filter_gain > 0.0 ? 1.0 - std::exp(-params.filter_gain * dt) : 1.0;
  tare_samples_ = std::max(1, static_cast<int>(std::lround(params.tare_window_s / dt)));
  configured_ = true;
  reset_ = false;
  r_.setZero();
  r_f_.setZero();
  tau_ext_.setZero();
  offset_.setZero();
  tare_left_ = 0;
  return {};
}

Status MomentumObserver::reset(const robot::ArmData& data, const robot::ArmState& state) {
  if (!configured_) return Status::invalid("momentum observer: reset before configure");
  if (!state.q.allFinite() || !state.qd.allFinite() || !state.tau_measured.allFinite()) {
    return Status::invalid("momentum observer: the measured state (q, qd, tau) is not finite");
  }
  const JointMat& m = data.massMatrix();
  // At rest ṗ = 0, so τ_ext = β − τ_J: the residual starts where it would settle.
  r_ = data.bias() - state.tau_measured;
  r_f_ = r_;
  p_hat_ = m * state.qd - r_ / params_.gain;
  mass_prev_ = m;
  bias_prev_ = data.bias();
  offset_.setZero();
  tau_ext_ = r_f_;
  tare_left_ = 0;
  rejected_ = 0;
  reset_ = true;
  return {};
}

const JointVec& MomentumObserver::update(const robot::ArmData& data,
                                         const robot::ArmState& state) noexcept {
  if (!reset_) return tau_ext_;
  if (!state.q.allFinite() || !state.qd.allFinite() || !state.tau_measured.allFinite()) {
    ++rejected_;
    return tau_ext_;
  }
  const JointMat& m = data.massMatrix();
  // β = g + Cq̇ − Ṁq̇: the model's bias minus the momentum M's change carries.
  const JointVec beta = bias_prev_ - (m - mass_prev_) * (state.qd / dt_);
  mass_prev_ = m;
  bias_prev_ = data.bias();
  p_hat_ += dt_ * (state.tau_measured - beta + r_);
  r_ = params_.gain * (m * state.qd - p_hat_);
  r_f_ += filter_alpha_ * (r_ - r_f_);
  if (tare_left_ > 0) {
    tare_sum_ += r_f_;
    ++tare_count_;
    --tare_left_;
    offset_ = tare_sum_ / static_cast<double>(tare_count_);
  }
  tau_ext_ = r_f_ - offset_;
  return tau_ext_;
}

void MomentumObserver::startTare() noexcept {
  if (!reset_) return;
  tare_sum_ = r_f_;
  tare_count_ = 1;
  tare_left_ = tare_samples_ - 1;
  offset_ = r_f_;
  tau_ext_.setZero();
}

}  // namespace fictel::replica
