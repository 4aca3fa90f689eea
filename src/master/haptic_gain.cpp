#include <algorithm>
#include <cmath>
#include <numbers>

#include <fictel/master/haptic_gain.h>
#include <fictel/math/param_check.h>

namespace fictel::master {

std::string HapticGainParams::validate(std::string_view prefix) const {
  using params::fieldMessage;
  if (!std::isfinite(grasp_at_zero) || grasp_at_zero < 0.0 || grasp_at_zero >= 1.0) {
    return fieldMessage(prefix, "grasp_at_zero", grasp_at_zero, "must be in [0, 1)");
  }
  if (!std::isfinite(grasp_at_full) || !(grasp_at_full > grasp_at_zero) || grasp_at_full > 1.0) {
    return fieldMessage(prefix, "grasp_at_full", grasp_at_full, "must be in (grasp_at_zero, 1]");
  }
  if (!std::isfinite(exponent) || !(exponent > 0.0)) {
    return fieldMessage(prefix, "exponent", exponent, "must be finite and positive");
  }
  if (!std::isfinite(k_h_max) || !(k_h_max > 0.0) || k_h_max > 1.0) {
    return fieldMessage(prefix, "k_h_max", k_h_max, "must be in (0, 1]");
  }
  if (!std::isfinite(fixed) || fixed < 0.0 || fixed > 1.0) {
    return fieldMessage(prefix, "fixed", fixed, "must be in [0, 1]");
  }
  return {};
}

double hapticGain(const HapticGainParams& p, double grasp) {
  if (!p.from_grasp) return p.fixed;
  if (!std::isfinite(grasp)) return 0.0;
  const double u =
      std::clamp((grasp - p.grasp_at_zero) / (p.grasp_at_full - p.grasp_at_zero), 0.0, 1.0);
  return p.k_h_max * (p.exponent == 1.0 ? u : std::pow(u, p.exponent));
}

std::string FeedbackFadeParams::validate(std::string_view prefix) const {
  if (auto e = params::checkNonNegative(prefix, "timeout_s", timeout_s, true); !e.empty()) {
    return e;
  }
  return params::checkNonNegative(prefix, "fade_s", fade_s, true);
}

double feedbackWeight(const FeedbackFadeParams& p, double age_s) {
  if (std::isnan(age_s)) return 0.0;
  const double a = std::max(0.0, age_s);
  if (a <= p.timeout_s) return 1.0;
  if (a >= p.timeout_s + p.fade_s) return 0.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * (a - p.timeout_s) / p.fade_s));
}

}  // namespace fictel::master
