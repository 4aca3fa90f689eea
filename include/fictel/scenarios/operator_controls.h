// The operator's controls besides the hand — the online switches, STOP and Reset, the FC's push
// and the link's delay and loss — as a recorded console session carries them: columns 8–11 of
// `teleop.keyframes` rows [t, x, y, z, grasp, buttons, heading, controls, fc_N, delay_s, loss].
// Like the buttons, each row's controls hold until the next row; `fictel run` applies a row's
// controls in the cycle it starts, before that cycle's tick — where the console applied the
// page's inputs — so the replayed run sees each switch, stop and link change in the same cycle.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fictel/config/config.h>
#include <fictel/scenarios/teleop_rig.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>

namespace fictel::scenarios {

/// Bits of OperatorControls::bits: a state (switch on) or, for STOP and Reset, a press (applied on
/// the row where the bit rises).
enum OperatorControlBit : std::uint32_t {
  kControlForce = 1u << 0,                 ///< FC on arm 0, pushing force_target_N along −z of W
  kControlLoadCompensation = 1u << 1,      ///< IC term
  kControlPosturalPd = 1u << 2,            ///< IC term
  kControlDynamicsCompensation = 1u << 3,  ///< IC term
  kControlHapticFeedback = 1u << 4,        ///< the K_H path
  kControlLimitFeedback = 1u << 5,         ///< C_M's residual range of motion
  kControlVelocityMode = 1u << 6,          ///< T_M in velocity mode
  kControlStop = 1u << 7,                  ///< pressed: the latched emergency stop
  kControlStopReset = 1u << 8,             ///< pressed: the stop's reset
  // Two arms (bimanual-teleop) only:
  kControlCoordination = 1u << 9,        ///< the multi-arm MA (the handle moves the object)
  kControlRelativeCartesian = 1u << 10,  ///< the IC's relative Cartesian term
  kControlArmLeft = 1u << 11,            ///< the handle moves the left arm (arm 0) ...
  kControlArmRight = 1u << 12,           ///< ... and/or the right one (at least one of the two)
};
inline constexpr std::uint32_t kControlBitsMask = (1u << 13) - 1u;
/// The bits a one-arm run refuses.
inline constexpr std::uint32_t kTwoArmControlBits =
    kControlCoordination | kControlRelativeCartesian | kControlArmLeft | kControlArmRight;
/// Largest FC push a row may ask for [N] (the console's slider goes to 60 N).
inline constexpr double kMaxControlForce_N = 100.0;
/// Longest one-way delay a row may ask for [s] (the console's own bound).
inline constexpr double kMaxControlDelay_s = 30.0;

struct OperatorControls {
  std::uint32_t bits = 0;       ///< OperatorControlBit
  double force_target_N = 0.0;  ///< the FC's push [N] ≥ 0, along −z of W
  double delay_s = 0.0;         ///< the link's one-way delay, both directions [s]
  double loss = 0.0;            ///< the link's loss probability, both directions
  bool operator==(const OperatorControls&) const = default;
};

/// The console's FC: along −z of the world, the push [N] as its target.
link::ForceControlCommand forceCommand(bool enabled, double push_N);

/// The controls the rig applies now (the master's switches, the link as set; no press bits).
OperatorControls controlsOf(const TeleopRig& rig);
/// The same for two arms: the FC bit and push are those of the arms the handle moves, the IC
/// terms arm 0's (the console switches both alike), the arm bits the selection.
OperatorControls controlsOf(const TwoArmTeleopRig& rig);

/// Takes the rig from `from` to `to`: each switch that differs (the FC also when its push changes
/// while on), STOP or Reset where its bit rises, the link where delay or loss differ. Empty when
/// done, else what the rig refused. No allocation when nothing is refused.
std::string applyControls(TeleopRig& rig, const OperatorControls& from, const OperatorControls& to);
/// The same for two arms: the selection first (refused while coordination stays on), then the FC
/// on the arms `to` selects, the IC terms on both arms, coordination (switched on, it selects both
/// arms) and the relative term.
std::string applyControls(TwoArmTeleopRig& rig, const OperatorControls& from,
                          const OperatorControls& to);

/// For the runs that cannot replay the controls (chip, scalpel, `fictel master`): a ConfigError
/// saying so when `teleop.keyframes` carries them, so that a recording's switches are never
/// silently lost.
void refuseControls(const config::Config& c, const std::string& run);

/// The controls columns of `teleop.keyframes`, replayed on the simulation clock.
class ControlsTrack {
 public:
  /// Empty unless the rows have 11 columns (then all of them must); throws config::ConfigError
  /// naming the row and column of a bad value.
  explicit ControlsTrack(const config::Config& c);

  bool empty() const { return rows_.empty(); }
  /// The longest one-way delay a row asks for [s] (the link is sized for it).
  double maxDelay() const;
  /// Applies the row in effect at t if it is not the one applied last. Throws config::ConfigError
  /// naming the row if the rig refuses it.
  void apply(TeleopRig& rig, double t);
  void apply(TwoArmTeleopRig& rig, double t);
  std::size_t rows() const { return rows_.size(); }
  /// Rows applied so far that changed something (a switch, a press, the link).
  std::size_t changes() const { return changes_; }

 private:
  template <class Rig>
  void applyTo(Rig& rig, double t);

  struct Row {
    double time_s;
    OperatorControls controls;
  };
  std::vector<Row> rows_;
  std::size_t next_ = 0;
  std::size_t changes_ = 0;
  bool started_ = false;
  OperatorControls applied_{};
};

}  // namespace fictel::scenarios
