// The two-port TDPA's defining property, both sides of the channel: a port never puts out more
// energy than the other port has put in, as last heard over a delayed, lossy link — and it leaves
// the signals untouched while the other side's energy covers them.
#include <cmath>
#include <deque>
#include <random>

#include <gtest/gtest.h>

#include <fictel/master/two_port_tdpa.h>
#include <fictel/replica/two_port_tdpa.h>

namespace fictel {
namespace {

constexpr double kDt = 1e-3;

// A delayed, lossy copy of a growing total: what the other side last heard.
class DelayedTotal {
 public:
  DelayedTotal(int delay_ticks, double loss, std::uint32_t seed)
      : delay_(delay_ticks), loss_(loss), rng_(seed) {}
  double pass(double total) {
    queue_.push_back(total);
    if (static_cast<int>(queue_.size()) > delay_) {
      const double arrived = queue_.front();
      queue_.pop_front();
      if (std::uniform_real_distribution<double>(0.0, 1.0)(rng_) >= loss_) heard_ = arrived;
    }
    return heard_;
  }

 private:
  int delay_;
  double loss_;
  std::mt19937 rng_;
  std::deque<double> queue_;
  double heard_ = 0.0;
};

TEST(TwoPortTdpa, RejectsBadParametersByName) {
  master::TwoPortTdpaMaster m;
  EXPECT_NE(m.configure({.max_damping = 0.0}, kDt).message().find("two_port_tdpa.max_damping"),
            std::string::npos);
  replica::TwoPortTdpaReplica r;
  EXPECT_NE(r.configure({.drift_time_s = -1.0}, kDt).message().find("drift_time_s"),
            std::string::npos);
  EXPECT_NE(r.configure({.drift_rate_max = NAN}, kDt).message().find("drift_rate_max"),
            std::string::npos);
}

TEST(TwoPortTdpa, MasterPortNeverPutsOutMoreThanTheReplicaPutIn) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    master::TwoPortTdpaMaster m;
    ASSERT_TRUE(m.configure({.max_damping = 1e12}, kDt).ok());
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    DelayedTotal remote(100 * static_cast<int>(seed), 0.2, seed);
    double replica_in = 0.0, out = 0.0, in = 0.0;
    Vec3 f = Vec3::Zero(), v = Vec3::Zero();
    for (int k = 0; k < 20000; ++k) {
      f = 0.99 * f + 0.5 * Vec3(n(rng), n(rng), n(rng));
      v = 0.99 * v + 0.005 * Vec3(n(rng), n(rng), n(rng));
      replica_in += std::abs(n(rng)) * 1e-4 * (k % 3000 < 1500);  // arrives in bursts
      const double heard = remote.pass(replica_in);
      const double gain = 0.5 + 0.5 * std::sin(1e-3 * k);  // w·K_H·S/s: the hand's share
      const Vec3 g = m.update(f, v, gain, heard);
      ASSERT_TRUE(g.allFinite());
      const double p = gain * g.dot(v);  // power on the operator's hand
      (p > 0.0 ? out : in) += std::abs(p) * kDt;
      EXPECT_LE(out, heard + 1e-12) << "tick " << k;
      EXPECT_NEAR(m.energyOut(), out, 1e-9);
      EXPECT_NEAR(m.energyIn(), in, 1e-9);
      // Only a damper along v is ever added, and only while the port puts energy out.
      const Vec3 added = g - f;
      if (added.norm() > 0.0) {
        EXPECT_LT((added - added.dot(v) / v.squaredNorm() * v).norm(), 1e-9);
        EXPECT_LE(added.dot(v), 0.0);
        EXPECT_GE(p, -1e-12);
      }
    }
    EXPECT_GE(m.lowestObservedEnergy(), -1e-12);
    EXPECT_GT(m.dissipated(), 0.0);  // the bursts did run out
  }
}

TEST(TwoPortTdpa, ReplicaPortNeverPutsOutMoreThanTheMasterPutIn) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    replica::TwoPortTdpaReplica r;
    ASSERT_TRUE(r.configure({}, kDt).ok());
    r.reset(Vec3(0.4, 0.0, 0.3));
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    DelayedTotal remote(50 * static_cast<int>(seed), 0.1, seed);
    double master_in = 0.0, out = 0.0;
    Vec3 x_d(0.4, 0.0, 0.3), v = Vec3::Zero(), f = Vec3::Zero();
    Vec3 prev = x_d;
    for (int k = 0; k < 20000; ++k) {
      v = 0.99 * v + 0.005 * Vec3(n(rng), n(rng), n(rng));
      x_d += v * kDt;
      f = 0.99 * f + 0.5 * Vec3(n(rng), n(rng), n(rng));
      master_in += std::abs(n(rng)) * 2e-5;
      const double heard = remote.pass(master_in);
      const Vec3 x = r.update(x_d, f, heard);
      ASSERT_TRUE(x.allFinite());
      const double p = f.dot(x - prev) / kDt;
      prev = x;
      if (p > 0.0) out += p * kDt;
      EXPECT_LE(out, heard + 1e-12) << "tick " << k;
      EXPECT_GE(r.observedEnergy(), -1e-12);
    }
    EXPECT_NEAR(r.energyOut(), out, 1e-9);
    EXPECT_GT(r.drift().norm(), 0.0);  // it did withhold steps
  }
}

TEST(TwoPortTdpa, SignalsPassUntouchedWhileTheOtherSideCoversThem) {
  master::TwoPortTdpaMaster m;
  ASSERT_TRUE(m.configure({}, kDt).ok());
  replica::TwoPortTdpaReplica r;
  ASSERT_TRUE(r.configure({}, kDt).ok());
  r.reset(Vec3::Zero());
  Vec3 x = Vec3::Zero();
  for (int k = 0; k < 1000; ++k) {
    const Vec3 v(0.1 * std::sin(0.01 * k), 0.05, 0.0);
    const Vec3 f(3.0, -2.0, 1.0);
    EXPECT_EQ(m.update(f, v, 1.0, 1e6), f);
    x += v * kDt;
    EXPECT_LT((r.update(x, f, 1e6) - x).norm(), 1e-12);
  }
  // A replica that was held back returns to the command once energy arrives, at a bounded rate.
  replica::TwoPortTdpaReplica held;
  ASSERT_TRUE(held.configure({.drift_time_s = 0.1, .drift_rate_max = 0.05}, kDt).ok());
  held.reset(Vec3::Zero());
  const Vec3 into(0.0, 0.0, -1.0), push(0.0, 0.0, 5.0);
  Vec3 xd = Vec3::Zero(), last = Vec3::Zero();
  for (int k = 0; k < 200; ++k) {
    xd += 0.05 * kDt * into;
    last = held.update(xd, -push, 0.0);
  }
  EXPECT_GT(held.drift().norm(), 0.009);  // no energy: the step into the surface was withheld
  for (int k = 0; k < 1000; ++k) {
    const Vec3 next = held.update(xd, -push, 1e6);
    EXPECT_LE((next - last).norm(), 0.05 * kDt + 1e-12);
    last = next;
  }
  EXPECT_LT(held.drift().norm(), 1e-4);
}

}  // namespace
}  // namespace fictel
