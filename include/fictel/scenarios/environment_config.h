// The scenario's environment beyond MuJoCo's contacts (sim/environment.h), from its config:
// section `patient` (a forearm in a brace, sim/braced_forearm.h), section `phantom` (a layered
// gel phantom under an ultrasound probe, sim/gel_phantom.h), or none.
#pragma once

#include <memory>

#include <fictel/config/config.h>
#include <fictel/sim/arm_plant.h>
#include <fictel/sim/environment.h>
#include <fictel/sim/exercise_motion.h>

namespace fictel::scenarios {

/// Reads an exercise section (`<key>.amplitude`, `period_s`, `start_s`, optional `effort` rows
/// [t, s]); throws config::ConfigError naming the field.
sim::ExerciseMotion readExercise(const config::Config& c, const std::string& key);

/// The environment the config asks for, acting on `plant` (nullptr when none). Throws
/// config::ConfigError naming the bad field.
std::unique_ptr<sim::Environment> readEnvironment(const config::Config& c, sim::ArmPlant& plant);

}  // namespace fictel::scenarios
