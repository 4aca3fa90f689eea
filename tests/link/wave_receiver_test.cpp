// WaveReceiver: a wave sent as running integrals over a delayed, lossy, jittery, rate-limited
// link is played back with no more energy than was sent, and all of it is played eventually.
#include <cmath>
#include <deque>
#include <random>

#include <gtest/gtest.h>

#include <fictel/link/wave_receiver.h>

namespace fictel::link {
namespace {

constexpr double kDt = 1e-3;

struct Sent {
  double arrive_s, send_s;
  Vec3 integral;
};

TEST(WaveReceiver, NeverPlaysMoreEnergyThanWasSentAndPlaysAllOfIt) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int period = seed % 2 == 0 ? 100 : 1;  // 10 Hz feedback or 1 kHz commands
    const double delay = 0.05 * seed, jitter = 0.002 * seed, loss = 0.05 * (seed % 4);
    WaveReceiver rx;
    std::deque<Sent> wire;
    Vec3 w = Vec3::Zero(), integral = Vec3::Zero(), played_integral = Vec3::Zero();
    Vec3 first_heard = Vec3::Zero(), last_heard = Vec3::Zero();
    double last_heard_s = -1.0;
    bool heard = false;
    double sent_energy = 0.0;
    const int ticks = 20000, quiet = 3000;  // the sender falls silent (w = 0) for the last ones
    for (int k = 0; k < ticks + quiet; ++k) {
      const double t = k * kDt;
      w = k < ticks ? Vec3(0.995 * w + 0.3 * Vec3(n(rng), n(rng), n(rng))) : Vec3::Zero();
      integral += w * kDt;
      sent_energy += 0.5 * w.squaredNorm() * kDt;
      if ((k + 1) % period == 0 && u(rng) >= loss) {
        wire.push_back({t + kDt + delay + jitter * u(rng), t + kDt, integral});
      }
      // Deliver what has arrived, in arrival order (jitter may reorder).
      std::sort(wire.begin(), wire.end(),
                [](const Sent& a, const Sent& b) { return a.arrive_s < b.arrive_s; });
      while (!wire.empty() && wire.front().arrive_s <= t) {
        const Sent& m = wire.front();
        rx.receive(m.send_s, m.integral);
        if (!heard) first_heard = m.integral;
        if (m.send_s > last_heard_s) {
          last_heard = m.integral;
          last_heard_s = m.send_s;
        }
        heard = true;
        wire.pop_front();
      }
      const Vec3 played = rx.play(kDt);
      ASSERT_TRUE(played.allFinite());
      played_integral += played * kDt;
      ASSERT_LE(rx.playedEnergy(), sent_energy + 1e-12) << "seed " << seed << " tick " << k;
    }
    for (int k = 0; k < 2000; ++k) played_integral += rx.play(kDt) * kDt;  // drain the rest
    // Everything between the first and the last message that arrived has been played.
    EXPECT_LT((played_integral - (last_heard - first_heard)).norm(), 1e-9) << seed;
    EXPECT_GT(rx.playedEnergy(), 0.2 * sent_energy) << seed;  // not passive by playing nothing
  }
}

TEST(WaveReceiver, IgnoresOldAndBadSamplesAndIsSilentWhenStarved) {
  WaveReceiver rx;
  EXPECT_EQ(rx.play(kDt), Vec3::Zero());
  rx.receive(1.0, Vec3(1, 2, 3));  // reference only
  EXPECT_TRUE(rx.started());
  EXPECT_EQ(rx.play(kDt), Vec3::Zero());
  rx.receive(1.1, Vec3(1.1, 2, 3));  // 0.1 over 100 ms: a wave of 1 for 100 ticks
  for (int k = 0; k < 100; ++k) EXPECT_NEAR(rx.play(kDt).x(), 1.0, 1e-9);
  EXPECT_EQ(rx.play(kDt), Vec3::Zero());  // starved: silent, not held
  rx.receive(1.05, Vec3(9, 9, 9));        // older than the last: ignored
  rx.receive(NAN, Vec3(9, 9, 9));
  rx.receive(1.2, Vec3(1.1, 2, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(rx.play(kDt), Vec3::Zero());
}

}  // namespace
}  // namespace fictel::link
