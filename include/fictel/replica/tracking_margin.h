// How close the replica is to a singularity, in the terms of its own motion adaptation: the MA
// takes a damped least-squares step on the pose task, min ½‖W^½(J·Δq − e)‖² + ½μ‖Δq‖², which in
// a task direction of weighted singular value σ (of W^½·J) covers the fraction g = σ²/(σ² + μ)
// of the error it is handed each period dt. Repeated every period, that is a first-order lag of
// time constant τ = −dt / ln(1 − g): ≈ 1 ms in the Panda's ordinary postures (default weights),
// growing without bound into a singularity, where the arm cannot follow the operator however the
// target moves. The console shows τ of the weakest direction, and C_M renders the lag it causes
// as residual range-of-motion feedback once τ passes kSingularityNearLag_s
// (link::kArmSingularityNear).
#pragma once

#include <fictel/math/types.h>
#include <fictel/replica/motion_adaptation_params.h>

namespace fictel::replica {

/// τ beyond which the replica reports kArmSingularityNear [s]: the MA alone then lags the
/// operator by more than the IC's own response in that direction, visibly.
inline constexpr double kSingularityNearLag_s = 0.05;
/// The largest τ reported [s] (g = 0: no motion at all in that direction).
inline constexpr double kMaxTrackingLag_s = 100.0;

struct TrackingMargin {
  double gain = 1.0;   ///< g = σ²/(σ² + μ) of the weakest direction, in [0, 1]
  double sigma = 0.0;  ///< σ, the smallest singular value of W^½·J
  double lag_s = 0.0;  ///< τ = −dt/ln(1 − g) [s], ≤ kMaxTrackingLag_s
  /// That direction as a unit twist in W (position part [m], rotation part [rad], unweighted).
  Vec6 direction = Vec6::Zero();
  bool singularityNear() const { return lag_s > kSingularityNearLag_s; }
};

/// The margin of a 6×7 control-site Jacobian J (rows [linear; angular], world) with the MA's
/// pose-task weights, step weight μ and period. No allocation; a non-finite J gives gain 0.
TrackingMargin trackingMargin(const Jacobian& J, const MotionAdaptationParams& ma);

}  // namespace fictel::replica
