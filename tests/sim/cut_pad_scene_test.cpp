// The pad in the two-arm plant (models/scenes/scalpel.xml), the arms on their brakes: the left
// palm pressed into the pad feels it (the plant's true contact force and its F/T sensor), the pad
// and the tools are drawn where they are, and a bad name is refused.
#include <limits>

#include <gtest/gtest.h>

#include <fictel/sim/arm_plant.h>
#include <fictel/sim/cut_pad_scene.h>
#include <fictel/sim/sim_error.h>

#include "alloc_counter.h"
#include "plant_test_util.h"

namespace fictel::sim {
namespace {

TEST(CutPadScene, ThePalmPressedIntoThePadFeelsIt) {
  ArmPlant plant(testing::twoArmSceneConfig("scalpel"));
  testing::brakeBothArms(plant);
  // The pad's top 1 mm above the left palm, the palm over its middle; the blade far above it.
  const Vec3 palm = Eigen::Map<const Vec3>(plant.data().site_xpos + 3 * plant.siteId("left_ee"));
  CutPadSetup s;
  s.pad.center = palm + Vec3(0.0, 0.0, 0.001);
  CutPadScene scene(plant, s, "pad");
  // The blade's heading is its site's x axis from the start (a plan is made from it).
  const int blade_site = plant.siteId("right_ee");
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(plant.data().site_xmat +
                                                                         9 * blade_site);
  EXPECT_NEAR((scene.bladeHeading() - R.col(0)).norm(), 0.0, 1e-12);
  plant.setEnvironment(&scene);
  testing::stepBothIdle(plant, 500);

  const double expected = s.pad.modulus_pa * 0.04 * 0.04 / s.pad.thickness_m * 0.001;
  EXPECT_NEAR(scene.forceOnArm(0).z(), expected, 2e-3 * expected);  // the braked arm yields µm
  EXPECT_NEAR(scene.forceOnArm(0).head<2>().norm(), 0.0, 1e-12);
  EXPECT_EQ(scene.forceOnArm(1).norm(), 0.0);  // the blade is nowhere near the pad's top
  EXPECT_NEAR((plant.contactForce(0) - scene.forceOnArm(0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((plant.state(0).wrench_flange.head<3>() - scene.forceOnArm(0)).norm(), 0.0, 0.05);
  // Drawn: the pad at its top centre, the palm on its tool; no incision, no mark.
  const mjModel& m = plant.model();
  const int pad = m.body_mocapid[mj_name2id(&m, mjOBJ_BODY, "pad")];
  EXPECT_NEAR((Eigen::Map<const Vec3>(plant.data().mocap_pos + 3 * pad) - s.pad.center).norm(), 0.0,
              1e-12);
  const int hand = m.body_mocapid[mj_name2id(&m, mjOBJ_BODY, "palm")];
  EXPECT_NEAR((Eigen::Map<const Vec3>(plant.data().mocap_pos + 3 * hand) - palm).norm(), 0.0, 1e-5);
  EXPECT_EQ(scene.markCapacity(), s.max_marks);
  EXPECT_EQ(scene.marksPlaced(), 0u);

  std::size_t allocations = 0, env_alloc = 0;
  {
    const fictel::testing::AllocationGuard guard;
    testing::stepBothIdle(plant, 10);
    allocations = guard.count();
  }
  {
    const fictel::testing::AllocationGuard guard;
    scene.apply(plant);
    env_alloc = guard.count();
  }
  EXPECT_EQ(env_alloc, 0u);
  EXPECT_EQ(allocations, 0u);
}

TEST(CutPadScene, RefusesABadNameOrPadNamingTheField) {
  ArmPlant plant(testing::twoArmSceneConfig("scalpel"));
  const auto error = [&](const CutPadSetup& s) {
    try {
      CutPadScene scene(plant, s, "pad");
    } catch (const SimError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CutPadSetup s;
  s.palm_body = "glove";
  EXPECT_NE(error(s).find("pad.palm_body"), std::string::npos);
  s = {};
  s.blade_body = "right_link7";  // a body, not a mocap one
  EXPECT_NE(error(s).find("pad.blade_body"), std::string::npos);
  s = {};
  s.tool_sites[1] = "scalpel_tip";
  EXPECT_NE(error(s).find("pad.tool_sites"), std::string::npos);
  s = {};
  s.pad.thickness_m = 0.0;
  EXPECT_NE(error(s).find("pad.pad.thickness_m"), std::string::npos);
}

}  // namespace
}  // namespace fictel::sim
