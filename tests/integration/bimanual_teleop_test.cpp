// `fictel run bimanual-teleop`: one haptic device drives two Pandas through a delayed link; the
// operator lifts a box the hands squeeze, carries it and sets it down, feeling its weight, and the
// set-down is still. The verdict `stable` must be false when the set-down rings, as a user
// watching the plot would say.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/link/messages.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>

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
  EXPECT_TRUE(s["stable"].get<bool>());
  EXPECT_LT(s["settle_target_ripple_m"].get<double>(), 0.001);  // set down, still
  EXPECT_TRUE(s["coordinated_at_end"].get<bool>());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_EQ(s["coordination_qp_failures"], 0);
  EXPECT_EQ(s["engage_failures"], 0);
  EXPECT_EQ(s["log_rows"], 16000);
  EXPECT_GE(s["box_max_rise_m"].get<double>(), 0.045);  // the handle went up 5 cm
  EXPECT_LE(s["max_slip_m"].get<double>(), 0.003);
  EXPECT_LE(s["box_tracking_rms_m"].get<double>(), 0.01);
  // The two arms' h_e sum to the box's weight (the squeeze cancels), 0.2 kg · g = 1.96 N down,
  // and the operator feels K_H (0.5, from the half-open grasp) of it.
  EXPECT_NEAR(s["replica_he_sum_z_n"].get<double>(), -1.96, 0.3);
  EXPECT_NEAR(s["felt_force_z_n"].get<double>(), 0.5 * s["replica_he_sum_z_n"].get<double>(), 0.1);
  EXPECT_LT(s["max_felt_force_n"].get<double>(), 3.5);  // 2.7 measured: the weight and the lift
  for (const char* arm : {"left", "right"}) {
    EXPECT_EQ(s[arm]["limit_violations"], 0) << arm;
    EXPECT_LE(s[arm]["max_torque_rate_nm_s"].get<double>(), 1000.0) << arm;
  }
}

TEST(BimanualTeleop, ASetDownThatRingsUnderDelayIsCalledNotStable) {
  // With the one-arm scenarios' contact thresholds (1.5 and 3 N) the master's local model never
  // forms its plane on the box's 2–3 N: the feedback is direct, and the operator's hand, the link
  // and the two arms ring once the box is down (≈ 8 mm, 5 N at 1.6 Hz).
  const nlohmann::json ringing =
      teleop("ringing", {"master.feedback.local_model.contact_onset_n=1.5",
                         "master.feedback.local_model.contact_full_n=3"});
  SCOPED_TRACE(ringing.dump());
  EXPECT_TRUE(ringing["held"].get<bool>());
  EXPECT_GT(ringing["settle_target_ripple_m"].get<double>(), 0.004);
  EXPECT_FALSE(ringing["stable"].get<bool>());
  // Without force feedback, or without delay, the same set-down is still.
  for (const auto& o : std::vector<std::vector<std::string>>{
           {"master.feedback.local_model.contact_onset_n=1.5",
            "master.feedback.local_model.contact_full_n=3", "master.feedback.k_h.from_grasp=false",
            "master.feedback.k_h.fixed=0"},
           {"master.feedback.local_model.contact_onset_n=1.5",
            "master.feedback.local_model.contact_full_n=3", "link.delay_s=0", "link.jitter_s=0"}}) {
    const nlohmann::json s = teleop("still", o);
    SCOPED_TRACE(s.dump());
    EXPECT_LT(s["settle_target_ripple_m"].get<double>(), 0.001);
    EXPECT_TRUE(s["stable"].get<bool>());
  }
}

TEST(BimanualTeleop, ASecondOfDelayAndLossStillCarriesTheBoxAndSetsItDownStill) {
  // Known limit (docs/bimanual.md): the master's local model renders the box's weight as a
  // contact anchored a second back, so the lift feels like a spring (≈ 7 N) and falls short.
  const nlohmann::json s =
      teleop("lossy", {"link.loss=0.2", "link.delay_s=1", "teleop.duration=18"});
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_TRUE(s["held"].get<bool>());
  EXPECT_TRUE(s["stable"].get<bool>());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_GT(s["max_felt_force_n"].get<double>(), 4.0);
}

TEST(BimanualTeleop, ARunTooShortToSeeTheSetDownSettleIsRefusedNamingTheKey) {
  try {
    teleop("short", {"link.delay_s=1"});
    FAIL() << "accepted a run that ends before the delayed set-down";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("teleop.duration"), std::string::npos) << e.what();
  }
}

// Each arm's feedback carries its singularity flag (replica/tracking_margin.h) as the one-arm
// node's does: the hands facing each other across the box are ordinary postures, so neither is
// flagged; a Jacobian made singular for one arm would be (the margin itself: test_tracking_margin).
TEST(BimanualTeleop, NeitherArmIsFlaggedNearASingularityInTheGraspPosture) {
  TwoArmTeleopRig rig(loadScenarioConfig("bimanual-teleop", {}));
  for (int k = 0; k < 50; ++k) {
    ASSERT_TRUE(rig.tick(sim::OperatorIntent{}, TwoArmReplicaInputs{}));
    for (int h = 0; h < 2; ++h) {
      EXPECT_EQ(
          rig.lastFeedback().arms[static_cast<std::size_t>(h)].status & link::kArmSingularityNear,
          0u)
          << "arm " << h << " tick " << k;
    }
  }
}

}  // namespace
}  // namespace fictel::scenarios
