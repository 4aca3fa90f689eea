// The replica of two arms: each arm's pipeline (replica/arm_controller.h), and on top, switched
// online by the command,
// - coordination: the two-arm MA (replica/bimanual_motion_adaptation.h) adapts both arms towards
//   one object target, and each arm's IC tracks its part and applies its hand's planned wrench
//   (faded in and out over `wrench_ramp_s`); off, each arm's own MA follows its own target;
// - the relative Cartesian controller (replica/relative_cartesian.h), in either mode.
//
// Switching keeps the command continuous: coordination starts where the arms' own MAs are
// (their adapted states and posture references), and on its end each arm's MA restarts where the
// two-arm MA left it. The stability of each arm stays its own (each IC is passive on its own);
// the two couplings, the shared MA and the relative NLPD, are the only links between them.
#pragma once

#include <array>
#include <string>

#include <fictel/fic/term_switch.h>
#include <fictel/replica/arm_controller.h>
#include <fictel/replica/bimanual_motion_adaptation.h>
#include <fictel/replica/relative_cartesian.h>

namespace fictel::replica {

struct BimanualControllerParams {
  ArmControllerParams arm;  ///< both arms: one gain set (the MA's part also drives the two-arm MA)
  BimanualParams coordination;  ///< its `arm` part is taken from `arm.ma`
  RelativeCartesianParams relative;
  double wrench_ramp_s = 0.5;  ///< [s] the hands' planned wrenches fade in and out over this

  std::string validate() const;
};

/// Section `bimanual` of the gains (math/param_table.h); the arms' pipeline is `interaction` and
/// `motion_adaptation`, the grasp's contact a scenario's `grasp.contact`.
template <class P, class V>
requires params::Describes<P, BimanualControllerParams>
void describeParams(P& p, V& v) {
  v(p.wrench_ramp_s, {"wrench_ramp_s", "s", params::kNonNegative,
                      "the hands' planned wrenches fade in and out over this"});
  params::describeSection(v, "coordination", p.coordination);
  params::describeSection(v, "relative", p.relative);
}

struct BimanualCommand {
  std::array<ArmCommand, 2> arm;  ///< [0] left, [1] right: each arm's target when independent,
                                  ///< and its switches and extra wrench always
  /// The object's target (world) when coordinated. When coordination starts, the object's
  /// frame is placed at it, so the operator's target then moves the object from where it is.
  math::Pose object_d;
  GraspedObject object;       ///< what the hands hold, read when coordination starts
  bool coordination = false;  ///< Command.multi_arm_coordination
  bool relative_cartesian = false;
  /// [m] the hands this much closer than when coordination started (replica/grasp_closing.h,
  /// replica/squeeze_control.h): the two-arm MA and the relative term follow it alike.
  double grasp_closing = 0.0;
};

struct BimanualControllerOutput {
  std::array<ArmControllerOutput, 2> arm;
  BimanualOutput coordination;  ///< meaningful while coordinated
  RelativeCartesianOutput relative;
  bool coordinated = false;
  double wrench_weight = 0.0;  ///< the planned wrenches' fade, in [0, 1]
  long engage_failures = 0;    ///< coordination requests refused (the arms stayed independent)
};

class BimanualController {
 public:
  /// The models outlive the controller; `left` and `right` may be models of one two-arm scene.
  /// Allocates here (the arms' and the two-arm MA's model data).
  BimanualController(const robot::ArmModel& left, const robot::ArmModel& right);

  Status configure(const BimanualControllerParams& params);
  /// Starts both arms from their measured states, independent, relative controller off.
  Status reset(const std::array<robot::ArmState, 2>& states, const InteractionSwitches& switches);
  /// One 1 kHz cycle of both arms: out.arm[h].tau. No allocation, no throw.
  void update(const std::array<robot::ArmState, 2>& states, const BimanualCommand& command,
              BimanualControllerOutput& out);

  bool coordinated() const { return coordinated_; }
  const ArmController& arm(int h) const { return arm_[h]; }
  const BimanualMotionAdaptation& coordination() const { return ma_; }
  const RelativeCartesianController& relative() const { return relative_; }
  const BimanualControllerParams& params() const { return params_; }

 private:
  void startCoordination(const BimanualCommand& command, BimanualControllerOutput& out);
  void stopCoordination();
  void relativeWrenches(const std::array<robot::ArmState, 2>& states, bool on,
                        BimanualControllerOutput& out);

  std::array<ArmController, 2> arm_;
  std::array<robot::ArmData, 2> ma_data_;
  ArmPair pair_;
  BimanualControllerParams params_;
  BimanualMotionAdaptation ma_;
  RelativeCartesianController relative_;
  fic::TermSwitch wrench_fade_;
  std::array<Vec6, 2> last_wrench_{Vec6::Zero(), Vec6::Zero()};
  std::array<int, 2> control_site_{-1, -1};
  std::array<Jacobian, 2> jac_{Jacobian::Zero(), Jacobian::Zero()};
  bool configured_ = false, reset_ = false, coordinated_ = false;
  long engage_failures_ = 0;
};

}  // namespace fictel::replica
