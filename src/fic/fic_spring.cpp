#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fictel/fic/fic_spring.h>
#include <fictel/math/param_check.h>

namespace fictel::fic {
namespace {

// Below this error norm [m] or [rad] the direction x̂ is meaningless; the force is zero there.
constexpr double kTinyError = 1e-12;

}  // namespace

std::string FicSpringOptions::validate(std::string_view prefix) const {
  if (!std::isfinite(sample_period) || sample_period < 0.0) {
    return params::fieldMessage(prefix, "sample_period", sample_period, "must be finite and >= 0");
  }
  if (!std::isfinite(rate_deadband) || rate_deadband < 0.0) {
    return params::fieldMessage(prefix, "rate_deadband", rate_deadband, "must be finite and >= 0");
  }
  if (form != ConvergenceForm::kEnergy && form != ConvergenceForm::kPaper) {
    return params::fieldMessage(prefix, "form", static_cast<double>(form), "is not a known form");
  }
  return {};
}

Status FicSpring3::configure(const FicProfile& profile, const FicSpringOptions& options,
                             std::string_view prefix) {
  if (std::string err = profile.validate(prefix); !err.empty()) return Status::invalid(err);
  if (std::string err = options.validate(prefix); !err.empty()) return Status::invalid(err);
  if (!configured_) {
    profile_ = profile;
    options_ = options;
    configured_ = true;
    reset();
    return {};
  }
  // Online change: the force held since the last sample was computed with the old law, so the
  // storage is handed over at the next sample, where the old law's storage is known exactly.
  next_profile_ = profile;
  next_options_ = options;
  change_pending_ = true;
  return {};
}

void FicSpring3::reset() {
  if (change_pending_) {
    profile_ = next_profile_;
    options_ = next_options_;
    change_pending_ = false;
  }
  converging_ = false;
  r_ = 0.0;
  x_max_ = 0.0;
  deficit_ = 0.0;
  conv_energy_ = 0.0;
  k_conv_ = 0.0;
}

Vec3 FicSpring3::update(const Vec3& error, const Vec3& error_rate) {
  if (!configured_ || !error.allFinite() || !error_rate.allFinite()) {
    ++faults_;
    return Vec3::Zero();
  }
  const double r = error.norm();
  const double r_dot = r > kTinyError ? error.dot(error_rate) / r : 0.0;  // d|x̃|/dt
  if (change_pending_) handOver(r);

  if (converging_ && r_dot >= -0.5 * options_.rate_deadband) resumeDivergence(r);
  if (!converging_) {
    bool exhausted = false;
    if (deficit_ > 0.0 && r_dot <= 0.0) {
      // Storage at the next sample if |x̃| keeps shrinking: never let a deficit go negative.
      const double r_next = std::max(0.0, r + r_dot * options_.sample_period);
      exhausted = profile_.storedEnergy(r_next) <= deficit_;
    }
    if (r_dot < -options_.rate_deadband || exhausted) {
      enterConvergence(r);
    } else {
      x_max_ = r;
    }
  }
  r_ = r;

  // Energy-consistent force over the hold interval [t_k, t_k + T], whose end x̃₁ = x̃ + T·dx̃/dt
  // is predicted: h = G·(x̃ + x̃₁)/(r + r₁) with G = (Φ(r₁) − Φ(r))/(r₁ − r), Φ the active
  // potential. Then h·(x̃₁ − x̃) = Φ(r₁) − Φ(r) exactly: the held force does the work the storage
  // books, whatever the step (even across the steep exponential), and none on a tangential chord.
  Vec3 e_next = error + options_.sample_period * error_rate;
  // A step predicted to pass the target: the chord's direction (x̃ + x̃₁) would reverse the held
  // force for that tick (a braking force becoming a push). Predict only to the closest approach,
  // where x̃₁·x̃ ≥ 0: the force keeps the law's sign, and the next sample books the rest.
  if (e_next.dot(error) < 0.0) {
    const Vec3 step = options_.sample_period * error_rate;
    e_next = error + std::clamp(-error.dot(step) / step.squaredNorm(), 0.0, 1.0) * step;
  }
  const double r_next = e_next.norm();
  const double r_sum = r + r_next;
  if (r_sum <= kTinyError) return Vec3::Zero();
  return (meanForce(r, r_next) / r_sum) * (error + e_next);
}

void FicSpring3::handOver(double r) {
  // Keep at most the energy held under the old law at this sample: V never rises.
  r_ = r;
  const double held = std::max(0.0, storedEnergy());
  profile_ = next_profile_;
  options_ = next_options_;
  change_pending_ = false;
  converging_ = false;
  x_max_ = r;
  deficit_ = std::max(0.0, profile_.storedEnergy(r) - held);
}

void FicSpring3::enterConvergence(double r) {
  const double held = std::max(0.0, profile_.storedEnergy(r) - deficit_);
  converging_ = true;
  x_max_ = r;
  conv_energy_ = held;
  deficit_ = 0.0;
  if (r <= kTinyError) {
    k_conv_ = 0.0;
    return;
  }
  const double half = 0.5 * r;
  const double k_budget = held / (half * half);  // returns S/2 down to x̃_M/2
  if (options_.form == ConvergenceForm::kEnergy) {
    k_conv_ = k_budget;
  } else {
    // Paper slope, capped so that it returns at most S (= 2·k_budget·half²/2).
    k_conv_ = std::min(2.0 * profile_.force(r) / r, 2.0 * k_budget);
  }
}

void FicSpring3::resumeDivergence(double r) {
  const double half = 0.5 * x_max_;
  const double budget =
      std::max(0.0, conv_energy_ - (lineEnergy(x_max_ - half) - lineEnergy(r - half)));
  converging_ = false;
  x_max_ = r;
  deficit_ = std::max(0.0, profile_.storedEnergy(r) - budget);
}

double FicSpring3::meanForce(double r0, double r1) const {
  const double dr = r1 - r0;
  // Below this relative step the difference quotient loses more digits (~1e-16/1e-7 of Φ/r)
  // than the midpoint value errs (~F''·dr²/24): use the midpoint.
  if (std::abs(dr) <= 1e-7 * (r0 + r1)) {
    const double mid = 0.5 * (r0 + r1);
    return converging_ ? lineForce(mid) : profile_.force(mid);
  }
  const double half = 0.5 * x_max_;
  const double quotient = converging_
                              ? (lineEnergy(r1 - half) - lineEnergy(r0 - half)) / dr
                              : (profile_.storedEnergy(r1) - profile_.storedEnergy(r0)) / dr;
  // A mean of the force, so within ±Fmax but for the rounding of the difference.
  return std::clamp(quotient, -profile_.max_force, profile_.max_force);
}

double FicSpring3::lineForce(double r) const {
  return std::clamp(k_conv_ * (r - 0.5 * x_max_), -profile_.max_force, profile_.max_force);
}

double FicSpring3::lineEnergy(double u) const {
  const double a = std::abs(u);
  const double f_max = profile_.max_force;
  if (k_conv_ * a <= f_max) return 0.5 * k_conv_ * a * a;
  return f_max * a - 0.5 * f_max * f_max / k_conv_;
}

double FicSpring3::storedEnergy() const {
  if (!converging_) return profile_.storedEnergy(r_) - deficit_;
  const double half = 0.5 * x_max_;
  return conv_energy_ - (lineEnergy(x_max_ - half) - lineEnergy(r_ - half));
}

double FicSpring3::stiffnessBound() const {
  // ∂h_i/∂x̃_j = (F/r)(δ_ij − u_i u_j) + F'·u_i u_j with u = x̃/r: a blend of the secant and the
  // slope, so their larger one bounds it. The convergence line has slope K_c (0 where clamped)
  // and secant below K_c.
  if (converging_) return k_conv_;
  return std::max(profile_.slope(r_), profile_.stiffness(r_));
}

double FicSpring3::effectiveStiffness() const {
  return converging_ ? k_conv_ : profile_.stiffness(r_);
}

}  // namespace fictel::fic
