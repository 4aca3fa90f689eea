#include <cmath>

#include <fictel/sim/tactile_dome.h>

namespace fictel::sim {

double TactileDomeParams::stiffness() const {
  return 4.0 / 3.0 * modulus_pa * std::sqrt(radius_m);
}

std::string TactileDomeParams::validate(const std::string& prefix) const {
  return params::checkDeclared(*this, prefix);
}

double domeNormalForce(const TactileDomeParams& p, double depth, double rate) {
  if (!(depth > 0.0)) return 0.0;
  // Hunt–Crossley: the damping vanishes with the contact, and a fast release never pulls.
  return std::max(0.0, p.stiffness() * depth * std::sqrt(depth) * (1.0 + p.damping_s_m * rate));
}

TactileReading::TactileReading(const TactileDomeParams& params, std::uint64_t seed)
    : params_(params), rng_(seed) {}

const Vec3& TactileReading::update(double t, double depth, const Vec3& normal,
                                   const Vec3& shear) noexcept {
  if (t + 1e-12 < next_frame_) return force_;  // between camera frames the reading holds
  // The camera keeps its own clock: frames every 1/rate on average, whatever the caller's step.
  next_frame_ += 1.0 / params_.frame_rate_hz;
  if (next_frame_ <= t) next_frame_ = t + 1.0 / params_.frame_rate_hz;
  const double gain = 1.0 + params_.scale_error;
  const double seen_depth = depth + params_.depth_noise_m * unit_(rng_);
  Vec3 seen_shear = shear;
  for (int i = 0; i < 3; ++i) seen_shear[i] += params_.shear_noise_m * unit_(rng_);
  // The pins move only while touched: out of contact the software reads zero (as thresholded).
  if (!(depth > 0.0)) {
    force_.setZero();
    return force_;
  }
  seen_shear -= seen_shear.dot(normal) * normal;  // the shear it resolves lies in the skin
  const double d = std::max(0.0, seen_depth);
  force_ = gain * (params_.stiffness() * d * std::sqrt(d) * normal +
                   params_.shear_stiffness_n_m * seen_shear);
  return force_;
}

}  // namespace fictel::sim
