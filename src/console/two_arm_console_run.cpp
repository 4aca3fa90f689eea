// `fictel console bimanual-teleop`: the two-arm teleoperation rig (one device, two Pandas, the
// simulated link) on the wall clock, the page as its operator: the handle moves the arms the page
// selects, or the object they hold once coordination is on.
#include <algorithm>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>

#include "console_run_parts.h"
#include "console_session.h"

namespace fictel::console::detail {

nlohmann::json runTwoArmConsole(const ConsoleRunOptions& o,
                                const scenarios::ScenarioSource& source) {
  const config::Config c = scenarios::loadScenarioConfig(o.scenario, o.overrides, o.config_files);
  const double configured = c.number("link.delay_s") + c.number("link.jitter_s");
  scenarios::TwoArmTeleopRig rig(c, std::max(o.max_delay_s, configured));
  scenarios::TwoArmReplicaInputs replica_inputs;
  replica_inputs.object = scenarios::readCarriedObject(c, rig.replica());

  nlohmann::json summary = runSession(o, source.label, rig, [&](const sim::OperatorIntent& intent) {
    return rig.tick(intent, replica_inputs);
  });
  summary["arms"] = 2;
  return summary;
}

}  // namespace fictel::console::detail
