// Model-mediated force feedback: what the master renders from the replica's wrench when the link
// is slow or late.
//
// Direct feedback renders K_H·h_e(t − delay). Held on a stiff surface, that closes a delayed loop
// whose gain is K_H·(dh_e/dx_d)/(hand stiffness): with a stiff replica it exceeds 1 and the tool
// hammers the surface. Here the replica's latest wrench h_0, together with the command x_0 the
// replica was following when it measured h_0 (the echoed send time of the feedback), defines a
// local contact model in command space: a plane with normal n = h_0/|h_0| through
//   p = x_0 + n·|h_0|/k̂,
// (but never beyond the tool's measured position x: a force above k̂·n·(x − x_0) by more than
// bound_margin_n, the sensor's bias and noise, means the replica is past its linear range against
// a stiff surface, whose face is then at x),
// with stiffness k̂, so that the force it predicts for the command the master sends *now* is
//   f(x_d) = k̂·max(0, n·(p − x_d))·n + f_t,     f(x_0) = h_0,
// where across the normal f_t = (I − nnᵀ)·(h_0 + k̂·(x_0 − x_d)) is the same anchored spring
// (friction holding the tool against the replica's lateral stiffness), kept inside the cone
// |f_t| ≤ μ·|f_n| (friction_limit).
// The master renders that model at 1 kHz: the stiffness is felt without delay, and only the
// model's updates travel through the link.
//
// Why it is stable for any delay: write the true steady map as F(x_d) with slope k. The rendered
// force is k̂·(x_0 − x_d) + F(x_0): an instantaneous spring k̂, plus a delayed term of slope k − k̂.
// The delayed loop's gain is K_H·|k − k̂| / (k_hand + K_H·k̂) < 1 whenever k̂ ≥ k/2, for any hand
// stiffness, K_H ∈ [0, 1] and delay. k̂ is therefore set to the replica's command stiffness bound
// (its FIC K0: a stiff surface makes dh_e/dx_d → K0, a soft one less). In steady hold x_d = x_0,
// so the operator feels K_H·h_0 exactly: no transparency is traded in steady state.
//
// The plane is a memory of the surface, as in model-mediated teleoperation: it is created by the
// first contact (|h_0| above contact_full_n), its depth follows every new measurement along the
// held normal (|h_0| > contact_onset_n: the contact force sets it; below: the surface is at or
// beyond x_0, so the plane may only recede to it), its normal follows the force direction while
// in contact, and it is forgotten once the replica's command is more than forget_distance_m
// away from the last contact point (lifted off and moved on), or once the command now is more than
// model_radius_m across the plane from it (the model is local). Updates arriving at the feedback
// rate are low-passed over update_filter_s, so a new message never steps the handle.
#pragma once

#include <string>
#include <string_view>

#include <fictel/math/param_table.h>
#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::master {

struct LocalModelParams {
  double stiffness = 500.0;         ///< k̂ [N/m] > 0, in command (replica) units
  double contact_onset_n = 1.5;     ///< [N] ≥ 0: below this |h_0| the replica is not in contact
  double contact_full_n = 3.0;      ///< [N] > onset: a contact this firm creates the plane
  double update_filter_s = 0.05;    ///< [s] ≥ 0: low-pass of the plane (0: none)
  double forget_distance_m = 0.02;  ///< [m] > 0: the plane is dropped this far from its contact
  double normal_filter_s = 0.5;     ///< [s] ≥ 0: low-pass of the normal (friction tilts h_0)
  double model_radius_m = 0.04;     ///< [m] > 0: the plane is dropped once x_d is this far across
  double friction_limit = 1.0;      ///< ≥ 0: tangential force ≤ this × normal force
  double bound_margin_n = 3.0;  ///< [N] ≥ 0: force beyond k̂·(x − x_0) trusted as sensor bias

  /// Empty when valid, else a message naming "<prefix>.<field>".
  std::string validate(std::string_view prefix = "local_model") const;
};

/// The local contact model's parameters (math/param_table.h); full > onset is validate()'s.
template <class P, class V>
requires params::Describes<P, LocalModelParams>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  using params::kOptional;
  using params::kPositive;
  v(p.stiffness,
    {"stiffness", "N/m", kPositive, "k̂: the replica's command stiffness bound", kOptional});
  v(p.contact_onset_n,
    {"contact_onset_n", "N", kNonNegative, "below this |h_e| no contact", kOptional});
  v(p.contact_full_n,
    {"contact_full_n", "N", kPositive, "a contact this firm creates the plane", kOptional});
  v(p.update_filter_s,
    {"update_filter_s", "s", kNonNegative, "low-pass of the model's updates", kOptional});
  v(p.forget_distance_m, {"forget_distance_m", "m", kPositive,
                          "the plane is dropped this far from its contact", kOptional});
  v(p.normal_filter_s, {"normal_filter_s", "s", kNonNegative, "low-pass of the normal", kOptional});
  v(p.model_radius_m, {"model_radius_m", "m", kPositive,
                       "the plane is dropped once the command is this far across", kOptional});
  v(p.friction_limit, {"friction_limit", "", kNonNegative,
                       "tangential feedback ≤ this × normal feedback", kOptional});
  v(p.bound_margin_n, {"bound_margin_n", "N", kNonNegative,
                       "force beyond k̂·(x − x_0) taken as sensor bias", kOptional});
}

struct LocalModelState {
  Vec3 force_W = Vec3::Zero();  ///< rendered force, world frame, before K_H [N]
  bool has_plane = false;       ///< false: h_0 passes through (direct feedback)
  Vec3 normal_W = Vec3::Zero();
  Vec3 plane_point_W = Vec3::Zero();  ///< p: the plane is {x : n·(x − p) = 0} [m]
  double penetration_m = 0.0;         ///< n·(p − x_d) of the current command [m]
};

class LocalModelFeedback {
 public:
  /// Validates and installs; "" or the message. dt: the master tick [s].
  Status configure(const LocalModelParams& params, double dt,
                   std::string_view prefix = "local_model");
  void reset();
  /// One tick. h_0: the replica's latest force [N] (world); x_meas: where its tool was then;
  /// anchor_valid/x_0: the command it was following; x_d: the command now. All [m] in W. No
  /// allocation, no throw.
  const LocalModelState& update(const Vec3& h_0, const Vec3& x_meas, bool anchor_valid,
                                const Vec3& x_0, const Vec3& x_d);
  const LocalModelState& state() const { return state_; }
  const LocalModelParams& params() const { return params_; }

 private:
  double surfaceDepth(double force, double command_depth) const;

  LocalModelParams params_{};
  double alpha_ = 1.0;
  bool has_plane_ = false;
  Vec3 normal_ = Vec3::Zero();  // unit
  Vec3 point_ = Vec3::Zero();   // a point of the plane, near the contact
  Vec3 offset_ = Vec3::Zero();  // h_0 + k̂·x_0: the anchored spring across the normal
  double alpha_normal_ = 1.0;
  Vec3 contact_point_ = Vec3::Zero();  // the anchor of the last firm contact
  LocalModelState state_{};
};

}  // namespace fictel::master
