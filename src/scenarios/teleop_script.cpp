#include <cmath>
#include <string>
#include <utility>

#include <fictel/scenarios/teleop_script.h>

namespace fictel::scenarios {

sim::KeyframeScript readKeyframeScript(const config::Config& c) {
  // 6 or 7 columns; 11 with a console's controls (operator_controls.h, read by ControlsTrack).
  const auto rows = c.rows("teleop.keyframes", 6, 11);
  std::vector<sim::IntentKeyframe> frames;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    if (r.size() > 7 && r.size() < 11) {
      throw config::ConfigError("config field 'teleop.keyframes[" + std::to_string(i) +
                                "]' must have 6, 7 or 11 numbers");
    }
    sim::IntentKeyframe k;
    k.time_s = r[0];
    k.pose_D.p = Vec3(r[1], r[2], r[3]);
    // The optional 7th column turns the handle about the device's z axis (a scalpel's heading).
    if (r.size() > 6) k.pose_D.q = Quat(Eigen::AngleAxisd(r[6], Vec3::UnitZ()));
    k.grasp = r[4];
    if (!(r[5] >= 0.0) || r[5] != std::floor(r[5])) {
      throw config::ConfigError("config field 'teleop.keyframes[" + std::to_string(i) +
                                "][5]' (buttons) must be a non-negative integer");
    }
    k.buttons = static_cast<std::uint32_t>(r[5]);
    frames.push_back(k);
  }
  sim::KeyframeScript script;
  if (Status s = script.configure(std::move(frames)); !s.ok()) {
    throw config::ConfigError("config field 'teleop.keyframes': " + s.message());
  }
  return script;
}

std::vector<std::vector<double>> readSwitchRows(const config::Config& c, const std::string& key,
                                                std::size_t columns) {
  if (!c.has(key)) return {};
  const auto rows = c.rows(key, columns);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string field = "config field '" + key + "[" + std::to_string(i) + "]";
    if (i > 0 && !(rows[i][0] >= rows[i - 1][0])) {
      throw config::ConfigError(field + "[0]' (time) must not be before the previous row's");
    }
    if (rows[i][1] != 0.0 && rows[i][1] != 1.0) {
      throw config::ConfigError(field + "[1]' (on) must be 0 or 1");
    }
  }
  return rows;
}

std::vector<ForceControlEvent> readForceControlEvents(const config::Config& c) {
  std::vector<ForceControlEvent> events;
  const auto rows = readSwitchRows(c, "teleop.force_control", 6);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const std::string field = "config field 'teleop.force_control[" + std::to_string(i) + "]";
    if (!(r[2] >= 0.0 && r[2] <= 7.0) || r[2] != std::floor(r[2])) {
      throw config::ConfigError(field + "[2]' (axes) must be an integer in [0, 7] (x 1, y 2, z 4)");
    }
    ForceControlEvent e;
    e.time_s = r[0];
    e.command.enabled = r[1] == 1.0;
    e.command.axes = static_cast<link::AxisMask>(r[2]);
    e.command.h_d_W = {r[3], r[4], r[5], 0.0, 0.0, 0.0};
    events.push_back(e);
  }
  return events;
}

}  // namespace fictel::scenarios
