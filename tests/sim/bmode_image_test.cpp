// The synthetic B-mode image: nothing without coupling; once pressed, the layer boundaries where
// the compression puts them, the table's line higher the harder the probe presses, an inclusion
// dark inside; the same state gives the same image.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <fictel/sim/arm_plant.h>
#include <fictel/sim/bmode_image.h>
#include <fictel/sim/gel_phantom.h>

#include "plant_test_util.h"

namespace fictel::sim {
namespace {

double rowMean(const GrayImage& img, int row) {
  double s = 0.0;
  for (int x = 0; x < img.width; ++x) s += img.at(x, row);
  return s / img.width;
}

double meanOver(const GrayImage& img, int x0, int x1, int y0, int y1) {
  double s = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x, ++n) s += img.at(x, y);
  }
  return s / n;
}

struct Pressed {
  ArmPlant plant{testing::sceneConfig("ultrasound")};
  std::unique_ptr<GelPhantom> gel;

  // The phantom placed so that the probe is `depth` into it, the inclusion at `inclusion_y`
  // from the probe's centre line.
  Pressed(double depth, double inclusion_dy) {
    const int ee = plant.siteId("ee");
    const Vec3 tool = Eigen::Map<const Vec3>(plant.data().site_xpos + 3 * ee);
    GelPhantomParams p;
    p.top_center_W = Vec3(tool.x(), tool.y(), tool.z() + depth);
    p.layers = {{0.02, 6.0e3, 0.8}, {0.02, 24.3e3, 0.8}, {0.02, 54.0e3, 0.8}};
    p.inclusions = {
        {Vec3(tool.x(), tool.y() + inclusion_dy, tool.z() + depth - 0.03), 0.008, 1.5e5}};
    gel = std::make_unique<GelPhantom>(plant, p, "phantom");
    plant.setEnvironment(gel.get());
    JointVec nan = JointVec::Zero();
    nan[0] = std::numeric_limits<double>::quiet_NaN();
    plant.step(nan);  // on its brakes, the gel's state computed
  }
  GrayImage image() const { return renderBmode(*gel, gel->contact(), BmodeParams{}); }
};

int brightestRowNear(const GrayImage& img, double depth_m, double window_m) {
  const double dz = BmodeParams{}.depth_m / img.height;
  const int lo = std::max(0, static_cast<int>((depth_m - window_m) / dz));
  const int hi = std::min(img.height - 1, static_cast<int>((depth_m + window_m) / dz));
  int best = lo;
  for (int r = lo; r <= hi; ++r) {
    if (rowMean(img, r) > rowMean(img, best)) best = r;
  }
  return best;
}

TEST(BmodeImage, NoCouplingNoImage) {
  const Pressed air(-0.005, 0.1);  // the probe 5 mm above the gel
  const GrayImage img = air.image();
  ASSERT_EQ(img.width, BmodeParams{}.width_px);
  const Pressed gel(0.012, 0.1);
  EXPECT_LT(meanOver(img, 0, img.width, 0, img.height / 2),
            0.5 * meanOver(gel.image(), 0, img.width, 0, img.height / 2));
}

TEST(BmodeImage, TheBoundariesAreWhereTheCompressionPutsThem) {
  const Pressed p(0.012, 0.1);
  const GrayImage img = p.image();
  const PhantomContact& c = p.gel->contact();
  const double dz = BmodeParams{}.depth_m / img.height;
  double depth = 0.0;
  for (int i = 0; i < 3; ++i) {
    depth += 0.02 - c.layer_compression_m[i];  // the layer's bottom, as squeezed
    EXPECT_NEAR(brightestRowNear(img, depth, 0.004) * dz, depth, 2.0 * dz) << i;
  }
  // Below the table: shadow.
  const int table = static_cast<int>(depth / dz);
  EXPECT_LT(meanOver(img, 0, img.width, table + 10, img.height), 10.0);
}

TEST(BmodeImage, PressingHarderBringsTheTableCloser) {
  const GrayImage light = Pressed(0.006, 0.1).image();
  const GrayImage hard = Pressed(0.02, 0.1).image();
  const auto tableRow = [](const GrayImage& img) { return brightestRowNear(img, 0.05, 0.015); };
  EXPECT_LT(tableRow(hard), tableRow(light) - 20);  // 14 mm more: ≈ 60 rows higher
}

TEST(BmodeImage, AnInclusionUnderTheProbeIsDarkInside) {
  const Pressed over(0.012, 0.0);
  const GrayImage img = over.image();
  const PhantomContact& c = over.gel->contact();
  // Its centre, 3 cm under the undeformed top: 3 cm − the compression of the layers above it
  // (the first, and the second's share above its centre).
  const double centre = 0.03 - c.layer_compression_m[0] - 0.5 * c.layer_compression_m[1];
  const int row = static_cast<int>(centre / (BmodeParams{}.depth_m / img.height));
  const int mid = img.width / 2;
  const double inside = meanOver(img, mid - 10, mid + 10, row - 5, row + 5);
  const double beside = meanOver(img, 0, 20, row - 5, row + 5);
  EXPECT_LT(inside, 0.5 * beside);
  // Away from the slice the layer is plain gel there.
  const GrayImage away = Pressed(0.012, 0.03).image();
  EXPECT_GT(meanOver(away, mid - 10, mid + 10, row - 5, row + 5), 0.7 * beside);
}

TEST(BmodeImage, TheSameStateGivesTheSameImage) {
  const Pressed p(0.01, 0.0);
  EXPECT_EQ(p.image().pixels, p.image().pixels);
}

}  // namespace
}  // namespace fictel::sim
