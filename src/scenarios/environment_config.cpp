#include <stdexcept>

#include <fictel/scenarios/environment_config.h>
#include <fictel/sim/braced_forearm.h>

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
  if (std::string err = e.configure(std::move(p), key); !err.empty()) {
    throw config::ConfigError(err);
  }
  return e;
}

std::unique_ptr<sim::Environment> readEnvironment(const config::Config& c, sim::ArmPlant& plant) {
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
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(e.what());
  }
}

}  // namespace fictel::scenarios
