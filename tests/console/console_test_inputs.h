// What the console tests give the operator: the page's inputs as the server parses them, and the
// console's operator for a rig (its workspace 90 % of the device's, as `fictel console` sets it).
#pragma once

#include <fictel/console/console_input.h>
#include <fictel/console/console_operator.h>
#include <fictel/sim/haptic_device_sim.h>

namespace fictel::console::test {

inline ConsoleInput pressed(ConsoleButton button, bool down = true) {
  ConsoleInput in;
  in.kind = InputKind::kButton;
  in.button = button;
  in.on = down;
  return in;
}

inline ConsoleOperator operatorFor(const sim::HapticDeviceSim& device) {
  ConsoleOperatorParams p;
  p.workspace_radius_m = 0.9 * device.limits().workspace_radius_m;
  return ConsoleOperator(p);
}

}  // namespace fictel::console::test
