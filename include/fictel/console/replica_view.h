// What the console shows of a run without an operator (reach: one arm on a trajectory;
// bimanual-lift: two arms lifting a box on their own): the replica alone — the scene, each arm's
// tool, target, wrench and residual ranges, the envelope — with no master, device or link
// (the scene info's `operator` is false). fillFrame() never allocates.
#pragma once

#include <string>

#include <fictel/console/console_frame.h>
#include <fictel/replica/arm_controller.h>
#include <fictel/replica/bimanual_controller.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/replica_rig.h>
#include <fictel/scenarios/two_arm_rig.h>

namespace fictel::console {

/// The frame of this cycle of a one-arm replica following `command`.
void fillFrame(const scenarios::ReplicaRig& rig, const replica::ArmCommand& command,
               const scenarios::RealtimeLoop& loop, ConsoleFrame& f);
/// The same for two arms (arm 1 in f.arm1, the coordination in f.two_arm).
void fillFrame(const scenarios::TwoArmRig& rig, const replica::BimanualCommand& command,
               const scenarios::RealtimeLoop& loop, ConsoleFrame& f);

/// The scene message's `info` for a run without an operator (no switches offered).
std::string sceneInfo(const scenarios::ReplicaRig& rig, const std::string& scenario);
std::string sceneInfo(const scenarios::TwoArmRig& rig, const std::string& scenario);

}  // namespace fictel::console
