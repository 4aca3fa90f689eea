// The joint torque sensors' offsets and the F/T sensor's drift (plant.sensors.tau_offset,
// ft_force_drift, ft_torque_drift): deterministic, on top of the seeded noise, and τ_J reads the
// firmware holding the arm from the very first state on (an observer starts from it).
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/sim/arm_plant.h>

namespace fictel::sim {
namespace {

ArmPlantConfig withOffsets() {
  ArmPlantConfig cfg;
  cfg.sensor_noise.tau_offset << 0.3, -0.5, 0.2, 0.4, -0.15, 0.1, -0.08;
  cfg.sensor_noise.ft_force_drift = Vec3(0.1, -0.2, 0.3);
  cfg.sensor_noise.ft_torque_drift = Vec3(0.01, 0.0, -0.02);
  return cfg;
}

TEST(SensorOffsets, TauJReadsGravityPlusItsOffsetFromTheStart) {
  const ArmPlantConfig cfg = withOffsets();
  ArmPlant plant(cfg), ideal(ArmPlantConfig{});
  robot::MujocoArmModel model(plant.model());
  robot::ArmData data = model.makeData();
  model.compute(plant.state().q, plant.state().qd, data);
  EXPECT_LE((ideal.state().tau_measured - data.gravity()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((plant.state().tau_measured - data.gravity() - cfg.sensor_noise.tau_offset)
                .cwiseAbs()
                .maxCoeff(),
            1e-9);
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(plant.step(JointVec::Zero()));
    ASSERT_TRUE(ideal.step(JointVec::Zero()));
    // Same dynamics (the offsets are in the readings only), the reading shifted by the offset.
    ASSERT_EQ(plant.state().q, ideal.state().q);
    ASSERT_LE(
        (plant.state().tau_measured - ideal.state().tau_measured - cfg.sensor_noise.tau_offset)
            .cwiseAbs()
            .maxCoeff(),
        1e-12);
  }
}

TEST(SensorOffsets, TheFtBiasDriftsLinearlyWithTime) {
  const ArmPlantConfig cfg = withOffsets();
  ArmPlant plant(cfg), ideal(ArmPlantConfig{});
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(plant.step(JointVec::Zero()));
    ASSERT_TRUE(ideal.step(JointVec::Zero()));
  }
  const double t = plant.time();
  const Vec6 d = plant.state().wrench_flange - ideal.state().wrench_flange;
  EXPECT_LE((d.head<3>() - t * cfg.sensor_noise.ft_force_drift).norm(), 1e-9);
  EXPECT_LE((d.tail<3>() - t * cfg.sensor_noise.ft_torque_drift).norm(), 1e-9);
}

TEST(SensorOffsets, NonFiniteOffsetsAreRefused) {
  ArmPlantConfig cfg;
  cfg.sensor_noise.tau_offset[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ArmPlant{cfg}, std::runtime_error);
  cfg = {};
  cfg.sensor_noise.ft_force_drift.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ArmPlant{cfg}, std::runtime_error);
}

}  // namespace
}  // namespace fictel::sim
