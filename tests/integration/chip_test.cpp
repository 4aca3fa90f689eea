// `fictel run chip`: one device drives two arms with tactile domes through the link; their FCs
// take a 1.5 g potato chip that breaks above 2 N, the pair holds it, yields to the user's push and
// carries it where the operator moves. The verdicts must be false when the chip breaks, and the
// admittance must be what makes the pair yield.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

nlohmann::json chip(const std::string& tag, const std::vector<std::string>& overrides = {}) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("chip_" + tag);
  return runScenario("chip", overrides,
                     {.out_dir = dir.string(), .progress = false, .plot = false});
}

TEST(Chip, TheChipIsTakenHeldPushedAndCarriedWhole) {
  const nlohmann::json s = chip("default");
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_TRUE(s["stable"].get<bool>());
  EXPECT_TRUE(s["chip_intact"].get<bool>());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_EQ(s["coordination_qp_failures"], 0);
  EXPECT_EQ(s["engage_failures"], 0);
  EXPECT_EQ(s["log_rows"], 21000);  // every cycle logged
  // Held at the squeeze asked (1 N, closed on the domes' readings), under its strength, steadily.
  EXPECT_NEAR(s["hold_squeeze_n"].get<double>(), 1.0, 0.05);
  EXPECT_LT(s["max_squeeze_force_n"].get<double>(), 1.5);
  EXPECT_LT(s["hold_squeeze_std_n"].get<double>(), 0.05);
  // The pair follows the push and the carry, and keeps its grip's shape.
  EXPECT_GT(s["push_followed_mm"].get<double>(), 4.0);
  // The operator feels the push through the domes: K_H 0.5 of its 0.34 N peak, less the lag.
  EXPECT_GT(s["felt_push_n"].get<double>(), 0.08);
  EXPECT_LT(s["felt_push_n"].get<double>(), 0.25);
  EXPECT_LT(s["carry_tracking_rms_mm"].get<double>(), 10.0);
  EXPECT_LT(s["relative_pose_error_mm"].get<double>(), 2.0);
  EXPECT_LT(s["chip_off_grasp_mm"].get<double>(), 2.0);
  for (const char* arm : {"left", "right"}) {
    EXPECT_EQ(s[arm]["limit_violations"], 0) << arm;
    EXPECT_LE(s[arm]["max_torque_rate_nm_s"].get<double>(), 1000.0) << arm;
    // The domes read the squeeze closer than the joint torques do (their calibration error
    // aside: a few per cent of 0.7 N).
    const double tactile = s["squeeze_estimate"]["tactile"][arm]["rms_error_n"].get<double>();
    const double joint = s["squeeze_estimate"]["joint_torque"][arm]["rms_error_n"].get<double>();
    EXPECT_LT(tactile, 0.05) << arm;
    EXPECT_LT(tactile, joint) << arm;
  }
}

TEST(Chip, WithoutTheAdmittanceThePairStandsAgainstThePush) {
  const nlohmann::json on = chip("admittance_on");
  const nlohmann::json off = chip("admittance_off", {"task.admittance=false"});
  SCOPED_TRACE(off.dump());
  EXPECT_TRUE(off["chip_intact"].get<bool>());
  // The impedance alone gives way by the push over the hands' stiffness: a millimetre or so.
  EXPECT_LT(off["push_followed_mm"].get<double>(), 0.3 * on["push_followed_mm"].get<double>());
}

TEST(Chip, ALongerLossierLinkStillCarriesItWhole) {
  const nlohmann::json s = chip("slow_link", {"link.delay_s=0.2", "link.loss=0.1"});
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["chip_intact"].get<bool>());
  EXPECT_TRUE(s["stable"].get<bool>());
  EXPECT_NEAR(s["hold_squeeze_n"].get<double>(), 1.0, 0.05);
}

TEST(Chip, WithoutTheSqueezeLoopTheHandsPositionControlHoldsTheSqueezeBelowThePlan) {
  const nlohmann::json s = chip("no_squeeze_loop", {"task.squeeze_control=false"});
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["chip_intact"].get<bool>());
  EXPECT_NEAR(s["max_planned_squeeze_n"].get<double>(), 1.0, 0.01);
  EXPECT_LT(s["hold_squeeze_n"].get<double>(), 0.85);  // 0.40 measured
}

TEST(Chip, ASqueezeAskedBeyondWhatTheChipMayTakeIsCappedByItsLimit) {
  // grasp.contact.max_normal_force (1.5 N) caps the loop as it caps the planned wrenches.
  const nlohmann::json s = chip("too_hard", {"task.squeeze_n=2.5"});
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["chip_intact"].get<bool>());
  EXPECT_NEAR(s["hold_squeeze_n"].get<double>(), 1.5, 0.08);
  EXPECT_LT(s["max_squeeze_force_n"].get<double>(), 2.0);
}

TEST(Chip, PressingTooHardBreaksTheChipAndTheRunIsNotStable) {
  // Each FC asked for 3 N: the left dome pushes the chip out of the fingers onto the right one,
  // and the squeeze passes 2 N.
  const nlohmann::json s = chip("crush", {"task.contact_force_n=3"});
  SCOPED_TRACE(s.dump());
  EXPECT_FALSE(s["chip_intact"].get<bool>());
  EXPECT_FALSE(s["stable"].get<bool>());
  EXPECT_GT(s["max_squeeze_force_n"].get<double>(), 2.0);
  EXPECT_GT(s["chip_broken_at_s"].get<double>(), 0.5);  // the left FC is switched on at 0.5 s
  EXPECT_LT(s["chip_broken_at_s"].get<double>(), 4.0);  // before coordination
}

TEST(Chip, ARunStoppedBeforeTheHoldIsNotCalledStable) {
  requestStop();  // as Ctrl-C does: the run stops at its first cycle
  const nlohmann::json s = chip("stopped");
  clearStopRequest();
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["interrupted"].get<bool>());
  EXPECT_FALSE(s["completed"].get<bool>());
  EXPECT_FALSE(s["stable"].get<bool>());
}

TEST(Chip, ABadChipOrDomeIsRefusedNamingTheKey) {
  for (const auto& [override_, key] : std::vector<std::pair<std::string, std::string>>{
           {"chip.break_force_n=-1", "chip.break_force_n"},
           {"tactile.modulus_pa=0", "tactile.modulus_pa"},
           {"task.left_scale_error=0.9", "task.left_scale_error"},
           {"chip.normal=[0, 0, 0]", "chip.normal"}}) {
    try {
      chip("bad", {override_});
      ADD_FAILURE() << "accepted " << override_;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fictel::scenarios
