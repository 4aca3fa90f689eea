// Parameters of the motion adaptation (MA, replica/motion_adaptation.h): the weights, clamps and
// safety fractions of its one-QP-per-tick retargeting. Defaults follow SEIKO (Rouxel et al., TMECH
// 2022; REFERENCE.md §3) at the Panda's 1 kHz.
#pragma once

#include <string>

#include <fictel/math/param_table.h>
#include <fictel/math/types.h>
#include <fictel/replica/workspace_envelope.h>
#include <fictel/robot/arm_state.h>

namespace fictel::replica {

struct MotionAdaptationParams {
  double dt = 1e-3;                    ///< [s] control period (one QP per period)
  std::string control_site = "ee";     ///< frame whose pose is adapted (the IC's control site)
  std::string flange_site = "flange";  ///< frame a declared payload is given in

  // Cost: ½ Σ w‖A·Δq − b‖², all soft.
  double position_weight = 1000.0;  ///< pose task, linear rows [1/m²]
  double rotation_weight = 100.0;   ///< pose task, angular rows [1/rad²]
  double position_clamp = 0.01;     ///< [m] largest position error handed to one QP
  double rotation_clamp = 0.01;     ///< [rad] largest rotation error handed to one QP
  double posture_weight = 2.5;      ///< Δq ≈ clamp(q_posture − q)
  double posture_clamp = 0.1;       ///< [rad] per joint
  /// ‖Δq‖² weight, ≈ 1e4·dt: Levenberg–Marquardt damping of singular directions, keeps H > 0.
  double step_weight = 10.0;
  double torque_weight = 1e-4;  ///< ‖τ_static‖² [1/Nm²]: prefers postures that hold loads cheaply
  /// μ of the damped null-space projector applied to the posture and torque terms (0: no
  /// projection, plain weighted sum as in SEIKO). Projected, they cannot pull the adapted pose
  /// off a reachable target; directions where the weighted task is near-singular (σ_w² ≲ μ)
  /// stay open to them.
  double null_space_damping = 0.1;

  // Anti-wind-up: the target is re-projected into this sphere around the current adapted pose
  // (reported as MotionAdaptationOutput::x_reference). With the clamps below the radii, as by
  // default, the QP sees the same clamped error either way; the sphere bounds what a larger clamp
  // passes.
  double reference_radius_position = 0.03;  ///< [m]
  double reference_radius_rotation = 0.2;   ///< [rad]

  // Hard constraints.
  /// Each step may cover at most this fraction of the remaining distance to a joint limit.
  double joint_limit_fraction = 0.1;
  /// [rad] the adapted joints stay this far inside [q_min, q_max]: the arm that tracks them lags
  /// and may overshoot a little, and the Panda's reflex trips at the limit itself.
  double joint_limit_margin = 0.05;
  double velocity_factor = 0.9;  ///< |Δq| ≤ dt·q̇_max·factor
  double torque_factor = 0.9;    ///< |g(q) + τ_payload(q)| ≤ τ_max·factor, linearised

  /// The safety envelope the adapted pose stays in (hard rows; none by default).
  WorkspaceEnvelope envelope;

  /// Posture reference: the q given to reset() when true, else `q_posture`.
  bool posture_from_reset = true;
  JointVec q_posture = JointVec::Zero();  ///< [rad]

  /// Empty when valid; otherwise a message naming the first bad field.
  std::string validate(const std::string& prefix = "motion_adaptation") const;
};

/// The MA's parameters (math/param_table.h); the period and the sites are the IC's, the envelope
/// is the `safety` section's, the posture reference is the start pose.
template <class P, class V>
requires params::Describes<P, MotionAdaptationParams>
void describeParams(P& p, V& v) {
  using params::kFraction;
  using params::kNonNegative;
  using params::kPositive;
  v(p.position_weight, {"position_weight", "1/m²", kPositive, "the pose task's linear rows"});
  v(p.rotation_weight, {"rotation_weight", "1/rad²", kPositive, "its angular rows"});
  v(p.position_clamp,
    {"position_clamp", "m", kPositive, "the largest position error handed to one QP"});
  v(p.rotation_clamp,
    {"rotation_clamp", "rad", kPositive, "the largest rotation error handed to one QP"});
  v(p.posture_weight, {"posture_weight", "", kNonNegative, "Δq ≈ clamp(q_posture − q)"});
  v(p.posture_clamp, {"posture_clamp", "rad", kPositive, "that clamp, per joint"});
  v(p.step_weight,
    {"step_weight", "", kPositive, "‖Δq‖²: Levenberg–Marquardt damping of singular directions"});
  v(p.torque_weight, {"torque_weight", "1/Nm²", kNonNegative,
                      "‖τ_static‖²: prefers postures that hold loads cheaply"});
  v(p.null_space_damping, {"null_space_damping", "", kNonNegative,
                           "μ of the null-space projector of the posture and torque terms"});
  v(p.reference_radius_position, {"reference_radius_position", "m", kPositive,
                                  "the target is re-projected into this sphere (anti-wind-up)"});
  v(p.reference_radius_rotation,
    {"reference_radius_rotation", "rad", kPositive, "the same for the rotation"});
  v(p.joint_limit_fraction, {"joint_limit_fraction", "", kFraction,
                             "a step covers at most this fraction of the way to a limit"});
  v(p.joint_limit_margin,
    {"joint_limit_margin", "rad", kNonNegative, "the adapted joints stay this far inside"});
  v(p.velocity_factor, {"velocity_factor", "", kFraction, "|Δq| ≤ dt·q̇_max·factor"});
  v(p.torque_factor, {"torque_factor", "", kFraction, "|static torque| ≤ τ_max·factor"});
}

/// Empty when `limits` are usable by the MA with `margin` [rad] inside the position range;
/// otherwise a message naming the first bad field (e.g. "limits.q_max[3] ...").
std::string validateMotionAdaptationLimits(const robot::JointLimits& limits, double margin,
                                           const std::string& prefix = "limits");

}  // namespace fictel::replica
