// FC: the admittance force controller of one arm (the paper's FC block, before the MA).
//
// On the selected translational axes (world frame) a virtual mass–damper is driven by the wrench
// error, and its displacement is added to an anchor of the operator's desired position:
//   e = clamp(h_d, ±max_force) − f,      f = −h_e (the force the tool exerts on the environment)
//   M·v̇ + D·v = e,   ẋ_a = v,            x_d,FC = anchor + x_a
// so the tool yields until it presses with h_d (the patient leads) while the IC below keeps its
// stiffness and passivity; with the FC off the operator's pose is tracked (the therapist leads).
//
// Force loop. In contact with a surface of series stiffness k_s (the IC's spring and the
// surface) the force error obeys M·ë + D·ė + k_s·e = 0 for a constant h_d: it converges for any
// k_s, M, D > 0, with no steady-state error (the admittance integrates e). Its rate is k_s/D, and
// k_s ranges over decades: the FIC profile steepens 40× past its linear range (20 kN/m above 10 N
// with the replica's gains), where a fixed D = 100 N·s/m closes the loop at 200 rad/s, far beyond
// the wrench estimate's 40 rad/s (a limit cycle between 10 and 22 N was measured), while on gel
// (≈ 500 N/m) in series with that spring k_s is 40 times smaller. So D (and M with it: the second
// pole D/M stays put) is set per axis to k̂_s/ω_c, at least the nominal D, with ω_c the
// contact_bandwidth and k̂_s = k̄·(1 − ρ̂): k̄ bounds the IC spring's stiffness (an input, its
// slope at its current error) and ρ̂ is how much the tool yields when the target moves — the
// regression of the tool's displacement on the target's over the last yield_window (kinematics
// only: no force lag in it). On a rigid face ρ̂ = 0 and k̂_s = k̄; on soft tissue the tool follows
// the target and k̂_s falls to what the surface gives. ρ̂ starts at 0 on each engagement (the slow,
// safe guess), is held while the target is still, and is kept ≤ max_yield. If the loop ran too fast
// the tool could not keep up with the target, ρ̂ would fall and D rise: the estimate slows itself.
//
// The operator's command. The same steep spring turns the operator's every millimetre along a
// force axis into 20 N: the felt force moves the hand, the hand moves the command, the command
// moves the force — a loop through the master the FC cannot outrun (measured: 10–35 N at ≈ 6 Hz
// asking 12 N with K_H 0.5). So on a tracked axis the target holds still against the operator's
// motion and only the admittance moves it, within ±max_offset of the command: beyond that the
// command drags the target (the operator can always pull the tool away, at most max_offset late).
// That is hybrid force/position control: force on the FC's axes, the operator's pose on the others.
//
// Safety: h_d is clipped to max_force (the clinician's contact-force limit), the admittance's
// rate to max_speed, the target to ±max_offset of the operator's command per axis (a lost contact
// moves it at most that far), with anti-windup at the bound. Switching: the target is continuous
// across every switch. An axis leaving the FC (or the whole FC off, or non-finite inputs) returns
// its offset to zero with time constant release_time, at most at release_speed — below the IC's
// rate deadband, so its FIC stays on its profile (a faster retreat enters the convergence phase,
// whose force falls to zero at half the error: a tool held on soft tissue lost contact).
// Translation only: torque axes (bits 3–5 of the mask) are reported, not tracked.
#pragma once

#include <cstdint>
#include <string_view>

#include <fictel/math/param_table.h>
#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::replica {

struct ForceControlParams {
  double mass_kg = 1.0;             ///< M [kg] > 0: nominal virtual mass of the admittance
  double damping_ns_m = 100.0;      ///< D [N·s/m] > 0: nominal damping, the floor of D_i
  double max_force_n = 40.0;        ///< [N] > 0: |h_d| per axis is clipped to this
  double max_speed_m_s = 0.1;       ///< [m/s] > 0: the admittance's rate
  double max_offset_m = 0.05;       ///< [m] > 0: the target's reach from the operator's command
  double release_time_s = 0.3;      ///< [s] > 0: offset return when an axis leaves the FC
  double release_speed_m_s = 0.02;  ///< [m/s] > 0: and its rate bound
  double contact_bandwidth_rad_s = 5.0;  ///< ω_c [rad/s] > 0: D_i = max(D, k̂_s/ω_c)
  double yield_window_s = 0.2;           ///< [s] > 0: the memory of the yield estimate ρ̂
  double max_yield = 0.95;  ///< in (0, 1): ρ̂ ≤ this, k̂_s ≥ (1 − max_yield)·k̄
};

/// The FC's parameters (math/param_table.h). max_offset_m is the safety section's
/// `force_control_reach_m`, and max_force_n is lowered to its contact-force ceiling.
template <class P, class V>
requires params::Describes<P, ForceControlParams>
void describeParams(P& p, V& v) {
  using params::kPositive;
  v(p.mass_kg, {"mass_kg", "kg", kPositive, "M: the admittance's virtual mass"});
  v(p.damping_ns_m, {"damping_ns_m", "Ns/m", kPositive, "D: its damping, the floor of D_i"});
  v(p.max_force_n, {"max_force_n", "N", kPositive, "|h_d| per axis is clipped to this"});
  v(p.max_speed_m_s, {"max_speed_m_s", "m/s", kPositive, "the offset's rate bound"});
  v(p.release_time_s,
    {"release_time_s", "s", kPositive, "an axis leaving the FC returns its offset over this"});
  v(p.release_speed_m_s,
    {"release_speed_m_s", "m/s", kPositive, "and at most this fast (under the FIC's deadband)"});
  v(p.contact_bandwidth_rad_s, {"contact_bandwidth_rad_s", "rad/s", kPositive,
                                "ω_c: D_i = max(D, k̂_s/ω_c) keeps the force loop at ω_c"});
  v(p.yield_window_s,
    {"yield_window_s", "s", kPositive, "memory of ρ̂, how far the tool yields as it moves"});
  v(p.max_yield, {"max_yield", "", params::kOpenUnitInterval, "ρ̂ ≤ this: k̂_s ≥ (1 − max_yield)·k̄"});
}

/// Per-tick input: the switch as commanded (link::ForceControlCommand), the operator's desired
/// motion and the measured wrench.
struct ForceControlInput {
  bool enabled = false;
  std::uint8_t axes = 0;      ///< bit i: axis i of [x y z rx ry rz] (W)
  Vec6 h_d_W = Vec6::Zero();  ///< desired wrench the tool exerts on the environment
  Vec6 h_e_W = Vec6::Zero();  ///< measured wrench of the environment on the tool
  Vec3 p_d_W = Vec3::Zero();  ///< the operator's desired position [m] (before the FC)
  Vec3 v_d_W = Vec3::Zero();  ///< its desired velocity [m/s]
  /// k̄ [N/m] per axis: an upper bound of the stiffness a move of the target meets (the IC
  /// spring's, FicSpring3::stiffnessBound); 0 = unknown (the nominal D alone).
  Vec3 stiffness_W = Vec3::Zero();
  Vec3 tool_W = Vec3::Zero();  ///< the tool's measured position [m] (for the yield estimate)
};

enum class ForceControlStatus : std::uint8_t {
  kOff,            ///< no axis tracks a force (offsets may still be returning to zero)
  kActive,         ///< at least one axis tracks h_d
  kSaturated,      ///< active, and an offset or rate bound or the force clip is in effect
  kInvalidInput,   ///< non-finite input: no axis tracks, offsets return to zero
  kNotConfigured,  ///< before configure(): zero offset
};

struct ForceControlOutput {
  Vec3 offset_W = Vec3::Zero();       ///< target − p_d: add to the desired position [m]
  Vec3 velocity_W = Vec3::Zero();     ///< its rate: add to the desired velocity [m/s]
  Vec3 force_error_W = Vec3::Zero();  ///< e on the tracked axes [N], zero elsewhere
  Vec3 damping_W = Vec3::Zero();      ///< the admittance's D per axis this tick [N·s/m]
  Vec3 yield_W = Vec3::Zero();        ///< ρ̂ per axis: tool displacement per target displacement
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
  Vec3 x_ = Vec3::Zero();        // the offset of the target from the operator's command
  Vec3 v_ = Vec3::Zero();        // the admittance's velocity
  Vec3 rate_ = Vec3::Zero();     // the offset's rate
  Vec3 damping_ = Vec3::Zero();  // D per axis at the last tick
  // Yield regression per axis: Σλᵏ·Δtool·Δtarget and Σλᵏ·Δtarget², the target and tool last tick.
  Vec3 yield_num_ = Vec3::Zero(), yield_den_ = Vec3::Zero(), yield_ = Vec3::Zero();
  Vec3 target_prev_ = Vec3::Zero(), target_step_ = Vec3::Zero(), tool_prev_ = Vec3::Zero();
  Vec3 p_d_prev_ = Vec3::Zero();   // p_d at the last tick
  std::uint8_t tracked_axes_ = 0;  // the axes tracked at the last tick
  bool primed_ = false;            // target_prev_ and tool_prev_ hold a tick
  ForceControlOutput out_{};
};

}  // namespace fictel::replica
