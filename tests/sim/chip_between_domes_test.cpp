// The chip between two domes, without MuJoCo: Hertz's law, the equilibrium of a squeezed chip,
// friction that holds up to μ·F_n and no further, a chip that breaks past its squeeze, energy
// that never grows, and the domes' readings.
#include <cmath>

#include <gtest/gtest.h>

#include <fictel/sim/chip_between_domes.h>
#include <fictel/sim/tactile_dome.h>

#include "alloc_counter.h"

namespace fictel::sim {
namespace {

constexpr double kDt = 1e-3;

// Two still domes on either side of a chip at the origin, each pressing it `depth`.
std::array<DomeMotion, 2> stillDomes(const TactileDomeParams& d, const ChipParams& c,
                                     double depth) {
  const double gap = d.radius_m + c.half_thickness_m - depth;
  std::array<DomeMotion, 2> m;
  m[0].center = Vec3(0.0, -gap, 0.0);
  m[1].center = Vec3(0.0, gap, 0.0);
  return m;
}

ChipBetweenDomes chipBetween(const std::array<DomeMotion, 2>& m, const ChipParams& c = {},
                             const TactileDomeParams& d = {}, const Vec3& g = Vec3::Zero()) {
  return ChipBetweenDomes(c, d, Vec3::Zero(), {m[0].center, m[1].center}, g);
}

TEST(TactileDome, FollowsHertzsLawAndNeverPulls) {
  TactileDomeParams p;
  const double k = 4.0 / 3.0 * p.modulus_pa * std::sqrt(p.radius_m);
  EXPECT_NEAR(p.stiffness(), k, 1e-9);
  EXPECT_NEAR(domeNormalForce(p, 0.002, 0.0), k * std::pow(0.002, 1.5), 1e-12);
  // Doubling the depth multiplies the force by 2^1.5.
  EXPECT_NEAR(domeNormalForce(p, 0.004, 0.0) / domeNormalForce(p, 0.002, 0.0), std::pow(2.0, 1.5),
              1e-9);
  EXPECT_EQ(domeNormalForce(p, -0.001, 0.0), 0.0);
  EXPECT_EQ(domeNormalForce(p, 0.002, -10.0), 0.0);  // a fast release never pulls
  EXPECT_GT(domeNormalForce(p, 0.002, 0.1), domeNormalForce(p, 0.002, 0.0));
  // A TacTip's scale: about 1 N at a few millimetres.
  EXPECT_GT(domeNormalForce(p, 0.003, 0.0), 0.5);
  EXPECT_LT(domeNormalForce(p, 0.003, 0.0), 2.0);
}

TEST(ChipBetweenDomes, ASqueezedChipStaysCentredAndBothDomesFeelTheSqueeze) {
  const ChipParams c;
  const TactileDomeParams d;
  const auto m = stillDomes(d, c, 0.002);
  ChipBetweenDomes chip = chipBetween(m, c, d);
  chip.releaseHolder();
  for (int k = 0; k < 2000; ++k) chip.step(m, kDt);
  const double f = domeNormalForce(d, 0.002, 0.0);
  EXPECT_LT(chip.position().norm(), 1e-9);
  EXPECT_NEAR(chip.squeeze(), f, 1e-9);
  EXPECT_NEAR(chip.contact(0).force_on_dome.y(), -f, 1e-9);  // the left dome is pushed to −y
  EXPECT_NEAR(chip.contact(1).force_on_dome.y(), f, 1e-9);
  EXPECT_FALSE(chip.broken());
}

TEST(ChipBetweenDomes, FrictionHoldsThePushUpToTheConeAndNotBeyond) {
  const ChipParams c;
  const TactileDomeParams d;
  const auto m = stillDomes(d, c, 0.002);
  const double cone = 2.0 * d.friction * domeNormalForce(d, 0.002, 0.0);  // two contacts
  {
    ChipBetweenDomes chip = chipBetween(m, c, d);
    chip.releaseHolder();
    // Leaned on slowly (a sudden push overshoots the stick and slips).
    for (int k = 0; k < 2000; ++k) {
      chip.setPush(Vec3(0.9 * cone * std::min(1.0, k / 1000.0), 0.0, 0.0));
      chip.step(m, kDt);
    }
    // Stuck: the skin stretches by push / (2 k_t) and the chip stays.
    EXPECT_NEAR(chip.position().x(), 0.9 * cone / (2.0 * d.shear_stiffness_n_m), 1e-6);
    EXPECT_LT(chip.velocity().norm(), 1e-6);
  }
  {
    ChipBetweenDomes chip = chipBetween(m, c, d);
    chip.releaseHolder();
    chip.setPush(Vec3(1.1 * cone, 0.0, 0.0));
    for (int k = 0; k < 200; ++k) chip.step(m, kDt);
    EXPECT_GT(chip.position().x(), 0.01);  // it slides out of the grasp
  }
}

TEST(ChipBetweenDomes, TheHolderKeepsAChipNoDomeTouchesAndLetsGoOnRelease) {
  const ChipParams c;
  const TactileDomeParams d;
  std::array<DomeMotion, 2> apart = stillDomes(d, c, -0.01);
  ChipBetweenDomes chip = chipBetween(apart, c, d, Vec3(0.0, 0.0, -9.81));
  for (int k = 0; k < 1000; ++k) chip.step(apart, kDt);
  EXPECT_NEAR(chip.position().z(), -c.mass_kg * 9.81 / c.holder_stiffness_n_m, 1e-6);
  EXPECT_FALSE(chip.contact(0).touching);
  chip.releaseHolder();
  for (int k = 0; k < 100; ++k) chip.step(apart, kDt);
  EXPECT_LT(chip.position().z(), -0.04);  // falls: ½·g·0.1² ≈ 5 cm
}

TEST(ChipBetweenDomes, BreaksWhenTheSqueezePassesItsStrengthAndIsOutOfTheTaskThen) {
  const ChipParams c;
  const TactileDomeParams d;
  // The domes close in at 5 mm/s from touching: the squeeze rises until it breaks the chip.
  std::array<DomeMotion, 2> m = stillDomes(d, c, 0.0);
  m[0].velocity = Vec3(0.0, 0.005, 0.0);
  m[1].velocity = Vec3(0.0, -0.005, 0.0);
  ChipBetweenDomes chip = chipBetween(m, c, d);
  int k = 0;
  for (; k < 5000 && !chip.broken(); ++k) {
    chip.step(m, kDt);
    for (int h = 0; h < 2; ++h) m[h].center += kDt * m[h].velocity;
  }
  ASSERT_TRUE(chip.broken());
  EXPECT_GT(chip.maxSqueeze(), c.break_force_n);
  EXPECT_LT(chip.maxSqueeze(), c.break_force_n + 0.05);  // caught as it passed
  // The depth at which Hertz's law gives the break force, reached at 5 mm/s.
  const double depth = std::pow(c.break_force_n / d.stiffness(), 2.0 / 3.0);
  EXPECT_NEAR(k * kDt, depth / 0.005, 0.05);
  chip.step(m, kDt);
  EXPECT_EQ(chip.contact(0).force_on_dome.norm(), 0.0);
  EXPECT_EQ(chip.squeeze(), 0.0);
}

TEST(ChipBetweenDomes, AChipThrownBetweenStillDomesNeverGainsEnergy) {
  const ChipParams c;
  TactileDomeParams d;
  const auto m = stillDomes(d, c, 0.001);
  for (double damping : {0.0, 1.0}) {
    d.damping_s_m = damping;
    ChipBetweenDomes chip = chipBetween(m, c, d);
    chip.releaseHolder();
    // A sideways and normal kick: slides on the skin, bounces between the domes.
    chip.setPush(Vec3(0.2, 0.3, 0.0));
    chip.step(m, kDt);
    chip.setPush(Vec3::Zero());
    chip.step(m, kDt);
    const double e0 = chip.energy();
    ASSERT_GT(e0, 1e-6);
    double e_max = e0;
    for (int k = 0; k < 3000; ++k) {
      chip.step(m, kDt);
      e_max = std::max(e_max, chip.energy());
    }
    EXPECT_LE(e_max, 1.02 * e0) << "damping " << damping;  // the integrator's few per cent
    EXPECT_LT(chip.energy(), e0) << "damping " << damping;
  }
}

TEST(ChipBetweenDomes, StepAllocatesNothing) {
  const ChipParams c;
  const TactileDomeParams d;
  const auto m = stillDomes(d, c, 0.002);
  ChipBetweenDomes chip = chipBetween(m, c, d);
  TactileReading reading(d, 7);
  std::size_t allocations = 0;
  {
    const fictel::testing::AllocationGuard guard;
    for (int k = 0; k < 100; ++k) {
      chip.step(m, kDt);
      reading.update(k * kDt, chip.contact(0).depth, chip.contact(0).normal, chip.contact(0).shear);
    }
    allocations = guard.count();
  }
  EXPECT_EQ(allocations, 0u);
}

TEST(TactileReading, ReadsTheContactForceThroughItsCalibrationWithNoiseAtItsFrameRate) {
  TactileDomeParams d;
  d.scale_error = 0.05;
  TactileReading r(d, 3);
  const Vec3 n = -Vec3::UnitY();
  const double depth = 0.002;
  const double truth = domeNormalForce(d, depth, 0.0);
  double sum = 0.0, sq = 0.0;
  int frames = 0;
  Vec3 last = Vec3::Constant(1e9);
  for (int k = 0; k < 20000; ++k) {
    const Vec3& f = r.update(k * kDt, depth, n, Vec3::Zero());
    if (f != last) {  // a new frame
      ++frames;
      sum += f.dot(n);
      sq += f.dot(n) * f.dot(n);
      last = f;
    }
  }
  EXPECT_NEAR(frames, 20.0 * d.frame_rate_hz, 2.0);
  const double mean = sum / frames, sd = std::sqrt(sq / frames - mean * mean);
  EXPECT_NEAR(mean, 1.05 * truth, 0.005);  // 5 % high: its calibration
  // σ_F ≈ dF/dδ·σ_δ = 1.5·k·√δ·σ_δ.
  EXPECT_NEAR(sd, 1.05 * 1.5 * d.stiffness() * std::sqrt(depth) * d.depth_noise_m, 0.003);
  EXPECT_EQ(r.update(30.0, 0.0, n, Vec3::Zero()).norm(), 0.0);  // untouched: zero
}

TEST(TactileReading, ShearIsReadInTheSkinsPlaneOnly) {
  TactileDomeParams d;
  d.depth_noise_m = 0.0;
  d.shear_noise_m = 0.0;
  TactileReading r(d, 3);
  const Vec3 n = -Vec3::UnitY();
  const Vec3& f = r.update(0.0, 0.002, n, Vec3(0.001, 0.0, 0.0));
  EXPECT_NEAR(f.x(), d.shear_stiffness_n_m * 0.001, 1e-12);
  EXPECT_NEAR(f.dot(n), domeNormalForce(d, 0.002, 0.0), 1e-12);
}

TEST(ChipParams, NameTheBadField) {
  ChipParams c;
  c.break_force_n = -1.0;
  EXPECT_NE(c.validate("chip").find("chip.break_force_n"), std::string::npos);
  c = ChipParams{};
  c.normal.setZero();
  EXPECT_NE(c.validate("chip").find("chip.normal"), std::string::npos);
  TactileDomeParams d;
  d.modulus_pa = std::nan("");
  EXPECT_NE(d.validate("dome").find("dome.modulus_pa"), std::string::npos);
}

}  // namespace
}  // namespace fictel::sim
