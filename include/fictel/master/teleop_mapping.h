// T_M: maps the handle pose x_M (device frame D) onto the desired replica pose x_d (world W), in
// the two modes of the paper's eq. (1):
//
//   position mode (relative, re-indexed):
//     p_d(t) = p_d(0) + s·R_WD·(p_M(t) − p_M(0))
//     R_d(t) = [R_WD·R_M(t)·R_M(0)ᵀ·R_WDᵀ]·R_d(0)            (R_d(t) = R_d(0) with rotation off)
//   velocity mode (the handle's displacement from the device centre is a rate):
//     p_d(t) = p_d(t−Δt) + Δt·g·R_WD·dead(p_M(t), δ)
//     R_d(t) = exp(Δt·g_r·R_WD·dead(log R_M(t), δ_r))·R_d(t−Δt)
//     dead(v, δ) = v̂·max(0, |v| − δ), each rate norm capped at a maximum speed
//
// "(0)" is the last re-index: engage(), which the master calls when the operator state enters
// Enabled (from Aligning, or from Clutched when the clutch is released), and every online mode
// change. Re-indexing only moves the anchors, never x_d: the replica target does not jump when the
// operator re-grasps or switches mode. While not following (hold()), x_d holds.
//
// One device may drive several arms (link::ArmMask): each driven arm keeps its own x_d and
// receives the same world-frame displacement, applied about its own end-effector. Of the driven
// arms the handle moves those selected (setMovingArms: the operator's console switching the device
// between arms); the others keep their x_d where the handle left them.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include <fictel/link/messages.h>
#include <fictel/math/param_table.h>
#include <fictel/math/se3.h>
#include <fictel/math/status.h>

namespace fictel::master {

struct TeleopMappingParams {
  Quat q_W_D = Quat::Identity();  ///< rotation from the device frame D to the replica world W
  /// Orientation of the replica end-effector relative to the handle when the two are aligned
  /// (R_W_ee = R_WD·R_M·R_handle_ee); used only by alignmentError().
  Quat q_handle_ee = Quat::Identity();
  double translation_scale = 1.0;      ///< s, position mode (> 0; dVRK uses 0.2)
  bool rotation_enabled = true;        ///< off: x_d keeps its orientation in both modes
  double velocity_gain_linear = 2.0;   ///< g [1/s]: replica speed [m/s] per m beyond the deadband
  double velocity_gain_angular = 1.5;  ///< g_r [1/s]: [rad/s] per rad beyond the deadband
  double deadband_linear_m = 0.005;    ///< δ [m] ≥ 0
  double deadband_angular_rad = 0.05;  ///< δ_r [rad] ≥ 0
  double max_speed_linear = 0.25;      ///< cap of the velocity-mode rate [m/s] > 0
  double max_speed_angular = 1.0;      ///< cap of the velocity-mode rate [rad/s] > 0
  double dt = 1e-3;                    ///< Δt [s] > 0

  /// Empty when valid, else a message naming "<prefix>.<field>".
  std::string validate(std::string_view prefix = "mapping") const;
};

/// The mapping's parameters (math/param_table.h); the frames are set by the rig, the period is
/// the master's.
template <class P, class V>
requires params::Describes<P, TeleopMappingParams>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  using params::kOptional;
  using params::kPositive;
  v(p.translation_scale,
    {"translation_scale", "", kPositive, "s: handle displacement → replica displacement"});
  v(p.rotation_enabled, {"rotation_enabled", "", {}, "off: x_d keeps its orientation", kOptional});
  v(p.velocity_gain_linear, {"velocity_gain_linear", "1/s", kNonNegative,
                             "velocity mode: replica speed per m beyond the deadband", kOptional});
  v(p.velocity_gain_angular,
    {"velocity_gain_angular", "1/s", kNonNegative, "the same for rotation", kOptional});
  v(p.deadband_linear_m,
    {"deadband_linear_m", "m", kNonNegative, "velocity mode's deadband", kOptional});
  v(p.deadband_angular_rad,
    {"deadband_angular_rad", "rad", kNonNegative, "its rotation deadband", kOptional});
  v(p.max_speed_linear,
    {"max_speed_linear", "m/s", kPositive, "cap of the velocity-mode rate", kOptional});
  v(p.max_speed_angular,
    {"max_speed_angular", "rad/s", kPositive, "cap of its rotation rate", kOptional});
}

/// The q_handle_ee under which a handle at q_D_handle is aligned with an end-effector at q_W_ee
/// (R_WD·R_handle·R_handle_ee = R_W_ee): e.g. the replica's start orientation and the handle at
/// rest, so that the operator is aligned without turning the handle.
Quat alignedHandleOffset(const Quat& q_W_D, const Quat& q_W_ee,
                         const Quat& q_D_handle = Quat::Identity());

class TeleopMapping {
 public:
  /// Validates and installs (unchanged on error, the message names the field). Keeps x_d and the
  /// mode.
  Status configure(const TeleopMappingParams& params, std::string_view prefix = "mapping");
  /// Seeds x_d of every arm (entries of non-driven arms are kept for the command message) and
  /// stops following. Refuses, changing nothing, a non-finite pose or a zero quaternion.
  Status reset(const std::array<math::Pose, link::kMaxArms>& x_d_W, link::ArmMask driven_arms);

  /// Starts following from the handle's current pose (re-index). x_d does not move here.
  void engage(const math::Pose& handle_D);
  /// Stops following: x_d holds.
  void hold() { following_ = false; }
  /// Online mode change: re-indexes when following, so x_d does not jump.
  void setMode(link::TeleopMode mode, const math::Pose& handle_D);
  /// Online: the handle moves these arms from now on (re-indexed there, so no x_d jumps); the
  /// others hold their x_d. False, changing nothing, unless `arms` is a non-empty subset of the
  /// driven arms.
  bool setMovingArms(link::ArmMask arms, const math::Pose& handle_D);

  /// One tick: moves x_d when following. A non-finite handle state leaves x_d and returns false.
  bool update(const math::Pose& handle_D, const Vec6& twist_D);

  const math::Pose& desired(int arm) const { return x_d_[static_cast<std::size_t>(arm)]; }
  /// Desired twist of the driven arms [v; ω] in W: the mapped handle twist (position mode) or the
  /// rate (velocity mode); zero while not following.
  const Vec6& desiredTwist() const { return twist_d_; }
  /// Velocity-mode rate [m/s; rad/s] in W that the handle pose asks for (deadband, gains, caps).
  Vec6 velocityRate(const math::Pose& handle_D) const;
  /// Angle [rad] between the handle's orientation mapped to W (R_WD·R_M·R_handle_ee) and the
  /// arm's desired orientation. NaN for a non-finite handle.
  double alignmentError(const math::Pose& handle_D, int arm) const;

  bool following() const { return following_; }
  link::TeleopMode mode() const { return mode_; }
  link::ArmMask drivenArms() const { return driven_; }
  link::ArmMask movingArms() const { return moving_; }
  const TeleopMappingParams& params() const { return params_; }
  const Mat3& rotationWD() const { return R_WD_; }

 private:
  void reindex(const math::Pose& handle_D);

  TeleopMappingParams params_{};
  Mat3 R_WD_ = Mat3::Identity();
  link::TeleopMode mode_ = link::TeleopMode::kPosition;
  link::ArmMask driven_ = 0x01;
  link::ArmMask moving_ = 0x01;  // ⊆ driven_
  bool following_ = false;
  std::array<math::Pose, link::kMaxArms> x_d_{};
  std::array<math::Pose, link::kMaxArms> x_d_anchor_{};
  math::Pose handle_anchor_;
  Vec6 twist_d_ = Vec6::Zero();
};

}  // namespace fictel::master
