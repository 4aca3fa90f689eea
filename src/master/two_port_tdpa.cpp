#include <algorithm>
#include <cmath>

#include <fictel/master/two_port_tdpa.h>
#include <fictel/math/param_check.h>

namespace fictel::master {

std::string TwoPortTdpaParams::validate(std::string_view prefix) const {
  return params::checkFields(prefix, {{"max_damping", max_damping, true}});
}

Status TwoPortTdpaMaster::configure(const TwoPortTdpaParams& params, double dt,
                                    std::string_view prefix) {
  if (auto e = params.validate(prefix); !e.empty()) return Status::fromMessage(e);
  if (auto e = params::checkNonNegative(prefix, "dt", dt, true); !e.empty()) {
    return Status::fromMessage(e);
  }
  params_ = params;
  dt_ = dt;
  reset();
  return {};
}

void TwoPortTdpaMaster::reset() {
  in_j_ = out_j_ = remote_in_j_ = lowest_ = dissipated_j_ = 0.0;
  clipped_ = 0;
}

Vec3 TwoPortTdpaMaster::update(const Vec3& f_c, const Vec3& v_c, double gain, double remote_in_j) {
  if (!f_c.allFinite() || !v_c.allFinite() || !(gain >= 0.0) || !std::isfinite(gain)) {
    return Vec3::Zero();
  }
  // Totals only grow; an older (reordered) or bad total changes nothing.
  if (std::isfinite(remote_in_j)) remote_in_j_ = std::max(remote_in_j_, remote_in_j);
  Vec3 f = f_c;
  double p = gain * f.dot(v_c);  // power the channel delivers to the operator's hand
  const double v2 = gain * v_c.squaredNorm();
  const double shortfall = out_j_ + std::max(0.0, p) * dt_ - remote_in_j_;
  if (shortfall > 0.0 && p > 0.0 && v2 > 0.0) {
    // Only this tick's output can be withheld: damp just enough of it (never past zero output).
    double beta = std::min(shortfall, p * dt_) / (v2 * dt_);
    if (beta > params_.max_damping) {
      beta = params_.max_damping;
      ++clipped_;
    }
    f -= beta * v_c;
    dissipated_j_ += beta * v2 * dt_;
    p = gain * f.dot(v_c);
  }
  if (p > 0.0) {
    out_j_ += p * dt_;
  } else {
    in_j_ -= p * dt_;
  }
  lowest_ = std::min(lowest_, observedEnergy());
  return f;
}

}  // namespace fictel::master
