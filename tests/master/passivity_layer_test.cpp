// The passivity layers' defining properties: TDPA's observed energy never goes negative, the tank
// never leaves [floor, capacity]; both leave a passive (energy-absorbing) force untouched.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <fictel/master/passivity_layer.h>

namespace fictel::master {
namespace {

constexpr double kDt = 1e-3;

PassivityLayer make(PassivityLayerKind kind, PassivityLayerParams p = {}) {
  p.max_damping = 1e9;  // the properties are exact without the device's damping clip
  PassivityLayer l;
  EXPECT_TRUE(l.configure(kind, p, kDt).ok());
  return l;
}

TEST(PassivityLayer, RejectsBadParametersByName) {
  PassivityLayer l;
  PassivityLayerParams p;
  p.tank_max_j = p.tank_floor_j;
  EXPECT_NE(l.configure(PassivityLayerKind::kTank, p, kDt).message().find("passivity.tank_max_j"),
            std::string::npos);
  p = {};
  p.tank_initial_j = 1.0;  // above the capacity
  EXPECT_NE(l.configure(PassivityLayerKind::kTank, p, kDt).message().find("tank_initial_j"),
            std::string::npos);
  p = {};
  p.max_damping = 0.0;
  EXPECT_NE(l.configure(PassivityLayerKind::kTdpa, p, kDt).message().find("max_damping"),
            std::string::npos);
}

// Random forces and velocities: a delayed feedback that is sometimes active, sometimes passive.
template <class Check>
void randomRun(PassivityLayer& l, std::uint32_t seed, Check check) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> f(0.0, 5.0), v(0.0, 0.05);
  Vec3 force = Vec3::Zero(), vel = Vec3::Zero();
  for (int k = 0; k < 20000; ++k) {
    // Smooth signals (a random walk), so active and passive phases last.
    force = 0.99 * force + 0.1 * Vec3(f(rng), f(rng), f(rng));
    vel = 0.99 * vel + 0.1 * Vec3(v(rng), v(rng), v(rng));
    const Vec3 out = l.update(force, vel);
    ASSERT_TRUE(out.allFinite());
    check(force, vel, out);
  }
}

TEST(PassivityLayer, TdpaObservedEnergyNeverGoesNegative) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    PassivityLayer l = make(PassivityLayerKind::kTdpa);
    double ledger = 0.0;  // recomputed from what was rendered
    randomRun(l, seed, [&](const Vec3& f, const Vec3& v, const Vec3& out) {
      ledger -= out.dot(v) * kDt;
      EXPECT_GE(l.energy(), -1e-12);
      EXPECT_NEAR(l.energy(), ledger, 1e-9);
      // Only a damper along v is ever added.
      const Vec3 added = out - f;
      if (added.norm() > 0.0) {
        EXPECT_LT((added - added.dot(v) / v.squaredNorm() * v).norm(), 1e-9);
      }
    });
    EXPECT_GE(l.lowestEnergy(), -1e-12);
  }
}

TEST(PassivityLayer, TheTankStaysWithinItsFloorAndCapacity) {
  PassivityLayerParams p;
  p.tank_initial_j = 0.05;
  p.tank_max_j = 0.2;
  p.tank_floor_j = 0.01;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    PassivityLayer l = make(PassivityLayerKind::kTank, p);
    randomRun(l, seed, [&](const Vec3&, const Vec3&, const Vec3&) {
      EXPECT_GE(l.energy(), p.tank_floor_j - 1e-12);
      EXPECT_LE(l.energy(), p.tank_max_j + 1e-12);
    });
  }
}

TEST(PassivityLayer, APassiveForceIsRenderedUntouched) {
  // A damper-like feedback (f = −b v) only absorbs: neither layer changes it.
  for (const auto kind : {PassivityLayerKind::kTdpa, PassivityLayerKind::kTank}) {
    PassivityLayer l = make(kind);
    for (int k = 0; k < 1000; ++k) {
      const Vec3 v(0.1 * std::sin(0.01 * k), 0.05, -0.02);
      const Vec3 f = -20.0 * v;
      EXPECT_TRUE(l.update(f, v).isApprox(f));
    }
  }
}

TEST(PassivityLayer, TheDeviceDampingClipIsCounted) {
  PassivityLayerParams p;
  p.max_damping = 1.0;
  PassivityLayer l;
  ASSERT_TRUE(l.configure(PassivityLayerKind::kTdpa, p, kDt).ok());
  // A strongly active force: the 1 N·s/m damper cannot absorb it all.
  for (int k = 0; k < 100; ++k) l.update(Vec3(10.0, 0.0, 0.0), Vec3(0.1, 0.0, 0.0));
  EXPECT_GT(l.clippedTicks(), 0u);
  EXPECT_LT(l.energy(), 0.0);
}

}  // namespace
}  // namespace fictel::master
