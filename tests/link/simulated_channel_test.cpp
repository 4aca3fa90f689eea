#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/link/simulated_channel.h>

namespace fictel::link {
namespace {

// Test datagrams carry their own index and send time, so deliveries can be traced back.
struct Probe {
  std::uint64_t index;
  double send_s;
};
struct Arrival {
  std::uint64_t index;
  double send_s;
  double arrival_s;
  double poll_s;
};

SendResult sendProbe(SimulatedChannel& ch, std::uint64_t index, double t) {
  std::array<std::uint8_t, sizeof(Probe)> bytes{};
  const Probe p{index, t};
  std::memcpy(bytes.data(), &p, sizeof p);
  return ch.send(bytes, t);
}

void drain(SimulatedChannel& ch, double t, std::vector<Arrival>& out) {
  std::array<std::uint8_t, 64> buf{};
  Delivery d;
  while (ch.poll(t, buf, d)) {
    Probe p{};
    EXPECT_EQ(d.size, sizeof p);
    std::memcpy(&p, buf.data(), sizeof p);
    out.push_back({p.index, p.send_s, d.arrival_time_s, t});
  }
}

/// Sends one probe per tick of `dt` for `n` ticks (time k·dt, as a fixed-step simulation does),
/// polls every tick, then keeps polling until `extra_s` after the last send.
std::vector<Arrival> run(SimulatedChannel& ch, int n, double dt, double extra_s) {
  std::vector<Arrival> got;
  std::uint64_t index = 0;
  const int total = n + static_cast<int>(std::ceil(extra_s / dt));
  for (int k = 0; k <= total; ++k) {
    const double t = k * dt;
    if (k < n) sendProbe(ch, index++, t);
    drain(ch, t, got);
  }
  return got;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double variance(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (const double x : v) s += (x - m) * (x - m);
  return s / static_cast<double>(v.size() - 1);
}
std::vector<double> delays(const std::vector<Arrival>& a) {
  std::vector<double> d;
  for (const Arrival& x : a) d.push_back(x.arrival_s - x.send_s);
  return d;
}

// ---- parameters -------------------------------------------------------------------------------

TEST(SimulatedChannelParams, DefaultsAreValid) {
  EXPECT_EQ(SimulatedChannelParams{}.validate(), "");
}

TEST(SimulatedChannelParams, BadValuesAreNamed) {
  struct Case {
    void (*mutate)(SimulatedChannelParams&);
    const char* field;
  };
  const Case cases[] = {
      {[](SimulatedChannelParams& p) { p.delay_s = -0.01; }, "delay_s"},
      {[](SimulatedChannelParams& p) { p.delay_s = std::nan(""); }, "delay_s"},
      {[](SimulatedChannelParams& p) { p.loss_probability = 1.5; }, "loss_probability"},
      {[](SimulatedChannelParams& p) { p.loss_probability = -0.1; }, "loss_probability"},
      {[](SimulatedChannelParams& p) { p.duplicate_probability = 2; }, "duplicate_probability"},
      {[](SimulatedChannelParams& p) { p.corrupt_probability = std::nan(""); },
       "corrupt_probability"},
      {[](SimulatedChannelParams& p) {
         p.delay_s = 0.01;
         p.jitter = JitterModel::kUniform;
         p.jitter_bound_s = 0.02;
       },
       "jitter_bound_s"},
      {[](SimulatedChannelParams& p) {
         p.delay_s = 0.1;
         p.jitter = JitterModel::kTruncatedNormal;
         p.jitter_bound_s = 0.02;
       },
       "jitter_stddev_s"},
      {[](SimulatedChannelParams& p) {
         p.delay_s = 0.1;
         p.delay_sine_amplitude_s = 0.2;
       },
       "delay_sine_amplitude_s"},
      {[](SimulatedChannelParams& p) { p.delay_sine_period_s = 0.0; }, "delay_sine_period_s"},
      {[](SimulatedChannelParams& p) {
         p.delay_schedule_size = 2;
         p.delay_schedule[0] = {1.0, 0.1};
         p.delay_schedule[1] = {1.0, 0.2};
       },
       "delay_schedule[].time_s"},
      {[](SimulatedChannelParams& p) {
         p.delay_schedule_size = 1;
         p.delay_schedule[0] = {0.0, -1.0};
       },
       "delay_schedule[].delay_s"},
      {[](SimulatedChannelParams& p) { p.delay_schedule_size = 9; }, "delay_schedule_size"},
      {[](SimulatedChannelParams& p) { p.max_rate_hz = -10; }, "max_rate_hz"},
      {[](SimulatedChannelParams& p) { p.sender_rate_hz = 0; }, "sender_rate_hz"},
      {[](SimulatedChannelParams& p) { p.receiver_poll_period_s = -1; }, "receiver_poll_period_s"},
      {[](SimulatedChannelParams& p) { p.max_datagram_bytes = 0; }, "max_datagram_bytes"},
      {[](SimulatedChannelParams& p) { p.capacity = 100'000'000; }, "capacity"},
      {[](SimulatedChannelParams& p) { p.delay_s = 1e9; }, "sender_rate_hz"},
  };
  for (const Case& c : cases) {
    SimulatedChannelParams p;
    c.mutate(p);
    const std::string err = p.validate();
    EXPECT_NE(err.find(std::string("SimulatedChannelParams.") + c.field), std::string::npos)
        << c.field << " → " << err;
    EXPECT_FALSE(SimulatedChannel{}.configure(p).ok()) << c.field;
  }
}

TEST(SimulatedChannelParams, DelayProfiles) {
  SimulatedChannelParams p;
  p.delay_s = 0.2;
  p.delay_sine_amplitude_s = 0.05;
  p.delay_sine_period_s = 2.0;
  EXPECT_NEAR(p.delayAt(0.5), 0.25, 1e-15);  // quarter period: crest
  EXPECT_NEAR(p.delayAt(1.5), 0.15, 1e-15);
  EXPECT_DOUBLE_EQ(p.minDelay(), 0.15);
  EXPECT_DOUBLE_EQ(p.maxDelay(), 0.25);
  p.delay_schedule_size = 3;
  p.delay_schedule[0] = {1.0, 0.01};
  p.delay_schedule[1] = {2.0, 0.51};
  p.delay_schedule[2] = {4.0, 0.11};
  EXPECT_DOUBLE_EQ(p.delayAt(-3.0), 0.01);
  EXPECT_DOUBLE_EQ(p.delayAt(1.5), 0.26);
  EXPECT_DOUBLE_EQ(p.delayAt(3.0), 0.31);
  EXPECT_DOUBLE_EQ(p.delayAt(10.0), 0.11);
  EXPECT_DOUBLE_EQ(p.minDelay(), 0.01);
  EXPECT_DOUBLE_EQ(p.maxDelay(), 0.51);
}

// ---- delay and jitter statistics ----------------------------------------------------------------

TEST(SimulatedChannel, UniformJitterStatisticsMatchTheConfiguration) {
  SimulatedChannelParams p;
  p.delay_s = 0.1;
  p.jitter = JitterModel::kUniform;
  p.jitter_bound_s = 0.02;
  p.allow_reordering = true;  // FIFO would hold back early arrivals and bias the delay
  p.seed = 21;
  SimulatedChannel ch;
  ASSERT_TRUE(ch.configure(p).ok());
  const std::vector<Arrival> got = run(ch, 10'000, 1e-3, 0.2);
  ASSERT_EQ(got.size(), 10'000u);
  const std::vector<double> d = delays(got);
  double lo = 1e9;
  double hi = -1e9;
  for (const double x : d) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  const double m = mean(d);
  std::printf("uniform: mean %.6f s, min %.6f, max %.6f, std %.6f (expected %.6f)\n", m, lo, hi,
              std::sqrt(variance(d)), 0.02 / std::sqrt(3.0));
  EXPECT_NEAR(m, 0.1, 0.01 * 0.1);
  EXPECT_GE(lo, 0.1 - 0.02 - 1e-12);
  EXPECT_LE(hi, 0.1 + 0.02 + 1e-12);
  EXPECT_LT(lo, 0.1 - 0.019);  // the whole interval is used
  EXPECT_GT(hi, 0.1 + 0.019);
  EXPECT_NEAR(std::sqrt(variance(d)), 0.02 / std::sqrt(3.0), 0.03 * 0.02 / std::sqrt(3.0));
  for (const Arrival& a : got) {
    ASSERT_LE(a.arrival_s, a.poll_s);         // never handed out early
    ASSERT_LT(a.poll_s - a.arrival_s, 1e-3);  // and on the first poll after arrival
  }
  EXPECT_GT(ch.counters().reordered, 0u);
}

TEST(SimulatedChannel, TruncatedNormalJitterStatisticsMatchTheConfiguration) {
  SimulatedChannelParams p;
  p.delay_s = 0.05;
  p.jitter = JitterModel::kTruncatedNormal;
  p.jitter_stddev_s = 0.01;
  p.jitter_bound_s = 0.02;  // ±2σ
  p.allow_reordering = true;
  p.seed = 22;
  SimulatedChannel ch;
  ASSERT_TRUE(ch.configure(p).ok());
  const std::vector<Arrival> got = run(ch, 10'000, 1e-3, 0.1);
  ASSERT_EQ(got.size(), 10'000u);
  const std::vector<double> d = delays(got);
  for (const double x : d) {
    ASSERT_GE(x, 0.05 - 0.02 - 1e-12);
    ASSERT_LE(x, 0.05 + 0.02 + 1e-12);
  }
  // Standard deviation of a normal truncated at ±aσ: σ·sqrt(1 − 2aφ(a)/(2Φ(a) − 1)).
  const double a = 2.0;
  const double phi = std::exp(-0.5 * a * a) / std::sqrt(2.0 * std::numbers::pi);
  const double mass = std::erf(a / std::sqrt(2.0));
  const double expected_std = 0.01 * std::sqrt(1.0 - 2.0 * a * phi / mass);
  std::printf("truncated normal: mean %.6f s, std %.6f (expected %.6f)\n", mean(d),
              std::sqrt(variance(d)), expected_std);
  EXPECT_NEAR(mean(d), 0.05, 0.01 * 0.05);
  EXPECT_NEAR(std::sqrt(variance(d)), expected_std, 0.03 * expected_std);
}

TEST(SimulatedChannel, SinusoidalDelayIsFollowed) {
  SimulatedChannelParams p;
  p.delay_s = 0.3;
  p.delay_sine_amplitude_s = 0.1;
  p.delay_sine_period_s = 2.0;
  p.allow_reordering = true;
  SimulatedChannel ch;
  ASSERT_TRUE(ch.configure(p).ok());
  const std::vector<Arrival> got = run(ch, 10'000, 1e-3, 0.5);  // 5 whole periods
  ASSERT_EQ(got.size(), 10'000u);
  for (const Arrival& a : got) {
    const double expected = 0.3 + 0.1 * std::sin(std::numbers::pi * a.send_s);
    ASSERT_NEAR(a.arrival_s - a.send_s, expected, 1e-12);
  }
  EXPECT_NEAR(mean(delays(got)), 0.3, 0.01 * 0.3);
}

TEST(SimulatedChannel, DelayScheduleSteps) {
  // 20 ms for the first second, then a ramp to 1 s (the paper's largest tested delay).
  SimulatedChannelParams p;
  p.delay_schedule_size = 2;
  p.delay_schedule[0] = {1.0, 0.02};
  p.delay_schedule[1] = {1.5, 1.0};
  SimulatedChannel ch;
  ASSERT_TRUE(ch.configure(p).ok());
  const std::vector<Arrival> got = run(ch, 3000, 1e-3, 1.1);
  ASSERT_EQ(got.size(), 3000u);
  for (const Arrival& a : got) {
    const double expected = a.send_s <= 1.0   ? 0.02
                            : a.send_s >= 1.5 ? 1.0
                                              : 0.02 + (a.send_s - 1.0) / 0.5 * 0.98;
    // FIFO: a datagram may wait behind an earlier one, never leave before its own delay.
    ASSERT_GE(a.arrival_s - a.send_s, expected - 1e-12);
  }
  EXPECT_EQ(ch.counters().reordered, 0u);
}

// ---- loss, order, determinism -------------------------------------------------------------------

TEST(SimulatedChannel, LossRateIsWithinThreeSigma) {
  for (const double loss : {0.01, 0.1, 0.5}) {
    SimulatedChannelParams p;
    p.delay_s = 0.01;
    p.loss_probability = loss;
    p.seed = 23;
    SimulatedChannel ch;
    ASSERT_TRUE(ch.configure(p).ok());
    const int n = 10'000;
    const std::vector<Arrival> got = run(ch, n, 1e-3, 0.05);
    const ChannelCounters& c = ch.counters();
    const double sigma = std::sqrt(n * loss * (1.0 - loss));
    std::printf("loss %.2f: %llu lost of %d (expected %.0f ± %.1f)\n", loss,
                static_cast<unsigned long long>(c.lost), n, n * loss, 3 * sigma);
    EXPECT_LE(std::abs(static_cast<double>(c.lost) - n * loss), 3.0 * sigma) << loss;
    EXPECT_EQ(c.sent, static_cast<std::uint64_t>(n));
    EXPECT_EQ(c.delivered + c.lost, c.sent);
    EXPECT_EQ(got.size(), c.delivered);
  }
}

TEST(SimulatedChannel, FifoWhenReorderingIsOff) {
  SimulatedChannelParams p;
  p.delay_s = 0.05;
  p.jitter = JitterModel::kUniform;
  p.jitter_bound_s = 0.05;  // jitter 50× the send period: order would break without FIFO
  p.duplicate_probability = 0.1;
  p.seed = 24;
  for (const bool reorder : {false, true}) {
    p.allow_reordering = reorder;
    SimulatedChannel ch;
    ASSERT_TRUE(ch.configure(p).ok());
    const std::vector<Arrival> got = run(ch, 5000, 1e-3, 0.2);
    int inversions = 0;
    for (std::size_t i = 1; i < got.size(); ++i) {
      inversions += got[i].index < got[i - 1].index;
      ASSERT_GE(got[i].arrival_s, got[i - 1].arrival_s);
    }
    if (reorder) {
      EXPECT_GT(inversions, 100);  // the control case: this test can see disorder
      EXPECT_GT(ch.counters().reordered, 100u);
    } else {
      EXPECT_EQ(inversions, 0);
      EXPECT_EQ(ch.counters().reordered, 0u);
    }
  }
}

std::vector<Arrival> stressRun(std::uint64_t seed) {
  SimulatedChannelParams p;
  p.delay_s = 0.08;
  p.jitter = JitterModel::kTruncatedNormal;
  p.jitter_stddev_s = 0.01;
  p.jitter_bound_s = 0.03;
  p.loss_probability = 0.05;
  p.duplicate_probability = 0.05;
  p.corrupt_probability = 0.01;
  p.allow_reordering = true;
  p.seed = seed;
  SimulatedChannel ch;
  EXPECT_TRUE(ch.configure(p).ok());
  return run(ch, 3000, 1e-3, 0.2);
}

bool sameDeliveries(const std::vector<Arrival>& a, const std::vector<Arrival>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].index != b[i].index || std::bit_cast<std::uint64_t>(a[i].arrival_s) !=
                                        std::bit_cast<std::uint64_t>(b[i].arrival_s)) {
      return false;
    }
  }
  return true;
}

TEST(SimulatedChannel, SameSeedSameDeliveriesOtherSeedOthers) {
  // Corruption is on: a corrupted probe decodes to a different index, which is fine here
  // because both runs must corrupt the same bits.
  const std::vector<Arrival> a = stressRun(7);
  const std::vector<Arrival> b = stressRun(7);
  const std::vector<Arrival> c = stressRun(8);
  EXPECT_TRUE(sameDeliveries(a, b));
  EXPECT_FALSE(sameDeliveries(a, c));
}

TEST(SimulatedChannel, ResetReplaysTheRun) {
  SimulatedChannelParams p;
  p.delay_s = 0.02;
  p.jitter = JitterModel::kUniform;
  p.jitter_bound_s = 0.01;
  p.loss_probability = 0.2;
  p.allow_reordering = true;
  SimulatedChannel ch;
  ASSERT_TRUE(ch.configure(p).ok());
  const std::vector<Arrival> first = run(ch, 2000, 1e-3, 0.1);
  const ChannelCounters c1 = ch.counters();
  ch.reset();
  EXPECT_EQ(ch.counters().sent, 0u);
  const std::vector<Arrival> second = run(ch, 2000, 1e-3, 0.1);
  EXPECT_TRUE(sameDeliveries(first, second));
  EXPECT_EQ(ch.counters().lost, c1.lost);
}

TEST(SimulatedChannel, ChangingLossKeepsTheJitterSequence) {
  // Independent random streams: the datagrams that get through under 30 % loss have exactly
  // the delays they had under no loss.
  SimulatedChannelParams p;
  p.delay_s = 0.05;
  p.jitter = JitterModel::kUniform;
  p.jitter_bound_s = 0.02;
  p.allow_reordering = true;
  SimulatedChannel clean;
  ASSERT_TRUE(clean.configure(p).ok());
  p.loss_probability = 0.3;
  SimulatedChannel lossy;
  ASSERT_TRUE(lossy.configure(p).ok());
  std::map<std::uint64_t, double> delay_clean;
  for (const Arrival& a : run(clean, 2000, 1e-3, 0.1)) delay_clean[a.index] = a.arrival_s;
  const std::vector<Arrival> kept = run(lossy, 2000, 1e-3, 0.1);
  ASSERT_LT(kept.size(), 1600u);
  for (const Arrival& a : kept) ASSERT_EQ(a.arrival_s, delay_clean.at(a.index));
}

// ---- rate limit -----------------------------------------------------------------------------

TEST(SimulatedChannel, RateLimitSpacesAcceptedSendsByThePeriod) {
  SimulatedChannelParams p;
  p.delay_s = 0.05;
  p.jitter = JitterModel::kUniform;
  p.jitter_bound_s = 0.04;
  p.allow_reordering = true;
  p.max_rate_hz = 10.0;
  SimulatedChannel ch;
  ASSERT_TRUE(ch.configure(p).ok());
  std::vector<Arrival> got = run(ch, 10'000, 1e-3, 0.2);  // the sender tries every 1 ms for 10 s
  std::sort(got.begin(), got.end(),
            [](const Arrival& a, const Arrival& b) { return a.send_s < b.send_s; });
  ASSERT_EQ(got.size(), 100u);  // t = 0, 0.1, ..., 9.9
  double min_gap = 1e9;
  double max_gap = 0.0;
  for (std::size_t i = 1; i < got.size(); ++i) {
    const double gap = got[i].send_s - got[i - 1].send_s;
    min_gap = std::min(min_gap, gap);
    max_gap = std::max(max_gap, gap);
  }
  std::printf("10 Hz limit: send spacing min %.12f s, max %.12f s\n", min_gap, max_gap);
  EXPECT_GE(min_gap, 0.1 - kRateLimitTolerance_s);
  EXPECT_LE(max_gap, 0.1 + 1e-3 + 1e-9);  // never a whole tick late: the rate stays 10 Hz
  EXPECT_EQ(ch.counters().dropped_rate_limit, 10'000u - 100u);
  EXPECT_EQ(ch.capacity(), static_cast<std::size_t>(std::ceil((0.05 + 0.04 + 0.001) * 10) + 1));
}

// ---- capacity and overflow ----------------------------------------------------------------------

TEST(SimulatedChannel, OverflowDropsTheOldestOrTheNewestAndCounts) {
  for (const OverflowPolicy policy : {OverflowPolicy::kDropNewest, OverflowPolicy::kDropOldest}) {
    SimulatedChannelParams p;
    p.delay_s = 1.0;
    p.capacity = 10;
    p.overflow = policy;
    SimulatedChannel ch;
    ASSERT_TRUE(ch.configure(p).ok());
    int refused = 0;
    for (int k = 0; k < 30; ++k) {
      refused +=
          sendProbe(ch, static_cast<std::uint64_t>(k), k * 1e-3) == SendResult::kDroppedOverflow;
    }
    EXPECT_EQ(ch.inFlight(), 10u);
    std::vector<Arrival> got;
    drain(ch, 2.0, got);
    ASSERT_EQ(got.size(), 10u);
    EXPECT_EQ(ch.counters().dropped_overflow, 20u);
    const std::uint64_t first = policy == OverflowPolicy::kDropNewest ? 0 : 20;
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].index, first + i);
    EXPECT_EQ(refused, policy == OverflowPolicy::kDropNewest ? 20 : 0);
  }
}

TEST(SimulatedChannel, AutomaticCapacityHoldsTheWorstCase) {
  // 1 s delay at 1 kHz with every datagram duplicated: the automatic size must never overflow.
  SimulatedChannelParams p;
  p.delay_s = 1.0;
  p.jitter = JitterModel::kUniform;
  p.jitter_bound_s = 0.05;
  p.duplicate_probability = 1.0;
  p.allow_reordering = true;
  SimulatedChannel ch;
  ASSERT_TRUE(ch.configure(p).ok());
  std::size_t peak = 0;
  std::vector<Arrival> got;
  for (int k = 0; k < 4100; ++k) {  // the last datagram arrives by 2.999 + 1.05 s
    const double t = k * 1e-3;
    if (k < 3000) sendProbe(ch, static_cast<std::uint64_t>(k), t);
    peak = std::max(peak, ch.inFlight());
    drain(ch, t, got);
  }
  EXPECT_EQ(ch.counters().dropped_overflow, 0u);
  EXPECT_EQ(got.size(), 6000u);
  EXPECT_LE(peak, ch.capacity());
  EXPECT_GT(peak, ch.capacity() * 9 / 10);  // and is not grossly oversized
}

TEST(SimulatedChannel, CountersBalanceAtEveryStep) {
  SimulatedChannelParams p;
  p.delay_s = 0.03;
  p.jitter = JitterModel::kUniform;
  p.jitter_bound_s = 0.03;
  p.loss_probability = 0.1;
  p.duplicate_probability = 0.2;
  p.allow_reordering = true;
  p.capacity = 20;  // small: overflow happens too
  SimulatedChannel ch;
  ASSERT_TRUE(ch.configure(p).ok());
  std::vector<Arrival> got;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * 1e-3;
    sendProbe(ch, static_cast<std::uint64_t>(k), t);
    if (k % 3 == 0) drain(ch, t, got);
    const ChannelCounters& c = ch.counters();
    ASSERT_EQ(c.sent + c.duplicated,
              c.delivered + c.lost + c.dropped_overflow + c.dropped_receive_buffer + ch.inFlight());
  }
  EXPECT_GT(ch.counters().dropped_overflow, 0u);
  EXPECT_GT(ch.counters().duplicated, 0u);
}

// ---- refusals ---------------------------------------------------------------------------------

TEST(SimulatedChannel, RefusesOversizeAndNonFiniteTime) {
  SimulatedChannelParams p;
  p.max_datagram_bytes = 16;
  SimulatedChannel ch;
  ASSERT_TRUE(ch.configure(p).ok());
  std::array<std::uint8_t, 17> big{};
  EXPECT_EQ(ch.send(big, 0.0), SendResult::kOversize);
  EXPECT_EQ(ch.send(std::span(big).first(16), std::nan("")), SendResult::kBadTime);
  EXPECT_EQ(ch.counters().rejected_oversize, 1u);
  EXPECT_EQ(ch.counters().sent, 0u);
  // A poll buffer too small for the datagram discards it instead of overrunning.
  ASSERT_EQ(ch.send(std::span(big).first(16), 0.0), SendResult::kQueued);
  std::array<std::uint8_t, 8> small{};
  Delivery d;
  EXPECT_FALSE(ch.poll(0.0, small, d));
  EXPECT_EQ(ch.counters().rejected_oversize, 1u);
  EXPECT_EQ(ch.counters().dropped_receive_buffer, 1u);
  EXPECT_EQ(ch.inFlight(), 0u);
}

TEST(SimulatedChannel, ZeroDelayDeliversOnTheSamePoll) {
  SimulatedChannel ch;
  ASSERT_EQ(sendProbe(ch, 5, 1.25), SendResult::kQueued);
  std::vector<Arrival> got;
  drain(ch, 1.25, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].index, 5u);
  EXPECT_EQ(got[0].arrival_s, 1.25);
}

}  // namespace
}  // namespace fictel::link
