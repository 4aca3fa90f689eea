// How much of the replica's feedback the operator feels:
//   K_H(grasp): the haptic gain of the paper, set online with the grasp DoF,
//     K_H = k_h_max · clamp((g − g0)/(g1 − g0), 0, 1)^γ   (monotone non-decreasing in g)
//     or a fixed value when the grasp is not used for it;
//   w(age): the freshness weight of a feedback message of age a,
//     w = 1 for a ≤ T,  ½·(1 + cos(π·(a − T)/F)) for T < a < T + F,  0 beyond (and for NaN):
//     a stale message fades out smoothly (C¹) instead of holding an old force, and a fresh one
//     fades back in along the same curve.
#pragma once

#include <string>
#include <string_view>

#include <fictel/math/param_table.h>

namespace fictel::master {

struct HapticGainParams {
  bool from_grasp = true;      ///< false: K_H = fixed
  double grasp_at_zero = 0.1;  ///< g0: K_H = 0 at or below this grasp, in [0, 1)
  double grasp_at_full = 0.9;  ///< g1: K_H = k_h_max at or above, in (g0, 1]
  double exponent = 1.0;       ///< γ > 0: < 1 rises early, > 1 late
  double k_h_max = 1.0;        ///< in (0, 1]
  double fixed = 0.5;          ///< K_H when !from_grasp, in [0, 1]

  /// Empty when valid, else a message naming "<prefix>.<field>".
  std::string validate(std::string_view prefix = "haptic_gain") const;
};

/// K_H's parameters (math/param_table.h); grasp_at_full > grasp_at_zero is validate()'s.
template <class P, class V>
requires params::Describes<P, HapticGainParams>
void describeParams(P& p, V& v) {
  using params::kOptional;
  v(p.from_grasp, {"from_grasp", "", {}, "K_H from the grasp DoF (off: fixed)", kOptional});
  v(p.fixed, {"fixed", "", params::kUnitInterval, "K_H when not from the grasp", kOptional});
  v(p.grasp_at_zero,
    {"grasp_at_zero", "", {0.0, 1.0, false, true}, "K_H = 0 at or below this grasp", kOptional});
  v(p.grasp_at_full,
    {"grasp_at_full", "", params::kFraction, "K_H = k_h_max at or above this grasp", kOptional});
  v(p.exponent,
    {"exponent", "", params::kPositive, "the curve: < 1 rises early, > 1 late", kOptional});
  v(p.k_h_max, {"k_h_max", "", params::kFraction, "the largest K_H", kOptional});
}

/// K_H ∈ [0, k_h_max] (or `fixed`). A non-finite grasp gives 0.
double hapticGain(const HapticGainParams& params, double grasp);

struct FeedbackFadeParams {
  double timeout_s = 0.25;  ///< T [s] > 0: full weight up to this age
  double fade_s = 0.25;     ///< F [s] > 0: from full weight to zero over this time

  std::string validate(std::string_view prefix = "fade") const;
};

/// w(age) ∈ [0, 1], non-increasing in age; a negative age counts as 0, NaN as stale.
double feedbackWeight(const FeedbackFadeParams& params, double age_s);

}  // namespace fictel::master
