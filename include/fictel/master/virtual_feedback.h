// C_M: the haptic feedback wrench rendered on the handle, in the device frame D,
//
//   h_M = sat( w_c·h_centre + h_boundary − D_h·ẋ_M + r·w·(h_limit + K_H·S·R_DW·h_e) )
//
// (a) h_centre: velocity mode only (ramped in and out over centring_ramp_s) — an NLPD (FIC spring
//     + damping, replica/nlpd.h) pulling the handle to the device centre, so the operator feels
//     the rate command. Its Fmax/τmax are lowered to the device limits at configure, so the
//     spring's energy bookkeeping matches what is actually rendered.
// (b) h_boundary: an FIC spring (fic::FicSpring3) on the penetration of the handle beyond
//     boundary_onset_m, pushing it back toward the centre before it meets the mechanical stop.
//     h_limit: the replica's residual range of motion. When the replica reports that it is at its
//     limits, the lag between the pose it was asked for and the pose it reached (lag_p_W,
//     lag_r_W: x_d − x_reached) is rendered through an FIC profile as a resistive force
//     −F(|lag|/s − deadzone)·laĝ (s: the translation scale, so the wall feels the same at any
//     scale), low-passed over replica_limit_filter_s because it arrives at the feedback rate.
//     It is an exogenous bounded force (≤ its Fmax), not a passive element.
// (c) h_e: the replica's measured wrench (environment on the end-effector, W), rotated into D
//     and scaled by K_H (haptic_gain.h) times S = diag(force_scale·I, torque_scale·I). Its force
//     part comes from the source: kSensor, the wrench the replica measured; kReplicaNlpd, the
//     master–replica error as the replica's own NLPD acts on it (mirrored here): x_0 the command
//     the replica was following, x where its tool was (both from one feedback, the echo). While
//     the replica senses a contact (|h_e| ≥ local_model.contact_onset_n) the force is the
//     reaction its spring meets, −F_r(x_0 − x) (in steady contact it balances h_e; an unknown
//     load adds to it); otherwise the lag x_0 − x is rendered as h_limit (b) whether or not the
//     replica flags a limit, so the operator feels what the command does to the replica — a
//     surface, a joint or workspace limit, a load it cannot carry — not only the sensor reading.
//     How that force becomes a force on the handle is the feedback method: kDirect renders it after
//     a first-order filter of h_e_filter_s; kLocalModel renders a contact model anchored at the
//     command the replica followed when it measured h_e (local_model_feedback.h), robust to
//     delay; kTdpa and kTank render the direct force through a passivity layer on the handle port
//     (passivity_layer.h); kTdpaTwoPort through the master side of a two-port TDPA whose other
//     side runs on the replica (two_port_tdpa.h); kWave renders the wave transform of the
//     returning wave (the force that reaches the operator through a passive delayed channel; the
//     operator-side gain w·K_H·S/s must be 1 for the passivity to carry to the hand exactly). The
//     moment part is always direct.
// w is the feedback freshness weight (haptic_gain.h: stale feedback fades to zero), r a ramp
// (haptic_ramp_s) that fades h_limit and h_e in when teleoperation starts and out when it stops.
// sat clips |f| and |τ| to the device limits (counted).
//
// Both FIC springs (centring, boundary) see the mean of the last two handle twists as their error
// rate, so a chatter at the Nyquist rate averages out (see publishedCentringGains()); the NLPD's
// damping uses the measured twist. While the centring weight ramps (mode change), the NLPD books
// the energy of its full output although only w_c of it is rendered; outside the ramps its
// storage is exact, and the closed-loop test checks E_handle + E_hand + V_CM never rises.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fictel/fic/fic_spring.h>
#include <fictel/fic/nlpd.h>
#include <fictel/fic/term_switch.h>
#include <fictel/link/messages.h>
#include <fictel/link/wave_receiver.h>
#include <fictel/master/haptic_device.h>
#include <fictel/master/haptic_gain.h>
#include <fictel/master/local_model_feedback.h>
#include <fictel/master/passivity_layer.h>
#include <fictel/master/two_port_tdpa.h>
#include <fictel/math/param_table.h>
#include <fictel/math/se3.h>
#include <fictel/math/status.h>

namespace fictel::master {

/// Published master centring gains (REFERENCE.md §2): K0 100 N/m, D 2.5 N·s/m, box 0.05 m / 45°,
/// Fmax 17.5 N, τmax 0.3 N·m. The angular K0 and damping are not published: 0.25 N·m/rad and
/// 0.01 N·m·s/rad keep the handle's angular spring well below its 0.2 N·m rendering limit.
///
/// Rate deadbands (ours): an FIC spring's force changes with its phase, and the phase with the
/// sign of d|x̃|/dt. On a light handle sampled at 1 kHz, a force change ΔF reverses the velocity
/// within one tick (Δv = ΔF·T/m), which can lock the spring into a chatter that flips phase every
/// few ticks and drains — and pays out — its storage (seen in the closed-loop test with the
/// replica's default 1e-3 m/s). A deadband above the chatter amplitude of the (two-tick mean)
/// rate, ≈ Fmax·T/(2m) = 12 N·1 ms/(2·0.2 kg) = 0.03 m/s and τmax·T/(2I) = 1 rad/s for a
/// Sigma.7-like handle, keeps such a handle in divergence (a conservative spring, plus damping);
/// the convergence law then acts on deliberate returns faster than that. We use 0.04 m/s, 1 rad/s.
fic::NlpdParams publishedCentringGains();

/// How the replica's force reaches the handle (term (c)).
enum class FeedbackMethod : std::uint8_t {
  kDirect,      ///< K_H·h_e as received (filtered)
  kLocalModel,  ///< K_H·(local contact model of h_e, evaluated at today's command)
  kTdpa,        ///< direct, through a time-domain passivity observer/controller (passivity_layer.h)
  kTank,        ///< direct, through an energy tank (passivity_layer.h)
  /// direct, through the two-port TDPA spanning the channel (two_port_tdpa.h); the replica runs
  /// its side (replica/two_port_tdpa.h)
  kTdpaTwoPort,
  /// wave variables on the translation (replica/wave_command.h has the transform's other half):
  /// h = √(2b)·v_m − b·ẋ_d from the returning wave v_m, and u_m = √(2b)·ẋ_d − v_m sent forward
  kWave,
};
inline constexpr params::Named<FeedbackMethod> kFeedbackMethodNames[] = {
    {"direct", FeedbackMethod::kDirect},
    {"local-model", FeedbackMethod::kLocalModel},
    {"tdpa", FeedbackMethod::kTdpa},
    {"tank", FeedbackMethod::kTank},
    {"tdpa-2port", FeedbackMethod::kTdpaTwoPort},
    {"wave", FeedbackMethod::kWave}};
/// "direct" / "local-model" / "tdpa" / "tank" / "tdpa-2port" / "wave"; false for anything else.
bool parseFeedbackMethod(std::string_view name, FeedbackMethod& out);
const char* feedbackMethodName(FeedbackMethod m);

/// What the force part of term (c) is made of.
enum class FeedbackSource : std::uint8_t {
  kSensor,       ///< the wrench the replica measured (F/T sensor or estimate)
  kReplicaNlpd,  ///< the replica's NLPD on the master–replica error, mirrored on the master
};
inline constexpr params::Named<FeedbackSource> kFeedbackSourceNames[] = {
    {"sensor", FeedbackSource::kSensor}, {"nlpd", FeedbackSource::kReplicaNlpd}};
/// "sensor" / "nlpd"; false for anything else.
bool parseFeedbackSource(std::string_view name, FeedbackSource& out);
const char* feedbackSourceName(FeedbackSource s);

struct VirtualFeedbackParams {
  fic::NlpdParams centring = publishedCentringGains();  ///< (a), device frame
  double centring_ramp_s = 0.2;  ///< [s] ≥ 0, fade of (a) when the mode changes

  bool boundary_enabled = true;
  double boundary_onset_m = 0.06;        ///< [m], in (0, workspace radius)
  double boundary_rate_deadband = 0.04;  ///< [m/s] ≥ 0, see publishedCentringGains()
  /// (b) on the penetration beyond the onset: [N/m], [m], [m], [N].
  fic::FicProfile boundary{
      .k0 = 400.0, .linear_limit = 0.01, .saturation = 0.015, .max_force = 8.0};

  /// (b) replica at its limits, on the lag in handle units beyond the deadzone.
  fic::FicProfile replica_limit_linear{
      .k0 = 150.0, .linear_limit = 0.02, .saturation = 0.03, .max_force = 4.0};
  fic::FicProfile replica_limit_angular{
      .k0 = 0.1, .linear_limit = 0.3, .saturation = 0.5, .max_force = 0.08};
  double replica_limit_deadzone_m = 0.005;   ///< [m] ≥ 0 (handle units)
  double replica_limit_deadzone_rad = 0.05;  ///< [rad] ≥ 0
  double replica_limit_filter_s = 0.05;      ///< [s] ≥ 0

  HapticGainParams k_h;         ///< grasp → K_H
  double force_scale = 1.0;     ///< S force part, in [0, 1] (the public FIC code used 0.5)
  double torque_scale = 0.015;  ///< S torque part, in [0, 1] (public FIC code)
  double h_e_filter_s = 0.01;   ///< [s] ≥ 0, 0 = no filter (direct method)
  FeedbackMethod method = FeedbackMethod::kDirect;
  FeedbackSource source = FeedbackSource::kSensor;
  /// kReplicaNlpd: the replica's linear FIC profile (its interaction.nlpd.linear gains).
  fic::FicProfile replica_nlpd{
      .k0 = 500.0, .linear_limit = 0.02, .saturation = 0.06, .max_force = 50.0};
  LocalModelParams local_model;     ///< kLocalModel
  PassivityLayerParams passivity;   ///< kTdpa, kTank
  TwoPortTdpaParams two_port_tdpa;  ///< kTdpaTwoPort
  double wave_impedance = 40.0;     ///< kWave: b [N·s/m] > 0, the replica's too
  FeedbackFadeParams fade;          ///< staleness of the feedback
  double haptic_ramp_s = 0.1;       ///< [s] ≥ 0

  double damping_linear = 0.0;   ///< D_h, always-on handle damping [N·s/m] ≥ 0
  double damping_angular = 0.0;  ///< [N·m·s/rad] ≥ 0
  double dt = 1e-3;              ///< [s] > 0

  /// Empty when valid for a device with these limits, else a message naming "<prefix>.<field>".
  std::string validate(const HapticDeviceLimits& limits,
                       std::string_view prefix = "virtual_feedback") const;
};

/// The parameters of C_M a scenario sets (math/param_table.h); the rest (the centring and
/// boundary springs, the fade) are the published defaults, the replica's NLPD is the replica's.
template <class P, class V>
requires params::Describes<P, VirtualFeedbackParams>
void describeParams(P& p, V& v) {
  using params::kOptional;
  v(p.damping_linear,
    {"damping_linear", "Ns/m", params::kNonNegative, "D_h: always-on handle damping"});
  v(p.force_scale, {"force_scale", "", params::kUnitInterval, "S, force part, on K_H·h_e"});
  v(p.torque_scale, {"torque_scale", "", params::kUnitInterval, "S, torque part", kOptional});
  v(params::choice(p.method, kFeedbackMethodNames),
    {"method", "", {}, "how h_e reaches the handle (docs/held_contact.md)", kOptional});
  v(params::choice(p.source, kFeedbackSourceNames),
    {"source", "", {}, "the measured wrench, or the replica's NLPD mirrored", kOptional});
  v(p.wave_impedance,
    {"wave_impedance", "Ns/m", params::kPositive, "b: method wave, both sides", kOptional});
  params::describeSection(v, "k_h", p.k_h);
  params::describeSection(v, "passivity", p.passivity);
  params::describeSection(v, "local_model", p.local_model);
}

struct VirtualFeedbackInput {
  math::Pose handle_D;          ///< handle pose (unit quaternion)
  Vec6 twist_D = Vec6::Zero();  ///< handle twist [m/s; rad/s] in D
  double grasp = 0.0;           ///< [0, 1]
  link::TeleopMode mode = link::TeleopMode::kPosition;
  bool teleoperating = false;          ///< operator state Enabled: h_limit and h_e are rendered
  bool haptic_feedback = true;         ///< the K_H switch: off → K_H = 0
  bool replica_limit_feedback = true;  ///< switch of h_limit

  bool has_feedback = false;      ///< a feedback message has been received
  double feedback_age_s = 0.0;    ///< its age [s]
  Vec6 h_e_W = Vec6::Zero();      ///< replica wrench [N; N·m] in W (summed over driven arms)
  bool replica_at_limit = false;  ///< the replica reports it is at its limits
  Vec3 lag_p_W = Vec3::Zero();    ///< x_d − x_reached, position [m] in W
  Vec3 lag_r_W = Vec3::Zero();    ///< x_d − x_reached, rotation vector [rad] in W
  /// The command position the replica followed when it measured h_e (echoed send time), and the
  /// command position now, both [m] in W (kLocalModel).
  bool anchor_valid = false;
  Vec3 anchor_p_W = Vec3::Zero();
  Vec3 measured_p_W = Vec3::Zero();  ///< the replica's tool position with h_e [m] in W
  Vec3 command_p_W = Vec3::Zero();
  /// kTdpaTwoPort: the replica port's E_in as last received [J].
  double remote_channel_energy_j = 0.0;
  /// kWave: a new feedback arrived this tick, with its send time [s] and the running integral of
  /// the returning wave (W).
  bool wave_fresh = false;
  double wave_send_time_s = 0.0;
  Vec3 wave_integral_W = Vec3::Zero();
};

struct VirtualFeedbackOutput {
  Vec6 wrench_D = Vec6::Zero();    ///< h_M, saturated to the device limits
  Vec6 centring_D = Vec6::Zero();  ///< w_c·h_centre
  Vec6 boundary_D = Vec6::Zero();
  Vec6 replica_limit_D = Vec6::Zero();  ///< r·w·h_limit
  Vec6 haptic_D = Vec6::Zero();         ///< r·w·K_H·S·R_DW·(h_e or its model)
  Vec3 source_force_W = Vec3::Zero();   ///< the force part of (c) before K_H, W (see source)
  Vec3 wave_integral_W = Vec3::Zero();  ///< kWave: running integral of u_m, to send
  LocalModelState local_model;          ///< kLocalModel: the model's state this tick
  Vec6 damping_D = Vec6::Zero();
  double k_h = 0.0;              ///< K_H in effect (0 with the switch off)
  double feedback_weight = 0.0;  ///< w
  double centring_weight = 0.0;  ///< w_c
  double haptic_ramp = 0.0;      ///< r
  bool saturated = false;        ///< the sum was clipped
  bool input_rejected = false;   ///< non-finite handle: zero wrench
};

struct VirtualFeedbackCounters {
  std::uint64_t saturations = 0;      ///< ticks whose sum exceeded a device limit
  std::uint64_t handle_faults = 0;    ///< non-finite handle state (zero wrench)
  std::uint64_t feedback_faults = 0;  ///< non-finite feedback values (feedback terms dropped)
};

class VirtualFeedback {
 public:
  /// Validates and installs. R_WD: device → world rotation of the mapping; translation_scale: the
  /// mapping's s (> 0). "" or the message naming the field; unchanged on error.
  Status configure(const VirtualFeedbackParams& params, const HapticDeviceLimits& limits,
                   const Mat3& R_WD, double translation_scale,
                   std::string_view prefix = "virtual_feedback");
  /// Springs and filters to rest; centring weight to the given mode.
  void reset(link::TeleopMode mode);
  /// One 1 kHz tick. No allocation, no throw.
  void update(const VirtualFeedbackInput& in, VirtualFeedbackOutput& out);

  /// Energy held by the centring NLPD and the boundary spring [J] (for passivity checks).
  double storedEnergy() const;
  const fic::Nlpd& centring() const { return centring_; }
  const VirtualFeedbackCounters& counters() const { return counters_; }
  const PassivityLayer& passivityLayer() const { return passivity_; }
  const TwoPortTdpaMaster& twoPortTdpa() const { return two_port_; }
  /// kWave: ∫½v_m² played [J] and ∫½u_m² sent [J].
  double waveEnergyIn() const { return wave_rx_.playedEnergy(); }
  double waveEnergyOut() const { return wave_energy_out_; }
  const Vec3& waveIntegral() const { return wave_integral_; }  ///< ∫u_m dt, to send
  const VirtualFeedbackParams& params() const { return params_; }
  const HapticDeviceLimits& limits() const { return limits_; }

 private:
  VirtualFeedbackParams params_{};
  HapticDeviceLimits limits_{};
  Mat3 R_WD_ = Mat3::Identity();
  double scale_ = 1.0;
  bool configured_ = false;
  fic::Nlpd centring_;
  fic::FicSpring3 boundary_;
  fic::TermSwitch centring_switch_;
  fic::TermSwitch haptic_switch_;
  LocalModelFeedback local_model_;
  PassivityLayer passivity_;
  TwoPortTdpaMaster two_port_;
  link::WaveReceiver wave_rx_;
  Vec3 wave_integral_ = Vec3::Zero();
  double wave_energy_out_ = 0.0;
  Vec3 prev_command_p_W_ = Vec3::Zero();
  bool has_prev_command_ = false;
  bool centring_live_ = false;  // the NLPD has state worth keeping (weight > 0)
  Vec6 h_e_filtered_D_ = Vec6::Zero();
  Vec6 limit_filtered_D_ = Vec6::Zero();
  Vec6 prev_twist_D_ = Vec6::Zero();
  bool has_prev_twist_ = false;
  VirtualFeedbackCounters counters_;
};

}  // namespace fictel::master
