// The operator's script of a teleoperation scenario, read from its config: the hand's keyframes
// (`teleop.keyframes`) and the FC switches a pedal would make (`teleop.force_control`). Every bad
// row is a config::ConfigError naming the row and column.
#pragma once

#include <string>
#include <vector>

#include <fictel/config/config.h>
#include <fictel/link/messages.h>
#include <fictel/sim/operator_hand.h>

namespace fictel::scenarios {

/// The rows of a timed switch list `key` (`columns` wide, [t s, on 0/1, …]): times in order, `on`
/// 0 or 1, else a ConfigError naming the row and column. None when the key is absent.
std::vector<std::vector<double>> readSwitchRows(const config::Config& c, const std::string& key,
                                                std::size_t columns);

/// Rows [time s, x, y, z (handle position in the device frame, m), grasp 0…1, buttons bits] and
/// optionally a 7th, yaw [rad]: the handle turned about the device's z axis (else unturned); a
/// recorded console session adds four (the operator's controls, operator_controls.h).
sim::KeyframeScript readKeyframeScript(const config::Config& c);

struct ForceControlEvent {
  double time_s = 0.0;                ///< operator time the switch is made
  link::ForceControlCommand command;  ///< what arm 0's FC is switched to
};

/// Rows [t s, on 0/1, axes bits (1 x, 2 y, 4 z), f_x, f_y, f_z N (the force the tool is to exert,
/// world)], in time order; none when the key is absent.
std::vector<ForceControlEvent> readForceControlEvents(const config::Config& c);

}  // namespace fictel::scenarios
