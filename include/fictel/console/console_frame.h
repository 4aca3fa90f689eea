// What the console shows of one instant, filled by the 1 kHz loop (fixed size, no allocation)
// and handed to the web server through a LatestSlot, which turns it into the page's JSON
// (frame_json.h). World frame W of the replica; device frame D of the master.
#pragma once

#include <array>
#include <cstdint>

namespace fictel::console {

/// Bodies of the MuJoCo scene the page can draw (the Panda has 12; a scene adds a few).
inline constexpr int kMaxConsoleBodies = 64;

/// What the console shows of one arm beyond the first (two-arm scenarios): the same quantities
/// as ConsoleFrame's fields of the same names, which are arm 0's (the left arm).
struct ConsoleArmView {
  std::array<double, 3> tcp_p{};
  std::array<double, 4> tcp_q{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> target_p{};
  std::array<double, 4> target_q{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> commanded_p{};
  std::array<double, 6> wrench{};
  double tracking_error_m = 0.0;
  std::array<float, 7> joint_margin{};
  float tracking_lag_s = 0.0f;
  std::array<float, 6> weak_direction{};
  double envelope_clearance_m = 0.0;
  int envelope_nearest = -2;
  std::uint8_t hold_reason = 0;
  bool holding = false;
  std::uint32_t arm_status = 0;
  bool fc_active = false;
};

/// Two arms from one device (scenarios/two_arm_teleop_rig.h): the coordination's state.
struct ConsoleTwoArmView {
  bool coordination = false;                ///< the master asks for multi-arm coordination
  bool relative_cartesian = false;          ///< the master asks for the relative term
  bool coordinated = false;                 ///< the replica's two-arm MA runs (both gates followed)
  std::uint8_t selected_arms = 0;           ///< the arms the handle moves (bit 0 left, bit 1 right)
  std::array<double, 3> object_target_p{};  ///< the object's target [m], W
  double relative_error_m = 0.0;        ///< the relative term's position error [m] (while it acts)
  std::uint64_t selection_refused = 0;  ///< arm selections refused (coordination was on)
};

struct ConsoleFrame {
  std::uint64_t cycle = 0;  ///< 1 ms cycles since the start
  double time_s = 0.0;      ///< simulation time [s]
  /// Pose of every body of the scene, [x y z qw qx qy qz] in W (body 0 is the world).
  int body_count = 0;
  std::array<std::array<float, 7>, kMaxConsoleBodies> bodies{};

  std::array<double, 3> tcp_p{};                    ///< measured control-site position [m]
  std::array<double, 4> tcp_q{1.0, 0.0, 0.0, 0.0};  ///< its orientation (w x y z)
  std::array<double, 3> target_p{};                 ///< what the replica tracks (the gate) [m]
  std::array<double, 4> target_q{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> commanded_p{};  ///< the master's x_d, as sent (before the link) [m]
  std::array<double, 6> wrench{};       ///< measured h_e at the tool [N; N·m], W
  std::array<double, 3> felt_force{};   ///< what the device renders on the hand [N], D
  std::array<double, 3> handle_p{};     ///< handle position [m], D
  std::array<double, 3> intent_p{};     ///< where the operator's hand wants it [m], D
  double fic_saturation_m = 0.0;        ///< x̃b: the FIC saturation box half-size [m]
  double fic_max_force_N = 0.0;         ///< Fmax [N]
  double tracking_error_m = 0.0;        ///< |target − tcp| [m]
  double one_way_delay_s = 0.0;         ///< the feedback's measured delay [s]
  double round_trip_s = 0.0;            ///< command sent → its echo in the feedback [s]
  double k_h = 0.0;                     ///< the haptic gain in the command
  double grasp = 0.0;                   ///< the device's grasp DoF
  double force_target_N = 0.0;          ///< the FC's target push [N]
  double link_delay_s = 0.0;            ///< the simulated link's one-way delay, as set [s]
  double link_loss = 0.0;               ///< its loss probability, as set

  /// Each joint's residual range: the distance to its nearer limit over half its range (1 at
  /// mid-range, 0 at a limit), from the replica's measured q.
  std::array<float, 7> joint_margin{};
  /// The singularity margin (replica/tracking_margin.h): the time constant with which the MA
  /// follows in its weakest direction [s] (≈ 1 ms ordinarily, growing into a singularity), and
  /// that direction as a unit twist in W [translation; rotation].
  float tracking_lag_s = 0.0f;
  std::array<float, 6> weak_direction{};
  /// The safety envelope (replica/workspace_envelope.h, the replica's known obstacles): the
  /// measured tool's clearance to its nearest boundary [m] (> 0 inside the allowed set), and
  /// which boundary that is (−1 the box, k ≥ 0 forbidden sphere k; −2 no envelope).
  double envelope_clearance_m = 0.0;
  int envelope_nearest = -2;

  std::uint8_t operator_state = 0;  ///< link::OperatorState
  std::uint8_t hold_reason = 0;     ///< replica::HoldReason of the gate
  bool holding = false;             ///< the replica holds (watchdog, clutch, stop, ...)
  bool plant_fault = false;
  std::uint32_t replica_status = 0;  ///< link::ReplicaStatus bits of the latest feedback built
  std::uint32_t arm_status = 0;      ///< link::ArmStatus bits of arm 0
  /// The switches as the replica applies them this cycle (from the command it follows).
  bool fc_active = false;
  bool load_compensation = false, postural_pd = false, dynamics_compensation = false;
  /// The switches as the master sends them.
  bool haptic_feedback = false, limit_feedback = false, velocity_mode = false, fc_enabled = false;

  /// 1, or 2 with the second arm in `arm1` and the coordination in `two_arm`.
  int arm_count = 1;
  ConsoleArmView arm1;
  ConsoleTwoArmView two_arm;

  /// The MA's QP failures since the start (every arm's, and the two-arm MA's): each such cycle
  /// the arm held its last feasible step.
  std::uint64_t qp_failures = 0;

  std::uint64_t deadline_misses = 0;  ///< 1 ms cycles that overran
  double cycle_work_max_us = 0.0;     ///< the longest cycle's work so far [µs]
  std::uint64_t inputs = 0;           ///< page inputs applied
  std::uint64_t link_refused = 0;     ///< link settings the loop refused (beyond its sizing)
};

}  // namespace fictel::console
