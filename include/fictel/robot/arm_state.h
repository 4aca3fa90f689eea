// What one arm reports each control cycle (the measured state, as libfranka's RobotState would).
#pragma once

#include <fictel/math/types.h>

namespace fictel::robot {

struct ArmState {
  double time = 0.0;                          ///< [s] simulation (or robot) clock
  JointVec q = JointVec::Zero();              ///< joint positions [rad]
  JointVec qd = JointVec::Zero();             ///< joint velocities [rad/s]
  JointVec tau_measured = JointVec::Zero();   ///< measured joint torques [Nm] (total, as sensed)
  JointVec tau_commanded = JointVec::Zero();  ///< last accepted command [Nm] (excluding gravity)
  Vec6 wrench_flange = Vec6::Zero();  ///< external wrench at the flange F/T site [N, Nm], world
};

/// Joint-space limits of one arm. Units: rad, rad/s, rad/s², Nm, Nm/s.
struct JointLimits {
  JointVec q_min, q_max, qd_max, qdd_max, tau_max;
  double tau_rate_max = 0.0;
};

}  // namespace fictel::robot
