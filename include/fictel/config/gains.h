// Reads the controller gains (configs/gains.yaml) into the controllers' parameter structs. Every
// value is checked here, at load time, with the offending key named in the error.
#pragma once

#include <fictel/config/config.h>
#include <fictel/replica/arm_controller.h>
#include <fictel/replica/interaction_controller.h>

namespace fictel::config {

struct InteractionConfig {
  replica::InteractionParams params;
  replica::InteractionSwitches initial_switches;
};

/// Reads section `interaction`. Throws ConfigError naming the key of the first bad value.
InteractionConfig readInteraction(const Config& c, double dt);

/// Reads section `motion_adaptation` for the IC's sites and period. Throws ConfigError.
replica::MotionAdaptationParams readMotionAdaptation(const Config& c,
                                                     const replica::InteractionParams& ic);

/// Section `safety` (configs/safety.yaml): the box and forbidden spheres the MA keeps the tool
/// out of. Throws ConfigError naming the key.
replica::WorkspaceEnvelope readWorkspaceEnvelope(const Config& c);
/// The IC's force ceiling: min(Fmax, `safety.max_contact_force_n`), the key 0 for none. A
/// ceiling below Fmax must lie above the IC's linear-range force K0·x̃0 (ConfigError otherwise).
double readContactForceLimit(const Config& c, const fic::FicProfile& ic_linear);

struct ArmControllerConfig {
  replica::ArmControllerParams params;
  replica::InteractionSwitches initial_switches;
};
/// Sections `interaction` and `motion_adaptation` together: one arm's whole replica pipeline; with
/// a `safety` section, its envelope in the MA and its force ceiling on the IC's FIC.
ArmControllerConfig readArmController(const Config& c, double dt);

}  // namespace fictel::config
