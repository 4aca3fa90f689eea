// What the console reads from a two-arm teleoperation rig (scenarios/two_arm_teleop_rig.h: one
// device, two Pandas) and what it may change in it: the one-arm view's (rig_view.h) with the
// second arm in ConsoleFrame::arm1 and the coordination in ConsoleFrame::two_arm.
// fillFrame() and applySwitch() never allocate.
#pragma once

#include <cstdint>
#include <string>

#include <fictel/console/console_frame.h>
#include <fictel/console/console_input.h>
#include <fictel/math/types.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>

namespace fictel::console {

/// One switch of the page onto the master's switches: the FC (pushing force_target_N along −z of
/// W) on the arms the handle moves, the IC terms on both arms, coordination and the relative
/// term for the pair. Coordination switched on selects both arms (the handle then moves the
/// object). False when the master refused it.
bool applySwitch(scenarios::TwoArmTeleopRig& rig, const ConsoleInput& in, double force_target_N);

/// The page's arm selection (bit 0 the left arm, bit 1 the right). Refused (false, nothing
/// changed) while coordination is on: the handle moves the object, that is both arms.
bool applyArmSelection(scenarios::TwoArmTeleopRig& rig, std::uint8_t arms);

/// The frame of this cycle; `intent_p` is where the operator's hand wants the handle (D).
void fillFrame(const scenarios::TwoArmTeleopRig& rig, const Vec3& intent_p,
               const scenarios::RealtimeLoop& loop, double force_target_N, std::uint64_t inputs,
               ConsoleFrame& f);

/// The scene message's `info` for two arms (as the one-arm sceneInfo, with `arm_count` 2, the
/// arms' names and joint bodies, and the coordination switches). `interactive`: the page drives
/// the operator.
std::string sceneInfo(const scenarios::TwoArmTeleopRig& rig, const std::string& scenario,
                      double drive_speed_m_s, double drive_rate_rad_s, double workspace_radius_m,
                      bool interactive);

}  // namespace fictel::console
