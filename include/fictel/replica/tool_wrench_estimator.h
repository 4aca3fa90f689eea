// The wrench the environment applies at the tool, estimated from the joint torques as the
// paper's Panda did (it had no F/T sensor): the momentum observer's external joint torque
// τ_ext (momentum_observer.h) mapped through a damped pseudo-inverse of Jᵀ at a site,
//   h_e = (J Jᵀ + λ²I)⁻¹ J τ_ext,
// the least-squares wrench at the site that explains τ_ext (7 joints, 6 unknowns), with λ
// bounding it near singular configurations. [f; m] in the world frame, the moment about the
// site point, the same convention as the flange F/T sensor (robot::ArmState::wrench_flange).
// A contact away from the site is reported as the wrench at the site that would cause the
// same joint torques. update() never allocates, never throws and reads no clock.
#pragma once

#include <string>
#include <string_view>

#include <fictel/replica/momentum_observer.h>
#include <fictel/robot/arm_model.h>

namespace fictel::replica {

struct ToolWrenchParams {
  MomentumObserverParams observer;
  double jacobian_damping = 0.005;  ///< λ ≥ 0 of the damped pseudo-inverse [m, or 1 for moments]
  std::string site = "ee";          ///< the site the wrench acts at (the IC's control site)

  std::string validate(std::string_view prefix = "wrench_observer") const;
};

/// The estimator's parameters: the observer's and λ, in one section (math/param_table.h); the
/// site is the IC's control site.
template <class P, class V>
requires params::Describes<P, ToolWrenchParams>
void describeParams(P& p, V& v) {
  describeParams(p.observer, v);
  v(p.jacobian_damping, {"jacobian_damping", "", params::kNonNegative,
                         "λ of h_e = (J Jᵀ + λ²I)⁻¹ J τ_ext at the control site"});
}

class ToolWrenchEstimator {
 public:
  /// Validates everything and resolves the site in `model`, then applies.
  Status configure(const ToolWrenchParams& params, const robot::ArmModel& model, double dt,
                   std::string_view prefix = "wrench_observer");
  /// Starts from the measured state, `data` computed at it (the observer's reset; untared).
  Status reset(const robot::ArmData& data, const robot::ArmState& state);
  /// One period; `data` is the model computed at (state.q, state.qd). Returns h_e [N, Nm].
  const Vec6& update(const robot::ArmData& data, const robot::ArmState& state) noexcept;

  /// Zeroes the estimate and re-averages its offset over the tare window (at rest, free).
  void startTare() noexcept;
  bool taring() const { return observer_.taring(); }

  const Vec6& wrench() const { return wrench_; }
  const MomentumObserver& observer() const { return observer_; }
  const ToolWrenchParams& params() const { return params_; }

 private:
  void mapToSite(const robot::ArmData& data) noexcept;

  ToolWrenchParams params_;
  MomentumObserver observer_;
  int site_ = -1;
  Jacobian jac_ = Jacobian::Zero();
  Vec6 wrench_ = Vec6::Zero();
};

}  // namespace fictel::replica
