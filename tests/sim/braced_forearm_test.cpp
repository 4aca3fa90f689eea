// The braced forearm of the rehabilitation scene against an arm on its brakes (a rigid mount):
// the brace starts slack, the share of the weight the patient does not carry hangs on the tool,
// a slow exercise pulls with the patient and the brace in series, and the plant's true contact
// force is the brace's.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include <fictel/sim/arm_plant.h>
#include <fictel/sim/braced_forearm.h>
#include <fictel/sim/sim_error.h>

#include "alloc_counter.h"
#include "plant_test_util.h"

namespace fictel::sim {
namespace {

ArmPlantConfig rehabScene() {
  return testing::sceneConfig("rehab");
}

ExerciseMotion exercise(const Vec3& amplitude, double period_s) {
  ExerciseParams p;
  p.amplitude = amplitude;
  p.period_s = period_s;
  ExerciseMotion e;
  EXPECT_EQ(e.configure(p, "exercise").message(), "");
  return e;
}

// Faults the arm on purpose (a NaN command): from then on its brakes hold it rigidly.
void brake(ArmPlant& plant) {
  JointVec nan = JointVec::Zero();
  nan[0] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_FALSE(plant.step(nan));
  ASSERT_TRUE(plant.faulted());
}

void run(ArmPlant& plant, double seconds) {
  for (int k = 0; k < static_cast<int>(seconds / plant.timestep()); ++k) {
    plant.step(JointVec::Zero());
  }
}

TEST(BracedForearm, StartsStrappedOnTheToolWithTheBraceSlack) {
  ArmPlant plant(rehabScene());
  BracedForearm arm(plant, {}, exercise(Vec3::Zero(), 5.0), "patient.forearm");
  plant.setEnvironment(&arm);
  const int ee = plant.siteId("ee");
  const Vec3 tool = Eigen::Map<const Vec3>(plant.data().site_xpos + 3 * ee);
  EXPECT_NEAR((arm.bracePoint() - tool).norm(), 0.0, 1e-9);
  EXPECT_NEAR(arm.mass(), 1.6, 1e-12);  // models/scenes/rehab.xml
  brake(plant);
  EXPECT_LT(arm.forceOnArm(0).norm(), 0.05);  // the first step: no stretch yet
}

TEST(BracedForearm, TheWeightThePatientDoesNotCarryHangsOnTheTool) {
  for (const double support : {1.0, 0.9, 0.5}) {
    ArmPlant plant(rehabScene());
    BracedForearmParams p;
    p.support = support;
    BracedForearm arm(plant, p, exercise(Vec3::Zero(), 5.0), "patient.forearm");
    plant.setEnvironment(&arm);
    brake(plant);
    run(plant, 3.0);
    // The patient's own stiffness takes part of it too (it holds its arm where it started): the
    // hanging share splits between the patient's spring and the brace's, in parallel.
    const double hanging = (1.0 - support) * arm.mass() * 9.81;
    const double share = p.brace_stiffness / (p.brace_stiffness + p.stiffness);
    EXPECT_NEAR(arm.forceOnArm(0).z(), -hanging * share, 0.01 + 0.01 * hanging) << support;
    EXPECT_NEAR(arm.forceOnArm(0).head<2>().norm(), 0.0, 1e-3);
  }
}

TEST(BracedForearm, ASlowExercisePullsThroughPatientAndBraceInSeries) {
  ArmPlant plant(rehabScene());
  BracedForearmParams p;
  p.support = 1.0;
  const double period = 40.0;  // quasi-static
  BracedForearm arm(plant, p, exercise(Vec3(0.0, 0.05, 0.0), period), "patient.forearm");
  plant.setEnvironment(&arm);
  brake(plant);
  run(plant, period / 4.0);  // a quarter: the intended motion at its +y extreme
  const double k_series = p.stiffness * p.brace_stiffness / (p.stiffness + p.brace_stiffness);
  EXPECT_NEAR(arm.forceOnArm(0).y(), k_series * 0.05, 0.02 * k_series * 0.05);
  // Ground truth: the plant's contact force is the brace's (the forearm has no collision geoms).
  EXPECT_NEAR((plant.contactForce() - arm.forceOnArm(0)).norm(), 0.0, 1e-12);
}

TEST(BracedForearm, TheStrengthCapsTheMusclesForce) {
  ArmPlant plant(rehabScene());
  BracedForearmParams p;
  p.support = 1.0;
  p.max_force_n = 5.0;
  BracedForearm arm(plant, p, exercise(Vec3(0.0, 0.2, 0.0), 40.0), "patient.forearm");
  plant.setEnvironment(&arm);
  brake(plant);
  run(plant, 10.0);
  EXPECT_LE(arm.muscleForce().norm(), 5.0 + 1e-12);
  EXPECT_NEAR(arm.forceOnArm(0).y(), 5.0, 0.1);
}

TEST(BracedForearm, ItsStepAllocatesNothing) {
  ArmPlant plant(rehabScene());
  BracedForearm arm(plant, {}, exercise(Vec3(0.02, 0.06, 0.0), 4.5), "patient.forearm");
  plant.setEnvironment(&arm);
  brake(plant);
  testing::AllocationGuard guard;
  run(plant, 1.0);
  EXPECT_EQ(guard.count(), 0u);
}

TEST(BracedForearm, AMissingBodyOrSiteIsNamed) {
  ArmPlant plant(rehabScene());
  BracedForearmParams p;
  p.body = "elbow";
  try {
    BracedForearm arm(plant, p, exercise(Vec3::Zero(), 5.0), "patient.forearm");
    FAIL() << "accepted a missing body";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("patient.forearm.body"), std::string::npos) << e.what();
  }
  p = {};
  p.brace_site = "ee";  // a site, but on the arm
  EXPECT_THROW(BracedForearm(plant, p, exercise(Vec3::Zero(), 5.0), "patient.forearm"), SimError);
  p = {};
  p.support = 1.5;
  EXPECT_THROW(BracedForearm(plant, p, exercise(Vec3::Zero(), 5.0), "patient.forearm"), SimError);
}

}  // namespace
}  // namespace fictel::sim
