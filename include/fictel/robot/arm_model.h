// Kinematic and dynamic model of one 7-DoF arm, the only view of the robot that the controllers
// (replica/, master/) have. Split as constants and results: an ArmModel is immutable after
// construction (limits, site names, masses) and evaluates into an ArmData (robot/arm_data.h) that
// the caller owns, one per evaluation point. A MuJoCo-backed implementation lives in
// robot/mujoco_arm_model.h; a real-robot backend (e.g. libfranka's model library) can implement
// the same interface. docs/arm_model.md has the rationale and an example.
#pragma once

#include <string_view>

#include <fictel/robot/arm_data.h>
#include <fictel/robot/arm_state.h>

namespace fictel::robot {

/// Usage: `ArmData d = model.makeData();` once at configure time, then each cycle
/// `model.compute(q, qd, d)` and read any quantity from `d`. Site ids are resolved once with
/// `siteId()`. Every const member is safe to call from several threads on distinct ArmData.
class ArmModel {
 public:
  virtual ~ArmModel() = default;

  /// Fresh data sized for this model, computed at q = q̇ = 0. The only call that allocates; throws
  /// std::bad_alloc (or a backend error) when it cannot.
  virtual ArmData makeData() const = 0;
  /// Evaluates kinematics and dynamics at (q [rad], qd [rad/s]) into `data`, which must come from
  /// this model's makeData(); otherwise every term of `data` is set to NaN (which the consumers'
  /// finiteness checks reject). No allocation.
  virtual void compute(const JointVec& q, const JointVec& qd, ArmData& data) const noexcept = 0;

  /// Id of a named site (frame) of the model, or -1 when the model has none of that name.
  virtual int siteId(std::string_view name) const = 0;
  virtual const JointLimits& limits() const = 0;
};

}  // namespace fictel::robot
