// Generalized-momentum observer (De Luca & Mattone, ICRA 2003; Haddadin et al., T-RO 2017): the
// external joint torque from the measured joint torques τ_J (link side, after the gearbox
// friction, as a Panda's joint torque sensors give them), q, q̇ and the controller's own model,
// without acceleration and without inverting M. With p = M(q)q̇ and Ṁ = C + Cᵀ,
//   ṗ = τ_J − β(q, q̇) + τ_ext,   β = g + Cq̇ − Ṁq̇   (= g − Cᵀq̇),
// and the residual r = K_O·(p − ∫(τ_J − β + r)dt) obeys ṙ = K_O(τ_ext − r): a first-order
// low-pass of τ_ext with bandwidth K_O [rad/s] per joint. Ṁ is the change of M over the last
// period (M depends on q only, which is not noisy).
//
// The noise of q̇ enters r unfiltered, as K_O·M·n (white, up to the 500 Hz Nyquist band: 0.35 N
// rms at the tool for σ 0.002 rad/s and K_O = 40), while τ_J's noise is low-passed by the
// observer itself. A first-order low-pass K_F on r (filter_gain) cuts that white part by
// √(K_F·dt/2) for a small loss of bandwidth: τ_ext → estimate is then second order,
// K_O K_F / ((s + K_O)(s + K_F)); K_O = K_F = 60 s⁻¹ puts its −3 dB at 0.64·60 rad/s = 6.1 Hz.
//
// What the model gets wrong (masses, CoMs: g, M, C; sensor offsets) appears in r as well. A tare
// (startTare(), at rest and free, as a user zeroes the estimate before contact) averages r over
// tare_window_s and subtracts it from then on; the constant part of the error goes, what changes
// with the configuration and the motion stays (docs/wrench_sensing.md measures it).
//
// update() never allocates, never throws and reads no clock (docs/contract.md).
#pragma once

#include <string>
#include <string_view>

#include <fictel/math/param_table.h>
#include <fictel/math/status.h>
#include <fictel/math/types.h>
#include <fictel/robot/arm_data.h>

namespace fictel::replica {

struct MomentumObserverParams {
  double gain = 60.0;          ///< K_O [1/s] > 0, every joint; K_O·dt < 1
  double filter_gain = 60.0;   ///< K_F [1/s] ≥ 0 of the low-pass on r (0: none)
  double tare_window_s = 0.2;  ///< [s] > 0, the tare averages the residual this long

  std::string validate(std::string_view prefix = "wrench_observer") const;
};

/// The observer's parameters (math/param_table.h).
template <class P, class V>
requires params::Describes<P, MomentumObserverParams>
void describeParams(P& p, V& v) {
  v(p.gain, {"gain", "1/s", params::kPositive, "K_O: the observer's first-order pole"});
  v(p.filter_gain,
    {"filter_gain", "1/s", params::kNonNegative, "K_F: a low-pass on its residual (0: none)"});
  v(p.tare_window_s,
    {"tare_window_s", "s", params::kPositive, "a tare averages the estimate at rest this long"});
}

class MomentumObserver {
 public:
  /// Validates everything, then applies (docs/contract.md); dt [s] is the update period.
  Status configure(const MomentumObserverParams& params, double dt,
                   std::string_view prefix = "wrench_observer");
  /// Starts from the measured state, `data` computed at it: the residual starts at the static
  /// estimate β(q, q̇) − τ_J (no start transient), untared. Refuses a non-finite state.
  Status reset(const robot::ArmData& data, const robot::ArmState& state);
  /// One period; `data` is the model computed at (state.q, state.qd). Returns the tared
  /// external torque [Nm]. A non-finite state is skipped (the last estimate is kept and
  /// counted); before a successful reset it returns zero.
  const JointVec& update(const robot::ArmData& data, const robot::ArmState& state) noexcept;

  /// Zeroes the estimate now and refines the offset as the mean residual over the next
  /// tare_window_s (the arm at rest and free meanwhile). No allocation.
  void startTare() noexcept;
  bool taring() const { return tare_left_ > 0; }

  const JointVec& externalTorque() const { return tau_ext_; }  ///< tared [Nm]
  const JointVec& residual() const { return r_f_; }            ///< untared, filtered r [Nm]
  const JointVec& tareOffset() const { return offset_; }       ///< [Nm]
  long rejectedUpdates() const { return rejected_; }
  bool active() const { return reset_; }
  const MomentumObserverParams& params() const { return params_; }

 private:
  MomentumObserverParams params_;
  double dt_ = 1e-3;
  int tare_samples_ = 200;
  bool configured_ = false, reset_ = false;
  double filter_alpha_ = 1.0;  // 1 − exp(−K_F·dt), 1 without a filter
  JointVec r_ = JointVec::Zero(), r_f_ = JointVec::Zero(), tau_ext_ = JointVec::Zero(),
           offset_ = JointVec::Zero();
  JointVec p_hat_ = JointVec::Zero();  // ∫(τ_J − β + r)dt, from p(0) − r(0)/K_O
  JointMat mass_prev_ = JointMat::Zero();
  JointVec bias_prev_ = JointVec::Zero();
  JointVec tare_sum_ = JointVec::Zero();
  int tare_count_ = 0, tare_left_ = 0;
  long rejected_ = 0;
};

}  // namespace fictel::replica
