// The columns every two-arm log carries for each arm (docs/logs.md): q, q̇, the commanded τ and
// the arm's h_e as its joint torques estimate it, suffixed `_left` / `_right`.
#pragma once

#include <string>
#include <vector>

#include <fictel/robot/arm_state.h>
#include <fictel/sim/recorder.h>

namespace fictel::scenarios {

/// Appends q1_<arm>…q7, qd1…qd7, tau1…tau7, fx…mz for arm "left" and "right".
void appendTwoArmColumns(std::vector<std::string>& columns);

/// Pushes one arm's values in the order appendTwoArmColumns names them (left first, then right).
void pushArm(sim::Recorder& rec, const robot::ArmState& state, const JointVec& tau,
             const Vec6& wrench);

}  // namespace fictel::scenarios
