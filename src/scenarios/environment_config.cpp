#include <stdexcept>

#include <fictel/scenarios/environment_config.h>
#include <fictel/sim/braced_forearm.h>
#include <fictel/sim/gel_phantom.h>
#include <fictel/sim/sim_error.h>

namespace fictel::scenarios {

sim::ExerciseMotion readExercise(const config::Config& c, const std::string& key) {
  sim::ExerciseParams p;
  p.amplitude = c.vec3(key + ".amplitude");
  p.period_s = c.positive(key + ".period_s");
  p.start_s = c.nonNegative(key + ".start_s");
  if (c.has(key + ".effort")) {
    for (const std::vector<double>& r : c.rows(key + ".effort", 2))
      p.effort.emplace_back(r[0], r[1]);
  }
  sim::ExerciseMotion e;
  if (Status s = e.configure(std::move(p), key); !s.ok()) throw config::ConfigError(s.message());
  return e;
}

namespace {

std::unique_ptr<sim::Environment> readPhantom(const config::Config& c, sim::ArmPlant& plant) {
  sim::GelPhantomParams p;
  p.tool_site = c.text("interaction.control_site");  // the probe's face is where the IC acts
  p.top_center_W = c.vec3("phantom.top_center");
  p.half_x_m = c.positive("phantom.half_x_m");
  p.half_y_m = c.positive("phantom.half_y_m");
  for (const auto& r : c.rows("phantom.layers", 3)) p.layers.push_back({r[0], r[1], r[2]});
  for (const auto& r : c.rows("phantom.inclusions", 5)) {
    p.inclusions.push_back({Vec3(r[0], r[1], r[2]), r[3], r[4]});
  }
  p.probe_length_m = c.positive("phantom.probe.length_m");
  p.probe_width_m = c.positive("phantom.probe.width_m");
  p.probe_mass_kg = c.nonNegative("phantom.probe.mass_kg");
  p.probe_com_height_m = c.nonNegative("phantom.probe.com_height_m");
  p.spread_m = c.nonNegative("phantom.spread_m");
  p.friction = c.nonNegative("phantom.friction");
  p.slip_speed_m_s = c.positive("phantom.slip_speed_m_s");
  try {
    return std::make_unique<sim::GelPhantom>(plant, p, "phantom");
  } catch (const sim::SimError& e) {
    throw config::ConfigError(e.what());
  }
}

}  // namespace

std::unique_ptr<sim::Environment> readEnvironment(const config::Config& c, sim::ArmPlant& plant) {
  if (c.has("patient") && c.has("phantom")) {
    throw config::ConfigError("config sections 'patient' and 'phantom': one environment at a time");
  }
  if (c.has("phantom")) return readPhantom(c, plant);
  if (!c.has("patient")) return nullptr;
  sim::BracedForearmParams p;
  p.body = c.text("patient.forearm.body");
  p.brace_site = c.text("patient.forearm.brace_site");
  p.tool_site = c.text("interaction.control_site");  // the brace is mounted where the IC acts
  p.support = c.inRange("patient.forearm.support", 0.0, 1.0);
  p.stiffness = c.positive("patient.forearm.stiffness");
  p.damping = c.nonNegative("patient.forearm.damping");
  p.max_force_n = c.positive("patient.forearm.max_force_n");
  p.brace_stiffness = c.positive("patient.brace.stiffness");
  p.brace_damping = c.nonNegative("patient.brace.damping");
  try {
    return std::make_unique<sim::BracedForearm>(plant, p, readExercise(c, "patient.exercise"),
                                                "patient.forearm");
  } catch (const sim::SimError& e) {
    throw config::ConfigError(e.what());
  }
}

}  // namespace fictel::scenarios
