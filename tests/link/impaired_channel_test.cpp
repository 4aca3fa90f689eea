#include <array>
#include <cstdint>

#include <gtest/gtest.h>

#include <fictel/link/impaired_channel.h>
#include <fictel/link/simulated_channel.h>

namespace fictel::link {
namespace {

TEST(ImpairedChannel, DelaysWhatTheInnerTransportDeliversFromItsArrival) {
  SimulatedChannel network;  // 20 ms of its own
  SimulatedChannelParams n;
  n.delay_s = 0.02;
  ASSERT_TRUE(network.configure(n).ok());
  ImpairedChannel impaired(network);
  SimulatedChannelParams stage;
  stage.delay_s = 0.1;
  ASSERT_TRUE(impaired.configure(stage).ok());

  const std::array<std::uint8_t, 3> bytes{1, 2, 3};
  ASSERT_EQ(impaired.send(bytes, 0.0), SendResult::kQueued);
  std::array<std::uint8_t, 16> out{};
  Delivery d;
  double arrived = -1.0;
  for (int k = 0; k <= 200; ++k) {
    const double t = 1e-3 * k;
    if (impaired.poll(t, out, d)) {
      arrived = d.arrival_time_s;
      break;
    }
  }
  EXPECT_NEAR(arrived, 0.12, 1e-9) << "the network's 20 ms, then the stage's 100 ms";
  EXPECT_EQ(out[2], 3);
  EXPECT_EQ(impaired.counters().sent, 1u);
  EXPECT_EQ(impaired.counters().delivered, 1u);
}

TEST(ImpairedChannel, LosesWhatItsStageLosesAndCountsIt) {
  SimulatedChannel network;
  ImpairedChannel impaired(network);
  SimulatedChannelParams stage;
  stage.loss_probability = 0.25;
  stage.seed = 7;
  ASSERT_TRUE(impaired.configure(stage).ok());
  const std::array<std::uint8_t, 4> bytes{9, 9, 9, 9};
  std::array<std::uint8_t, 16> out{};
  Delivery d;
  int delivered = 0;
  constexpr int kN = 4000;
  for (int k = 0; k < kN; ++k) {
    const double t = 1e-3 * k;
    ASSERT_EQ(impaired.send(bytes, t), SendResult::kQueued);
    while (impaired.poll(t, out, d)) ++delivered;
  }
  const ChannelCounters c = impaired.counters();
  EXPECT_EQ(c.lost + c.delivered, static_cast<std::uint64_t>(kN));
  EXPECT_EQ(c.delivered, static_cast<std::uint64_t>(delivered));
  EXPECT_NEAR(static_cast<double>(c.lost) / kN, 0.25, 0.03);
  EXPECT_TRUE(impaired.peerAlive());
}

}  // namespace
}  // namespace fictel::link
