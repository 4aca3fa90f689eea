// FC: the admittance force controller of one arm (the paper's FC block, before the MA).
//
// On the selected translational axes (world frame) a virtual mass–damper is driven by the wrench
// error, and its displacement is added to the operator's desired position:
//   e = clamp(h_d, ±max_force) − f,      f = −h_e (the force the tool exerts on the environment)
//   M·v̇ + D·v = e,   ẋ_a = v,            x_d,FC = x_d + x_a
// so the tool yields until it presses with h_d (the patient leads) while the IC below keeps its
// stiffness and passivity; with the FC off the operator's pose is tracked (the therapist leads).
// In contact with a surface of series stiffness k (the IC's spring and the surface), the force
// error obeys M·ë + D·ė + k·e = 0 for a constant h_d: it converges for any k, M, D > 0, and the
// integral action leaves no steady-state error. Safety: h_d is clipped to max_force (the
// clinician's contact-force limit), |v| ≤ max_speed, |x_a| ≤ max_offset per axis (a lost contact
// moves the target at most that far from the operator's), with anti-windup at the bounds.
// Switching: x_a is continuous across every switch. An axis leaving the FC (or the whole FC off,
// or non-finite inputs) returns its offset to zero with time constant release_time_s, at most at
// max_speed, so turning the FC off at random instants never steps the target.
// Translation only: torque axes (bits 3–5 of the mask) are reported, not tracked.
#pragma once

#include <cstdint>
#include <string_view>

#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::replica {

struct ForceControlParams {
  double mass_kg = 1.0;         ///< M [kg] > 0: virtual mass of the admittance
  double damping_ns_m = 100.0;  ///< D [N·s/m] > 0: sets the response, τ ≈ D/k in contact
  double max_force_n = 40.0;    ///< [N] > 0: |h_d| per axis is clipped to this
  double max_speed_m_s = 0.1;   ///< [m/s] > 0: the offset's rate
  double max_offset_m = 0.05;   ///< [m] > 0: the offset's reach from the operator's pose
  double release_time_s = 0.3;  ///< [s] > 0: offset return when an axis leaves the FC
};

/// Per-tick input: the switch as commanded (link::ForceControlCommand) and the measured wrench.
struct ForceControlInput {
  bool enabled = false;
  std::uint8_t axes = 0;      ///< bit i: axis i of [x y z rx ry rz] (W)
  Vec6 h_d_W = Vec6::Zero();  ///< desired wrench the tool exerts on the environment
  Vec6 h_e_W = Vec6::Zero();  ///< measured wrench of the environment on the tool
};

enum class ForceControlStatus : std::uint8_t {
  kOff,            ///< no axis tracks a force (offsets may still be returning to zero)
  kActive,         ///< at least one axis tracks h_d
  kSaturated,      ///< active, and an offset or rate bound or the force clip is in effect
  kInvalidInput,   ///< non-finite input: no axis tracks, offsets return to zero
  kNotConfigured,  ///< before configure(): zero offset
};

struct ForceControlOutput {
  Vec3 offset_W = Vec3::Zero();       ///< x_a: add to the desired position [m]
  Vec3 velocity_W = Vec3::Zero();     ///< ẋ_a: add to the desired twist [m/s]
  Vec3 force_error_W = Vec3::Zero();  ///< e on the tracked axes [N], zero elsewhere
  ForceControlStatus status = ForceControlStatus::kNotConfigured;
  bool torque_axes_ignored = false;  ///< the mask asked for a torque axis
  bool active() const {
    return status == ForceControlStatus::kActive || status == ForceControlStatus::kSaturated;
  }
};

class ForceControl {
 public:
  /// All fields checked before any is applied; messages name "<prefix>.<field>".
  Status configure(const ForceControlParams& params, double dt,
                   std::string_view prefix = "force_control");
  /// Zero offset and velocity (the target is the operator's pose).
  Status reset();
  /// One tick; no allocation, no throw.
  const ForceControlOutput& update(const ForceControlInput& in) noexcept;

  const ForceControlOutput& output() const { return out_; }
  const ForceControlParams& params() const { return params_; }

 private:
  ForceControlParams params_{};
  double dt_ = 1e-3;
  bool configured_ = false;
  Vec3 x_ = Vec3::Zero(), v_ = Vec3::Zero();
  ForceControlOutput out_{};
};

}  // namespace fictel::replica
