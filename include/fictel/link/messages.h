// The two messages that cross the link of Fig. 1: Command (master → replica, every control tick,
// 1 kHz) and Feedback (replica → master, rate-limited, e.g. 10 Hz).
//
// Both are fixed-size (up to kMaxArms arms) and trivially copyable, so they can be copied,
// logged and queued without allocation. Vectors are plain std::array<double, N> rather than Eigen
// types because Eigen's fixed-size matrices are not trivially copyable; message_conversions.h
// converts to Vec3 / Quat / Vec6 / math::Pose.
//
// Frames: W is the replica world frame (the common base frame of the replica arms); ee is the
// tool centre point of one arm. Twists and wrenches are [linear; angular], expressed in W, with
// the reference point at ee. Quaternions are stored (w, x, y, z) and must be unit.
#pragma once

#include <array>
#include <cstdint>
#include <type_traits>

namespace fictel::link {

/// Version of the message layout and its wire encoding. Bump on any change of either.
inline constexpr std::uint16_t kProtocolVersion = 3;  // v3: ArmStatus bit 5, singularity near
/// Arms one message can address (bimanual set-up of the paper).
inline constexpr int kMaxArms = 2;

enum class MessageType : std::uint8_t { kCommand = 1, kFeedback = 2 };

/// How the master maps the device onto x_d (paper eq. 1).
enum class TeleopMode : std::uint8_t {
  kPosition = 0,  ///< x_d(t) = x_d(0) + x_M(t)
  kVelocity = 1,  ///< x_d(t) = x_d(t−1) + ẋ_M(t)·Δt
};
inline constexpr std::uint8_t kTeleopModeCount = 2;

/// Teleoperation state of the operator side (dVRK-like state machine).
enum class OperatorState : std::uint8_t {
  kDisabled = 0,  ///< not teleoperating: the replica holds its pose
  kAligning = 1,  ///< orientation alignment before engagement: the replica holds its pose
  kEnabled = 2,   ///< the replica follows x_d
  kClutched = 3,  ///< the operator re-indexes the device: the replica holds its pose
  /// Emergency stop, latched: the replica holds its pose until the operator resets the stop
  /// (→ Disabled) and engages again.
  kStopped = 4,
};
inline constexpr std::uint8_t kOperatorStateCount = 5;

/// A passivity controller that spans the channel: both sides run it and exchange energy.
enum class ChannelPassivity : std::uint8_t {
  kNone = 0,
  /// Two-port time-domain passivity approach (master/two_port_tdpa.h, replica/two_port_tdpa.h):
  /// each side sends the energy its port has taken in (channel_energy_j) and never lets its port
  /// put out more than the other side has put in.
  kTwoPortTdpa = 1,
  /// Wave variables (master/wave_feedback.h, replica/wave_command.h): the translation travels as
  /// waves, sent as running integrals (wave_integral) so that loss and rate limits stay passive.
  kWaveVariables = 2,
};
inline constexpr std::uint8_t kChannelPassivityCount = 3;

/// Bit i selects Cartesian axis i of [x, y, z, rx, ry, rz] (W frame).
using AxisMask = std::uint8_t;
inline constexpr AxisMask kAllAxes = 0x3F;
/// Bit i selects arm i (0 ≤ i < kMaxArms).
using ArmMask = std::uint8_t;
inline constexpr ArmMask kAllArms = (1u << kMaxArms) - 1u;

/// Carried by every message. The sender stamps it; the receiver uses it to order messages and to
/// measure latency (FreshnessMonitor).
struct MessageHeader {
  std::uint16_t protocol_version = kProtocolVersion;
  /// Per-sender counter, +1 for every message handed to the transport. Never reused in a session.
  std::uint64_t sequence = 0;
  /// Sender's clock when the message was sent [s] (in simulation: the simulation clock). ≥ 0.
  double send_time_s = 0.0;
};

/// Admittance force controller (FC) of one arm.
struct ForceControlCommand {
  bool enabled = false;  ///< FC on: the selected axes track h_d_W instead of the motion target
  AxisMask axes = 0;     ///< axes on which the wrench is tracked (only the low 6 bits are valid)
  /// Desired wrench the end-effector exerts on the environment, [f (N); τ (N·m)] in W at ee.
  std::array<double, 6> h_d_W = {};
};

/// Switchable terms of the interaction controller (IC) of one arm. The NLPD (FIC) term is always
/// on and has no switch; the relative Cartesian term is bimanual and lives in Command.
struct InteractionTerms {
  bool load_compensation = false;      ///< feed-forward compensation of the carried load
  bool postural_pd = false;            ///< joint-space postural PD in the null space
  bool dynamics_compensation = false;  ///< nonlinear compensation of the arm dynamics
};

/// What the operator asks of one arm.
struct ArmCommand {
  std::array<double, 3> p_W_ee_d = {0.0, 0.0, 0.0};       ///< desired ee position in W [m]
  std::array<double, 4> q_W_ee_d = {1.0, 0.0, 0.0, 0.0};  ///< desired ee orientation (w,x,y,z)
  /// Desired ee twist [v (m/s); ω (rad/s)] in W (feed-forward; in velocity mode the device rate).
  std::array<double, 6> v_W_ee_d = {};
  ForceControlCommand force;
  InteractionTerms interaction;
  /// Energy the master port of the channel has taken in since the start [J] (cumulative, ≥ 0;
  /// with ChannelPassivity::kTwoPortTdpa, else 0).
  double channel_energy_j = 0.0;
  /// Running integral ∫u dt of the forward wave u = (b·ẋ_d + F)/√(2b), W [√W·s] (with
  /// ChannelPassivity::kWaveVariables, else 0).
  std::array<double, 3> wave_integral = {};
};

/// Master → replica, sent every control tick (1 kHz).
struct Command {
  MessageHeader header;
  ArmMask target_arms = 0x01;  ///< arms this command drives (non-zero; bits < kMaxArms only)
  TeleopMode mode = TeleopMode::kPosition;
  OperatorState operator_state = OperatorState::kDisabled;
  /// Haptic gain K_H ∈ [0, 1] applied on the master to the replica wrench h_e (grasp DoF).
  double k_h = 0.0;
  bool relative_cartesian = false;      ///< IC term enforcing the relative pose between the arms
  bool multi_arm_coordination = false;  ///< MA grasp constraints: one device drives all arms
  ChannelPassivity channel_passivity = ChannelPassivity::kNone;
  std::array<ArmCommand, kMaxArms> arms{};  ///< indexed by arm id; unused entries stay valid
};

/// Flags about the whole replica (Feedback::status).
enum ReplicaStatus : std::uint32_t {
  kReplicaCommandReceived = 1u << 0,     ///< at least one command accepted: last_command_* valid
  kReplicaWatchdogHolding = 1u << 1,     ///< command stream stale: the replica holds its pose
  kReplicaCoordinationActive = 1u << 2,  ///< multi-arm coordination constraints are active
  kReplicaCommandRejected = 1u << 3,     ///< the last command received was refused (see logs)
  /// An emergency stop is latched on the replica (the master's, or its own on a fault): it holds
  /// until a Disabled command (the operator reset the stop) clears it.
  kReplicaStopLatched = 1u << 4,
};
inline constexpr std::uint32_t kKnownReplicaStatus = 0x1F;

/// Flags about one arm (ArmFeedback::status).
enum ArmStatus : std::uint32_t {
  kArmMaInfeasible = 1u << 0,        ///< MA (SEIKO) returned a step short of the target: limits hit
  kArmPlantFault = 1u << 1,          ///< the robot (or simulated plant) reported a fault
  kArmForceControlActive = 1u << 2,  ///< the FC is tracking a wrench
  kArmTorqueSaturated = 1u << 3,     ///< a joint torque or torque rate limit clipped the command
  kArmJointLimitNear = 1u << 4,      ///< a joint is within the MA margin of its limit
  /// The MA's weakest task direction lags the target by more than 50 ms
  /// (replica/tracking_margin.h): a singularity is near. Since protocol v3.
  kArmSingularityNear = 1u << 5,
};
inline constexpr std::uint32_t kKnownArmStatus = 0x3F;

/// What one arm measures.
struct ArmFeedback {
  /// Measured wrench h_e exerted by the environment on the end-effector, [f (N); τ (N·m)] in W
  /// at ee (what the operator feels, scaled by K_H).
  std::array<double, 6> h_e_W = {};
  std::array<double, 3> p_W_ee = {0.0, 0.0, 0.0};       ///< measured ee position in W [m]
  std::array<double, 4> q_W_ee = {1.0, 0.0, 0.0, 0.0};  ///< measured ee orientation (w,x,y,z)
  std::uint32_t status = 0;                             ///< ArmStatus bits
  /// Energy the replica port of the channel has taken in since the start [J] (cumulative, ≥ 0;
  /// with ChannelPassivity::kTwoPortTdpa, else 0).
  double channel_energy_j = 0.0;
  /// Running integral ∫v dt of the returning wave v = (b·ẋ_d − F)/√(2b), W [√W·s] (with
  /// ChannelPassivity::kWaveVariables, else 0).
  std::array<double, 3> wave_integral = {};
};

/// Replica → master, rate-limited (e.g. 10 Hz).
struct Feedback {
  MessageHeader header;
  ArmMask active_arms = 0x01;  ///< arms whose entries are measured (bits < kMaxArms only)
  std::uint32_t status = 0;    ///< ReplicaStatus bits
  /// Sequence number of the last command applied (valid if kReplicaCommandReceived): round trip.
  std::uint64_t last_command_sequence = 0;
  /// Echo of that command's header.send_time_s [s, master clock]: the master measures the round
  /// trip as now − last_command_send_time_s without needing synchronised clocks.
  double last_command_send_time_s = 0.0;
  std::array<ArmFeedback, kMaxArms> arms{};
};

static_assert(std::is_trivially_copyable_v<Command>);
static_assert(std::is_trivially_copyable_v<Feedback>);

}  // namespace fictel::link
