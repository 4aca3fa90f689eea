// What the console reads from a one-arm teleoperation rig and what it may change in it, shared by
// `fictel console` (the page drives the operator) and `fictel run --console` (the page watches a
// scripted run). fillFrame() and applySwitch() never allocate.
#pragma once

#include <cstdint>
#include <string>

#include <fictel/console/console_frame.h>
#include <fictel/console/console_input.h>
#include <fictel/math/types.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/teleop_rig.h>

namespace fictel::console {

/// The 1 ms period of the rigs the console runs [s].
inline constexpr double kConsolePeriod_s = 1e-3;

/// One switch of the page onto the master's switches (arm 0); the FC pushes force_target_N along
/// −z of W. False when the master refused it.
bool applySwitch(scenarios::TeleopRig& rig, const ConsoleInput& in, double force_target_N);

/// The frame of this cycle; `intent_p` is where the operator's hand wants the handle (D).
void fillFrame(const scenarios::TeleopRig& rig, const Vec3& intent_p,
               const scenarios::RealtimeLoop& loop, double force_target_N, std::uint64_t inputs,
               ConsoleFrame& f);

/// The scene message's `info`: the scenario, the drive's scale, the FIC figures, the link and the
/// switches the page offers (JSON object text). `interactive`: the page drives the operator.
std::string sceneInfo(const scenarios::TeleopRig& rig, const std::string& scenario,
                      double drive_speed_m_s, double drive_rate_rad_s, double workspace_radius_m,
                      bool interactive);

}  // namespace fictel::console
