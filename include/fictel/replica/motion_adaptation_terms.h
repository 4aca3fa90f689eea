// The pieces of one arm's retargeting QP (replica/motion_adaptation.h) that the one-arm MA and the
// two-arm MA (replica/bimanual_motion_adaptation.h) share: the clamped pose error, the arm's cost
// block, its joint step bounds and its static torque allowance. Allocation-free.
#pragma once

#include <cstdint>

#include <fictel/math/se3.h>
#include <fictel/replica/motion_adaptation_params.h>
#include <fictel/replica/motion_adaptation_static_torque.h>
#include <fictel/robot/arm_state.h>

namespace fictel::replica {

/// The target error seen from the adapted pose `x_a`: `error` is target ⊖ x_a, `reference` the
/// target re-projected into the anti-wind-up sphere around x_a; returns that error clamped to
/// the per-QP step (the pose task's right-hand side).
Vec6 clampedPoseError(const MotionAdaptationParams& p, const math::Pose& target,
                      const math::Pose& x_a, math::Pose& reference, Vec6& error);

/// The arm's cost ½xᵀHx + gᵀx in its Δq: the weighted pose task J·Δq ≈ e, the step
/// regularisation, and the posture and static-torque terms through the damped null-space
/// projector of the weighted task (motion_adaptation.h has the formula).
void armCost(const MotionAdaptationParams& p, const Jacobian& jac, const Vec6& e,
             const JointVec& q_a, const JointVec& q_posture, const StaticTorque& st, JointMat& h,
             JointVec& g);

/// Per-joint bounds on Δq: the speed, and a fraction of the way to the limits moved in by the
/// margin (never deeper when already inside the margin band, so Δq = 0 is always allowed).
/// Bit i of the masks: joint i's lower / upper bound is set by its limit, not its speed.
struct JointStepBounds {
  JointVec lb = JointVec::Zero();
  JointVec ub = JointVec::Zero();
  std::uint8_t lower_from_limit = 0;
  std::uint8_t upper_from_limit = 0;
};
void jointStepBounds(const MotionAdaptationParams& p, const robot::JointLimits& limits,
                     const JointVec& step_max, const JointVec& q_a, JointStepBounds& out);

/// The bound on |τ_static| this tick: τ_lim, or the static torque of an over-limit state the MA
/// was handed, shrinking only as the overload is worked off. Stored rather than re-read from τ,
/// it pulls back the O(Δq²) linearisation excess of the last step instead of ratcheting up.
/// `set` false (the first tick after a reset) starts it from `tau`.
void updateTorqueAllowance(const JointVec& tau_limit, const JointVec& tau, bool set,
                           JointVec& allowance);

/// The factor s ∈ (0, 1] that brings the step's linearised tool speed, ‖J_p·Δq‖/dt and
/// ‖J_r·Δq‖/dt, within `max_speed` and `max_angular_speed` (0: unbounded); 1 when it is.
double toolSpeedScale(const Jacobian& jac, const JointVec& dq, double dt, double max_speed,
                      double max_angular_speed);

}  // namespace fictel::replica
