// The layered gel phantom: a stiffening series of gel columns under the probe, stiffer over an
// inclusion, softest layer squeezed most, never pulling, and its force the plant's true contact.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <fictel/sim/arm_plant.h>
#include <fictel/sim/gel_phantom.h>
#include <fictel/sim/sim_error.h>

#include "alloc_counter.h"
#include "plant_test_util.h"

namespace fictel::sim {
namespace {

ArmPlantConfig ultrasoundScene() {
  return testing::sceneConfig("ultrasound");
}

// configs/scenarios/ultrasound.yaml's phantom, its top `top_z`.
GelPhantomParams phantom(double top_z = 0.49) {
  GelPhantomParams p;
  p.top_center_W = Vec3(0.554, 0.0, top_z);
  p.layers = {{0.02, 6.0e3, 0.8}, {0.02, 24.3e3, 0.8}, {0.02, 54.0e3, 0.8}};
  p.inclusions = {{Vec3(0.554, 0.035, 0.46), 0.008, 1.5e5}};
  return p;
}

void brake(ArmPlant& plant) {
  JointVec nan = JointVec::Zero();
  nan[0] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_FALSE(plant.step(nan));
}

TEST(GelPhantom, AStiffeningSeriesOfGelColumns) {
  ArmPlant plant(ultrasoundScene());
  const GelPhantom gel(plant, phantom(), "phantom");
  const GelPhantomParams p = phantom();
  const double area = (p.probe_length_m + p.spread_m) * (p.probe_width_m + p.spread_m);
  double compliance = 0.0;
  for (const PhantomLayer& l : p.layers) compliance += l.thickness_m / (l.youngs_pa * area);
  // Small indentations: the layers' springs in series (away from the inclusion).
  const double x = 0.554, y = -0.06;
  EXPECT_NEAR(gel.normalForce(1e-5, x, y) / 1e-5, 1.0 / compliance, 1e-3 / compliance);
  EXPECT_EQ(gel.normalForce(0.0, x, y), 0.0);
  EXPECT_EQ(gel.normalForce(-0.01, x, y), 0.0);  // above the gel: it never pulls
  // Increasing, continuous and stiffening (the secant grows) up to the clinical forces.
  double last = 0.0, last_secant = 0.0;
  for (double d = 5e-4; d < 0.035; d += 5e-4) {
    const double f = gel.normalForce(d, x, y);
    ASSERT_GT(f, last) << d;
    ASSERT_LT(f - last, 5.0) << d;  // no jump over half a millimetre
    ASSERT_GE(f / d, last_secant - 1e-9) << d;
    last = f;
    last_secant = f / d;
  }
  // The figures of the scenario: ≈ 10 N at 1.5 cm, the 35 N ceiling within 6 cm of gel.
  EXPECT_NEAR(gel.normalForce(0.015, x, y), 10.0, 3.0);
  EXPECT_GT(gel.normalForce(0.035, x, y), 35.0);
}

TEST(GelPhantom, StifferOverAnInclusionOnlyNearIt) {
  ArmPlant plant(ultrasoundScene());
  const GelPhantom gel(plant, phantom(), "phantom");
  const double over = gel.normalForce(0.01, 0.554, 0.035);
  const double beside = gel.normalForce(0.01, 0.554, -0.06);
  EXPECT_GT(over, 1.2 * beside);
  EXPECT_NEAR(gel.normalForce(0.01, 0.554, 0.035 + 0.06), beside, 1e-3 * beside);
  EXPECT_GT(gel.layerModulus(1, 0.554, 0.035), 2.0 * 24.3e3);  // the layer it sits in
  EXPECT_DOUBLE_EQ(gel.layerModulus(0, 0.554, 0.035), 6.0e3);  // not the one above it
}

TEST(GelPhantom, PressedTheSoftestLayerGivesMostAndTheGelPushesTheToolUp) {
  ArmPlant plant(ultrasoundScene());
  const int ee = plant.siteId("ee");
  const double tool_z = plant.data().site_xpos[3 * ee + 2];
  GelPhantom gel(plant, phantom(tool_z + 0.012), "phantom");  // the probe 12 mm into the gel
  plant.setEnvironment(&gel);
  brake(plant);
  const PhantomContact& c = gel.contact();
  ASSERT_TRUE(c.in_contact);
  EXPECT_NEAR(c.indentation_m, 0.012, 1e-4);
  EXPECT_GT(c.layer_compression_m[0], c.layer_compression_m[1]);
  EXPECT_GT(c.layer_compression_m[1], c.layer_compression_m[2]);
  EXPECT_NEAR(c.layer_compression_m[0] + c.layer_compression_m[1] + c.layer_compression_m[2],
              c.indentation_m, 1e-9);
  // The true contact force is the gel's, upward, the probe at rest (no friction, no viscosity).
  EXPECT_NEAR(plant.contactForce().z(), c.normal_force_n, 1e-9);
  EXPECT_NEAR(plant.contactForce().head<2>().norm(), 0.0, 1e-9);
  EXPECT_GT(c.normal_force_n, 3.0);
}

TEST(GelPhantom, OutsideItsFootprintThereIsNoGel) {
  ArmPlant plant(ultrasoundScene());
  const int ee = plant.siteId("ee");
  const Vec3 tool = Eigen::Map<const Vec3>(plant.data().site_xpos + 3 * ee);
  GelPhantomParams p = phantom(tool.z() + 0.01);
  p.top_center_W.y() = tool.y() + p.half_y_m + 0.01;  // the block beside the probe
  GelPhantom gel(plant, p, "phantom");
  plant.setEnvironment(&gel);
  brake(plant);
  EXPECT_FALSE(gel.contact().in_contact);
  EXPECT_EQ(plant.contactForce().norm(), 0.0);
}

TEST(GelPhantom, ItsStepAllocatesNothing) {
  ArmPlant plant(ultrasoundScene());
  const int ee = plant.siteId("ee");
  GelPhantom gel(plant, phantom(plant.data().site_xpos[3 * ee + 2] + 0.01), "phantom");
  plant.setEnvironment(&gel);
  brake(plant);
  testing::AllocationGuard guard;
  for (int k = 0; k < 1000; ++k) plant.step(JointVec::Zero());
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_TRUE(gel.contact().in_contact);
}

TEST(GelPhantom, BadLayersAndInclusionsAreNamed) {
  ArmPlant plant(ultrasoundScene());
  GelPhantomParams p = phantom();
  p.layers[1].youngs_pa = -1.0;
  try {
    GelPhantom gel(plant, p, "phantom");
    FAIL();
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("phantom.layers[1].youngs_pa"), std::string::npos);
  }
  p = phantom();
  p.layers.clear();
  EXPECT_THROW(GelPhantom(plant, p, "phantom"), SimError);
  p = phantom();
  p.inclusions[0].radius_m = 0.0;
  try {
    GelPhantom gel(plant, p, "phantom");
    FAIL();
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("phantom.inclusions[0].radius_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace fictel::sim
