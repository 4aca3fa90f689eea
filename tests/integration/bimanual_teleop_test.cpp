// `fictel run bimanual-teleop`: one haptic device drives two Pandas through a delayed link; the
// operator lifts a box the hands squeeze, carries it and sets it down, feeling its weight. The
// verdict `stable` must be false when the set-down rings, as a user watching the plot would say.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

nlohmann::json teleop(const std::string& tag, const std::vector<std::string>& overrides = {}) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("bimanual_teleop_" + tag);
  return runScenario("bimanual-teleop", overrides,
                     {.out_dir = dir.string(), .progress = false, .plot = false});
}

TEST(BimanualTeleop, TheOperatorCarriesTheBoxThroughTheLinkAndFeelsItsWeight) {
  const nlohmann::json s = teleop("default");
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_TRUE(s["held"].get<bool>());
  EXPECT_TRUE(s["coordinated_at_end"].get<bool>());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_EQ(s["coordination_qp_failures"], 0);
  EXPECT_EQ(s["engage_failures"], 0);
  EXPECT_EQ(s["log_rows"], 12000);
  EXPECT_GE(s["box_max_rise_m"].get<double>(), 0.045);  // the handle went up 5 cm
  EXPECT_LE(s["max_slip_m"].get<double>(), 0.003);
  EXPECT_LE(s["box_tracking_rms_m"].get<double>(), 0.01);
  // The two arms' h_e sum to the box's weight (the squeeze cancels), 0.2 kg · g = 1.96 N down,
  // and the operator feels K_H (0.5, from the half-open grasp) of it.
  EXPECT_NEAR(s["replica_he_sum_z_n"].get<double>(), -1.96, 0.3);
  EXPECT_NEAR(s["felt_force_z_n"].get<double>(), 0.5 * s["replica_he_sum_z_n"].get<double>(), 0.1);
  for (const char* arm : {"left", "right"}) {
    EXPECT_EQ(s[arm]["limit_violations"], 0) << arm;
    EXPECT_LE(s[arm]["max_torque_rate_nm_s"].get<double>(), 1000.0) << arm;
  }
}

TEST(BimanualTeleop, ASetDownThatRingsUnderDelayIsCalledNotStable) {
  // Known limit (docs/bimanual.md): set down on its pedestal under 50 ms and 10 Hz feedback,
  // with K_H 0.5 the operator's hand, the link and the two arms ring (≈ 8 mm, 5 N at 1.6 Hz).
  const nlohmann::json ringing = teleop("ringing");
  SCOPED_TRACE(ringing.dump());
  EXPECT_TRUE(ringing["held"].get<bool>());
  EXPECT_GT(ringing["settle_target_ripple_m"].get<double>(), 0.004);
  EXPECT_FALSE(ringing["stable"].get<bool>());
  // Without force feedback, or without delay, the same set-down is still.
  for (const auto& o : std::vector<std::vector<std::string>>{
           {"master.feedback.k_h.from_grasp=false", "master.feedback.k_h.fixed=0"},
           {"link.delay_s=0", "link.jitter_s=0"}}) {
    const nlohmann::json s = teleop("still", o);
    SCOPED_TRACE(s.dump());
    EXPECT_LT(s["settle_target_ripple_m"].get<double>(), 0.001);
    EXPECT_TRUE(s["stable"].get<bool>());
  }
}

TEST(BimanualTeleop, ALossyLinkStillCarriesTheBox) {
  const nlohmann::json s = teleop("lossy", {"link.loss=0.2", "link.delay_s=0.2"});
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_TRUE(s["held"].get<bool>());
  EXPECT_EQ(s["plant_fault"], "");
}

}  // namespace
}  // namespace fictel::scenarios
