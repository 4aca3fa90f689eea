#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fictel/fic/fic_profile.h>
#include <fictel/math/param_check.h>

namespace fictel::fic {
namespace {

// The exponential covers 20 length constants between x̃0 and x̃b (published choice).
constexpr double kDecayLengths = 20.0;
// c = 1 − exp(−20): renormalises the exponential so that F(x̃b) = Fmax exactly.
const double kRenorm = -std::expm1(-kDecayLengths);

using params::fieldMessage;

}  // namespace

std::string FicProfile::validate(std::string_view prefix) const {
  // Each field against its declaration, then the relations between them.
  if (std::string err = params::checkDeclared(*this, prefix); !err.empty()) return err;
  if (!(saturation > linear_limit)) {
    char req[160];
    std::snprintf(req, sizeof req, "must be greater than %.*s.linear_limit (%g)",
                  static_cast<int>(prefix.size()), prefix.data(), linear_limit);
    return fieldMessage(prefix, "saturation", saturation, req);
  }
  const double linear_end_force = k0 * linear_limit;
  if (!(max_force > linear_end_force) || !std::isfinite(linear_end_force)) {
    char req[200];
    std::snprintf(
        req, sizeof req,
        "must be greater than %.*s.stiffness * %.*s.linear_limit (%g), the force at the end "
        "of the linear range",
        static_cast<int>(prefix.size()), prefix.data(), static_cast<int>(prefix.size()),
        prefix.data(), linear_end_force);
    return fieldMessage(prefix, "max_force", max_force, req);
  }
  return {};
}

double FicProfile::force(double e) const {
  const double a = std::abs(e);
  double f;
  if (a < linear_limit) {
    f = k0 * a;
  } else if (a < saturation) {
    const double b = (saturation - linear_limit) / kDecayLengths;
    const double delta_f = max_force - k0 * linear_limit;
    // −expm1(−u) = 1 − exp(−u) without cancellation near x̃0; min() guards the last ulp at x̃b.
    f = std::min(max_force,
                 k0 * linear_limit - delta_f * std::expm1(-(a - linear_limit) / b) / kRenorm);
  } else {
    f = max_force;
  }
  return std::copysign(f, e);
}

double FicProfile::storedEnergy(double e_abs) const {
  const double a = std::abs(e_abs);
  const double f0 = k0 * linear_limit;
  const double u0 = 0.5 * f0 * linear_limit;
  if (a <= linear_limit) return 0.5 * k0 * a * a;
  const double b = (saturation - linear_limit) / kDecayLengths;
  const double delta_f = max_force - f0;
  // ∫0^s (1 − exp(−t/b)) dt = b·(u + expm1(−u)), u = s/b.
  auto exponential_part = [&](double s) {
    const double u = s / b;
    return delta_f / kRenorm * b * (u + std::expm1(-u));
  };
  if (a < saturation) {
    const double s = a - linear_limit;
    return u0 + f0 * s + exponential_part(s);
  }
  const double s_b = saturation - linear_limit;
  return u0 + f0 * s_b + exponential_part(s_b) + max_force * (a - saturation);
}

double FicProfile::stiffness(double e) const {
  const double a = std::abs(e);
  if (a < linear_limit) return k0;
  return force(a) / a;
}

double FicProfile::slope(double e) const {
  const double a = std::abs(e);
  if (a < linear_limit) return k0;
  if (a >= saturation) return 0.0;
  const double b = (saturation - linear_limit) / kDecayLengths;
  const double exp_slope =
      (max_force - k0 * linear_limit) / (b * kRenorm) * std::exp(-(a - linear_limit) / b);
  return a == linear_limit ? std::max(k0, exp_slope) : exp_slope;
}

double FicProfile::maxSlope() const {
  const double b = (saturation - linear_limit) / kDecayLengths;
  return std::max(k0, (max_force - k0 * linear_limit) / (b * kRenorm));
}

}  // namespace fictel::fic
