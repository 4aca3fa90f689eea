// The chip in the two-arm plant (models/scenes/bimanual_chip.xml): the left dome presses it
// against its holder, the arm on its brakes. The arm feels the dome's force (the plant's true
// contact force and its F/T sensor), the chip is drawn where it is, and a bad name is refused.
#include <limits>

#include <gtest/gtest.h>

#include <fictel/sim/arm_plant.h>
#include <fictel/sim/held_chip.h>
#include <fictel/sim/sim_error.h>

#include "alloc_counter.h"
#include "plant_test_util.h"

namespace fictel::sim {
namespace {

TEST(HeldChip, TheLeftDomePressesTheChipIntoItsHolderAndTheArmFeelsIt) {
  ArmPlant plant(testing::twoArmSceneConfig("bimanual_chip"));
  testing::brakeBothArms(plant);
  // Put the chip 2 mm into the left dome, along the tool's z.
  HeldChipSetup s;
  const int ee = plant.siteId("left_ee");
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(plant.data().site_xmat +
                                                                         9 * ee);
  const Vec3 z = R.col(2);
  s.chip.normal = z;
  const int mocap = plant.model().body_mocapid[mj_name2id(&plant.model(), mjOBJ_BODY, "chip")];
  Eigen::Map<Vec3>(plant.data().mocap_pos + 3 * mocap) =
      Eigen::Map<const Vec3>(plant.data().site_xpos + 3 * ee) +
      (s.dome.radius_m + s.chip.half_thickness_m - 0.002) * z;
  HeldChip chip(plant, s, "chip");
  plant.setEnvironment(&chip);
  testing::stepBothIdle(plant, 2000);

  const Vec3 f = chip.forceOnArm(0);
  EXPECT_GT(f.norm(), 0.1);
  EXPECT_NEAR(f.normalized().dot(-z), 1.0, 1e-6);  // pushed back along the tool
  EXPECT_EQ(chip.forceOnArm(1).norm(), 0.0);       // the right dome is far away
  // At rest the holder carries the dome's push (and the chip's weight).
  const Vec3 holder = s.chip.holder_stiffness_n_m * (chip.chip().start() - chip.chip().position());
  EXPECT_NEAR((holder - f + s.chip.mass_kg * Vec3(0, 0, -9.81)).norm(), 0.0, 1e-4);
  // The plant counts it as the arm's true contact force, and the flange F/T sensor sees it.
  EXPECT_NEAR((plant.contactForce(0) - f).norm(), 0.0, 1e-12);
  EXPECT_NEAR((plant.state(0).wrench_flange.head<3>() - f).norm(), 0.0, 0.02);
  // The chip is drawn where it is; the dome on its tool.
  EXPECT_NEAR(
      (Eigen::Map<const Vec3>(plant.data().mocap_pos + 3 * mocap) - chip.chip().position()).norm(),
      0.0, 1e-12);
  EXPECT_NEAR((chip.domeCenter(0) - Eigen::Map<const Vec3>(plant.data().site_xpos + 3 * ee)).norm(),
              0.0, 1e-12);
  // Its reading: the force on the dome, seen through the noise.
  EXPECT_NEAR((chip.reading(0) - f).norm(), 0.0, 0.05);

  std::size_t allocations = 0;
  {
    const fictel::testing::AllocationGuard guard;
    testing::stepBothIdle(plant, 10);
    allocations = guard.count();
  }
  EXPECT_EQ(allocations, 0u);
}

TEST(HeldChip, RefusesASceneWithoutItsBodiesNamingTheField) {
  ArmPlant plant(testing::twoArmSceneConfig("bimanual_chip"));
  HeldChipSetup s;
  s.chip_body = "crisp";
  try {
    HeldChip chip(plant, s, "chip");
    FAIL() << "accepted a missing body";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("chip.chip_body"), std::string::npos) << e.what();
  }
  s = HeldChipSetup{};
  s.dome_bodies[1] = "right_link7";  // a body, but not a mocap one
  EXPECT_THROW(HeldChip(plant, s, "chip"), SimError);
  s = HeldChipSetup{};
  s.chip.mass_kg = 0.0;
  try {
    HeldChip chip(plant, s, "chip");
    FAIL() << "accepted a massless chip";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("chip.chip.mass_kg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fictel::sim
