// What makes the simulated Panda realistic beyond its dynamics: the true contact force (ground
// truth for metrics), the Cartesian collision reflex, and noisy, biased sensors.
#include <cmath>
#include <fstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fictel/sim/arm_plant.h>

#include "plant_test_util.h"

namespace fictel::sim {
namespace {

// The Panda at home with a table top 1.4 cm under its finger tips.
std::string writeTableScene() {
  std::string xml = testing::readFile(testing::pandaModelPath());
  xml.insert(xml.rfind("</worldbody>"),
             "<geom name=\"table\" type=\"box\" pos=\"0.554 0 0.49\" size=\"0.1 0.1 0.01\"/>\n");
  // One file per test and process: ctest runs the tests of this file in parallel processes.
  const std::string path = ::testing::TempDir() + "/fictel_table_scene_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           std::to_string(::getpid()) + ".xml";
  std::ofstream(path) << xml;
  return path;
}

// Pushes the tool down with `push_n` through its ee site under a zero torque command and returns
// the plant after `steps` ms.
void pressOnTable(ArmPlant& plant, double push_n, int steps) {
  const Vec6 w = (Vec6() << 0.0, 0.0, -push_n, 0.0, 0.0, 0.0).finished();
  ASSERT_TRUE(plant.setExternalWrench(plant.siteId("ee"), w));
  for (int k = 0; k < steps; ++k) plant.step(JointVec::Zero());
}

TEST(ContactForce, IsZeroInFreeSpaceAndBalancesAPushOnTheTable) {
  ArmPlantConfig cfg;
  cfg.model_path = writeTableScene();
  ArmPlant plant(cfg);
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(plant.step(JointVec::Zero()));
  EXPECT_EQ(plant.contactForce().norm(), 0.0);
  pressOnTable(plant, 30.0, 3000);
  ASSERT_FALSE(plant.faulted()) << plant.fault().message();
  const Vec3 f = plant.contactForce();
  std::printf("[measured] 30 N push on the table, settled: contact force (%.2f, %.2f, %.2f) N\n",
              f.x(), f.y(), f.z());
  // The table pushes the tool up; the joints (zero command, friction) carry a little of the push.
  EXPECT_GT(f.z(), 25.0);
  EXPECT_LT(f.z(), 35.0);
  EXPECT_LT(f.head<2>().norm(), 0.2 * f.z());
}

TEST(CollisionReflex, TripsAboveItsThresholdAndNotBelow) {
  // The uncontrolled 1.4 cm drop under a 30 N push peaks near 110 N on impact (filtered): above
  // 200 N nothing trips, at 20 N the steady press does.
  for (const double limit : {20.0, 200.0}) {
    ArmPlantConfig cfg;
    cfg.model_path = writeTableScene();
    cfg.collision.force_limit_n = limit;
    ArmPlant plant(cfg);
    pressOnTable(plant, 30.0, 3000);
    SCOPED_TRACE(limit);
    if (limit < 30.0) {
      ASSERT_TRUE(plant.faulted());
      EXPECT_EQ(plant.fault().kind, FaultKind::kCollision);
      EXPECT_NE(plant.fault().message().find("collision reflex"), std::string_view::npos);
    } else {
      EXPECT_FALSE(plant.faulted()) << plant.fault().message();
    }
  }
}

TEST(CollisionReflex, RejectsBadSettingsByName) {
  ArmPlantConfig cfg;
  cfg.collision.force_limit_n = -1.0;
  EXPECT_THROW(
      {
        try {
          ArmPlant plant(cfg);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("collision.force_limit_n"), std::string::npos);
          throw;
        }
      },
      std::runtime_error);
  cfg = {};
  cfg.sensor_noise.qd_std = std::nan("");
  EXPECT_THROW(ArmPlant plant(cfg), std::runtime_error);
}

TEST(SensorNoise, HasTheConfiguredSpreadAndBiasAndIsSeeded) {
  ArmPlantConfig cfg;
  cfg.sensor_noise.qd_std = 0.002;
  cfg.sensor_noise.tau_std = 0.05;
  cfg.sensor_noise.ft_force_std = 0.2;
  cfg.sensor_noise.ft_force_bias = Vec3(0.4, -0.3, 0.6);
  cfg.sensor_noise.seed = 3;
  ArmPlant a(cfg), b(cfg);
  cfg.sensor_noise.seed = 4;
  ArmPlant c(cfg);
  testing::HoldController hold(robot::panda::kHome);
  constexpr int n = 5000;
  double qd_sum = 0.0, qd_sq = 0.0;
  Vec3 f_sum = Vec3::Zero();
  bool same = true, differs = false;
  for (int k = 0; k < n; ++k) {
    const JointVec tau = hold(a.state());
    ASSERT_TRUE(a.step(tau) && b.step(tau) && c.step(tau));
    // The true joint velocity at rest is ~0: the reading is the noise.
    const double e = a.state().qd[6];
    qd_sum += e;
    qd_sq += e * e;
    f_sum += a.state().wrench_flange.head<3>();
    same = same && a.state().qd == b.state().qd;
    differs = differs || a.state().qd != c.state().qd;
  }
  const double mean = qd_sum / n, sd = std::sqrt(qd_sq / n - mean * mean);
  std::printf("[measured] q̇7 noise: mean %.2e, σ %.2e rad/s (set 2e-3)\n", mean, sd);
  EXPECT_NEAR(sd, 0.002, 0.0002);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.002 / std::sqrt(n) + 1e-4);
  const Vec3 f_mean = f_sum / n;
  EXPECT_LT((f_mean - Vec3(0.4, -0.3, 0.6)).norm(), 0.05);  // the bias, not the noise
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace fictel::sim
