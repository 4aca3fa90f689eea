#include <algorithm>
#include <cmath>

#include <fictel/math/param_check.h>
#include <fictel/math/se3.h>
#include <fictel/replica/two_port_tdpa.h>

namespace fictel::replica {

std::string TwoPortTdpaReplicaParams::validate(std::string_view prefix) const {
  return params::checkFields(
      prefix, {{"drift_time_s", drift_time_s, true}, {"drift_rate_max", drift_rate_max, true}});
}

Status TwoPortTdpaReplica::configure(const TwoPortTdpaReplicaParams& params, double dt,
                                     std::string_view prefix) {
  if (auto e = params.validate(prefix); !e.empty()) return Status::fromMessage(e);
  if (auto e = params::checkNonNegative(prefix, "dt", dt, true); !e.empty()) {
    return Status::fromMessage(e);
  }
  params_ = params;
  dt_ = dt;
  reset(Vec3::Zero());
  return {};
}

void TwoPortTdpaReplica::reset(const Vec3& x0) {
  x_prime_ = x_received_ = x0.allFinite() ? x0 : Vec3::Zero();
  in_j_ = out_j_ = remote_in_j_ = lowest_ = 0.0;
}

Vec3 TwoPortTdpaReplica::update(const Vec3& x_d, const Vec3& f_r, double remote_in_j) {
  if (std::isfinite(remote_in_j)) remote_in_j_ = std::max(remote_in_j_, remote_in_j);
  if (!x_d.allFinite() || !f_r.allFinite()) return x_prime_;  // hold the last safe command
  // The step asked for: the received command's own step plus a bounded return of the drift.
  const Vec3 drift_back =
      math::clampNorm((x_received_ - x_prime_) / params_.drift_time_s, params_.drift_rate_max);
  Vec3 v = (x_d - x_received_) / dt_ + drift_back;
  x_received_ = x_d;
  double p = f_r.dot(v);  // power into the environment side
  const double f2 = f_r.squaredNorm();
  const double shortfall = out_j_ + std::max(0.0, p) * dt_ - remote_in_j_;
  if (shortfall > 0.0 && p > 0.0 && f2 > 0.0) {
    // Withhold just the part of the step along f_r that would overdraw the ledger.
    const double alpha = std::min(shortfall, p * dt_) / (f2 * dt_);
    v -= alpha * f_r;
    p = f_r.dot(v);
  }
  if (p > 0.0) {
    out_j_ += p * dt_;
  } else {
    in_j_ -= p * dt_;
  }
  x_prime_ += v * dt_;
  lowest_ = std::min(lowest_, observedEnergy());
  return x_prime_;
}

}  // namespace fictel::replica
