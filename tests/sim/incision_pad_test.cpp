#include <cmath>

#include <gtest/gtest.h>

#include <fictel/sim/incision_pad.h>

#include "alloc_counter.h"

namespace fictel::sim {
namespace {

constexpr double kDt = 1e-3;
const Vec3 kGravity(0.0, 0.0, -9.81);

IncisionPadParams padAtOrigin() {
  IncisionPadParams p;
  p.center = Vec3::Zero();  // the pad frame is the world's
  return p;
}

// A blade driven along a path (the pad's forces do not move it), heading c.
struct Driver {
  IncisionPad pad;
  double t = 0.0;
  ToolPoint palm{Vec3(0.0, 0.05, 0.05), Vec3::Zero()};  // above the pad, not touching
  explicit Driver(const IncisionPadParams& p = padAtOrigin()) : pad(p, kGravity) {}
  // Moves the tip from `from` to `to` at `speed` [m/s]; returns the largest |force|.
  double move(const Vec3& from, const Vec3& to, double speed, const Vec3& heading) {
    const double len = (to - from).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / speed / kDt)));
    const Vec3 v = (to - from) / (n * kDt);
    double peak = 0.0;
    for (int k = 0; k < n; ++k) {
      pad.step({from + (to - from) * (static_cast<double>(k) / n), v}, heading, palm, t, kDt);
      peak = std::max(peak, pad.forceOnBlade().norm());
      t += kDt;
    }
    return peak;
  }
};

TEST(IncisionPad, TheTipIndentsTheSurfaceUntilItPunctures) {
  Driver d;
  const IncisionPadParams& p = d.pad.params();
  const double below = 0.5 * p.puncture_force_n / p.indent_stiffness_n_m;  // half the force
  d.move(Vec3(0, 0, 0.002), Vec3(0, 0, -below), 0.001, Vec3::UnitX());
  EXPECT_FALSE(d.pad.bladeIn());
  d.pad.step({Vec3(0, 0, -below), Vec3::Zero()}, Vec3::UnitX(), d.palm, d.t, kDt);
  EXPECT_NEAR(d.pad.forceOnBlade().z(), 0.5 * p.puncture_force_n, 1e-12);  // k_ind·δ, up
  EXPECT_EQ(d.pad.incisions(), 0u);
  d.move(Vec3(0, 0, -below), Vec3(0, 0, -2.1 * below), 0.001, Vec3::UnitX());
  EXPECT_TRUE(d.pad.bladeIn());
  EXPECT_EQ(d.pad.incisions(), 1u);
  EXPECT_TRUE(d.pad.incision(0).open);
  // Out again: the incision ends.
  d.move(Vec3(0, 0, -2.1 * below), Vec3(0, 0, 0.001), 0.01, Vec3::UnitX());
  EXPECT_FALSE(d.pad.bladeIn());
  EXPECT_FALSE(d.pad.incision(0).open);
}

// Drawn forward at a steady depth the blade meets f_L·L, along the edge's normal (back and up),
// and the pad records a straight incision as long as the stroke.
TEST(IncisionPad, ASteadyCutMeetsTheForcePerEngagedLength) {
  Driver d;
  const IncisionPadParams& p = d.pad.params();
  const double depth = 0.004;
  d.move(Vec3(-0.03, 0, 0.001), Vec3(-0.03, 0, -0.007), 0.01, Vec3::UnitX());   // punctures
  d.move(Vec3(-0.03, 0, -0.007), Vec3(-0.03, 0, -depth), 0.01, Vec3::UnitX());  // back up to 4 mm
  ASSERT_TRUE(d.pad.bladeIn());
  d.move(Vec3(-0.03, 0, -depth), Vec3(0.03, 0, -depth), 0.015, Vec3::UnitX());
  const double L = depth / std::sin(p.blade_angle_rad);
  EXPECT_NEAR(d.pad.engagedLength(), L, 1e-12);
  const Vec3 f = d.pad.forceOnBlade();
  const double expected =
      p.cut_force_n_m * L * std::tanh(0.015 * std::sin(p.blade_angle_rad) / p.speed_scale_m_s);
  EXPECT_NEAR(-f.x(), expected * std::sin(p.blade_angle_rad), 1e-9);
  EXPECT_NEAR(f.z(), expected * std::cos(p.blade_angle_rad), 1e-9);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  EXPECT_NEAR(f.norm() / (1e3 * L), 0.17, 0.001);  // [N per mm of edge], REFERENCE §6
  d.move(Vec3(0.03, 0, -depth), Vec3(0.03, 0, 0.002), 0.01, Vec3::UnitX());
  ASSERT_EQ(d.pad.incisions(), 1u);
  const Incision& cut = d.pad.incision(0);
  const Vec2 a = d.pad.points()[cut.first], b = d.pad.points()[cut.first + cut.count - 1];
  EXPECT_NEAR((b - a).norm(), 0.06, 0.001);
  for (std::size_t i = cut.first; i < cut.first + cut.count; ++i) {
    EXPECT_NEAR(d.pad.points()[i].y(), 0.0, 1e-12);
  }
  EXPECT_EQ(d.pad.cutAt(Vec2(0.0, 0.0)), 1);
  EXPECT_EQ(d.pad.cutAt(Vec2(0.0, 0.01)), 0);
  EXPECT_GT(cut.peak_force_n, f.norm() - 1e-9);
}

// Cutting dissipates: the cutting force never does positive work on the blade, whichever way it
// moves in the slit (the lateral spring stores at most ½·E·L·y²).
TEST(IncisionPad, TheCuttingForceNeverPushesTheBladeAlong) {
  Driver d;
  d.move(Vec3(0, 0, 0.001), Vec3(0, 0, -0.007), 0.01, Vec3::UnitX());
  ASSERT_TRUE(d.pad.bladeIn());
  std::uint64_t seed = 7;
  const auto uniform = [&] {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(seed >> 11) / 9007199254740992.0 * 2.0 - 1.0;
  };
  Vec3 x(0, 0, -0.005);
  for (int k = 0; k < 3000; ++k) {
    Vec3 v(0.02 * uniform(), 0.0, 0.01 * uniform());  // along the blade's plane: no lateral term
    if (x.z() + v.z() * kDt > -0.0005 || x.z() + v.z() * kDt < -0.009) v.z() = -v.z();
    d.pad.step({x, v}, Vec3::UnitX(), d.palm, d.t, kDt);
    ASSERT_LE(d.pad.forceOnBlade().dot(v), 1e-12) << k;
    x += v * kDt;
    d.t += kDt;
  }
}

// Moved sideways in its slit the blade is held by the walls: E·L per metre of offset.
TEST(IncisionPad, TheSlitHoldsTheBladeSideways) {
  Driver d;
  const IncisionPadParams& p = d.pad.params();
  d.move(Vec3(0, 0, 0.001), Vec3(0, 0, -0.007), 0.01, Vec3::UnitX());
  d.move(Vec3(0, 0, -0.007), Vec3(0, 0, -0.004), 0.01, Vec3::UnitX());
  d.move(Vec3(0, 0, -0.004), Vec3(0, 0.001, -0.004), 0.0001, Vec3::UnitX());
  const double L = 0.004 / std::sin(p.blade_angle_rad);
  EXPECT_NEAR(d.pad.forceOnBlade().y(),
              -(p.modulus_pa * L * 0.001 + p.lateral_damping_ns_m2 * L * 0.0001),
              1e-3 * p.modulus_pa * L * 0.001);
}

// A blade turned as it cuts bends its incision: the slit follows it, and the walls do not hold
// it back for long.
TEST(IncisionPad, ATurnedBladeCutsACurve) {
  Driver d;
  d.move(Vec3(-0.03, 0, 0.001), Vec3(-0.03, 0, -0.007), 0.01, Vec3::UnitX());
  d.move(Vec3(-0.03, 0, -0.007), Vec3(-0.03, 0, -0.004), 0.01, Vec3::UnitX());
  const Vec3 heading(std::cos(0.3), std::sin(0.3), 0.0);
  d.move(Vec3(-0.03, 0, -0.004), Vec3(-0.03, 0, -0.004) + 0.04 * heading, 0.015, heading);
  EXPECT_LT(
      std::abs(d.pad.forceOnBlade().y() * std::cos(0.3) - d.pad.forceOnBlade().x() * std::sin(0.3)),
      0.02);  // the lateral force has relaxed: the slit runs along the new heading
  const Incision& cut = d.pad.incision(0);
  EXPECT_NEAR(d.pad.points()[cut.first + cut.count - 1].y(), 0.04 * std::sin(0.3), 1e-4);
}

// A cut across an earlier incision meets a weakened pad there, and knows it crossed.
TEST(IncisionPad, ACrossedIncisionWeakensThePad) {
  Driver d;
  const IncisionPadParams& p = d.pad.params();
  const auto cut = [&](const Vec3& from, const Vec3& to, const Vec3& heading) {
    d.move(from + Vec3(0, 0, 0.001), from + Vec3(0, 0, -0.007), 0.01, heading);
    d.move(from + Vec3(0, 0, -0.007), from + Vec3(0, 0, -0.004), 0.01, heading);
    d.move(from + Vec3(0, 0, -0.004), to + Vec3(0, 0, -0.004), 0.015, heading);
    d.move(to + Vec3(0, 0, -0.004), to + Vec3(0, 0, 0.002), 0.01, heading);
  };
  cut(Vec3(-0.03, 0, 0), Vec3(0.03, 0, 0), Vec3::UnitX());
  // The second, along y, through x = 0: the force where it crosses.
  d.move(Vec3(0, -0.03, 0.001), Vec3(0, -0.03, -0.007), 0.01, Vec3::UnitY());
  d.move(Vec3(0, -0.03, -0.007), Vec3(0, -0.03, -0.004), 0.01, Vec3::UnitY());
  double before = 0.0, in = 1e9;
  bool crossed = false;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const Vec3 x(0, -0.03 + 0.06 * k / n, -0.004);
    d.pad.step({x, Vec3(0, 0.015, 0)}, Vec3::UnitY(), d.palm, d.t, kDt);
    d.t += kDt;
    if (d.pad.crossing()) {
      crossed = true;
      in = std::min(in, d.pad.forceOnBlade().norm());
    } else if (x.y() < -0.01) {
      before = d.pad.forceOnBlade().norm();
    }
  }
  EXPECT_TRUE(crossed);
  EXPECT_NEAR(in / before, p.crossed_strength, 0.02);
  EXPECT_EQ(d.pad.incisions(), 2u);
  EXPECT_EQ(d.pad.cutAt(Vec2(0.0, 0.0)), 1);  // the first cut keeps its cell
  EXPECT_EQ(d.pad.cutAt(Vec2(0.0, -0.02)), 2);
}

// Without the hand the blade's pull slides the pad on its tray; held down by the palm it does
// not, and the palm takes what the tray cannot.
TEST(IncisionPad, ThePalmHoldsThePadAgainstTheBladesPull) {
  IncisionPadParams p = padAtOrigin();
  p.cut_force_n_m = 2000.0;  // a blunt blade: its pull beats the tray's friction
  for (const bool held : {false, true}) {
    Driver d(p);
    if (held) d.palm.position = Vec3(0.0, 0.05, -0.0004);  // pressing ≈ 10 N
    d.move(Vec3(-0.03, 0, 0.001), Vec3(-0.03, 0, -0.007), 0.01, Vec3::UnitX());
    d.move(Vec3(-0.03, 0, -0.007), Vec3(-0.03, 0, -0.006), 0.01, Vec3::UnitX());
    double palm_pull = 0.0;
    for (int k = 0; k < 2000; ++k) {
      d.pad.step({Vec3(-0.03 + 0.015 * k * kDt, 0, -0.006), Vec3(0.015, 0, 0)}, Vec3::UnitX(),
                 d.palm, d.t, kDt);
      d.t += kDt;
      palm_pull = std::max(palm_pull, d.pad.forceOnPalm().x());
    }
    if (held) {
      EXPECT_NEAR(d.pad.forceOnPalm().z(), p.modulus_pa * 0.04 * 0.04 / p.thickness_m * 0.0004,
                  1e-6);
      EXPECT_EQ(d.pad.maxSlip(), 0.0);
      EXPECT_GT(palm_pull, 0.1);  // the tray alone could not hold it
    } else {
      EXPECT_GT(d.pad.maxSlip(), 0.005);  // dragged along
      EXPECT_EQ(d.pad.forceOnPalm().norm(), 0.0);
    }
  }
}

TEST(IncisionPad, StepNeverAllocates) {
  Driver d;
  d.move(Vec3(0, 0, 0.001), Vec3(0, 0, -0.007), 0.01, Vec3::UnitX());
  std::size_t allocations = 0;
  {
    const fictel::testing::AllocationGuard guard;
    d.move(Vec3(0, 0, -0.007), Vec3(0.05, 0.01, -0.004), 0.015, Vec3(1.0, 0.2, 0.0));
    allocations = guard.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(d.pad.points().size(), 100u);
}

TEST(IncisionPad, BadParamsAreNamed) {
  IncisionPadParams p;
  p.modulus_pa = -1.0;
  EXPECT_EQ(p.validate("pad"), "pad.modulus_pa (-1) must be positive");
  p = {};
  p.crossed_strength = 1.5;
  EXPECT_NE(p.validate("pad").find("pad.crossed_strength"), std::string::npos);
  p = {};
  p.incision_width_m = 1e-6;
  EXPECT_NE(p.validate("pad").find("pad.incision_width_m"), std::string::npos);
}

}  // namespace
}  // namespace fictel::sim
