// `fictel run scalpel`: one device, switched between two arms: the hand pressed onto a silicone pad
// keeps pressing while the scalpel makes 16 cuts, the last two across the earlier incisions. The
// verdict must be false when the pad is not held (it slides with the blade), and the record must
// show what the blade did.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/config/config.h>
#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

nlohmann::json scalpel(const std::string& tag, const std::vector<std::string>& overrides = {}) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("scalpel_" + tag);
  return runScenario("scalpel", overrides,
                     {.out_dir = dir.string(), .progress = false, .plot = false});
}

const nlohmann::json& defaultRun() {
  static const nlohmann::json s = scalpel("default");
  return s;
}

TEST(Scalpel, SixteenCutsWhileTheHandHoldsThePadDown) {
  const nlohmann::json& s = defaultRun();
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_TRUE(s["stable"].get<bool>());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_EQ(s["incisions"], 16);
  ASSERT_EQ(s["cuts"].size(), 16u);
  for (std::size_t i = 0; i < 16; ++i) {
    const nlohmann::json& c = s["cuts"][i];
    SCOPED_TRACE("cut " + std::to_string(i + 1));
    EXPECT_EQ(c["incisions"], 1);
    EXPECT_GE(c["contact_fraction"].get<double>(), 0.9);
    // As long as planned (the puncture and the lift add a few mm), within the paper's ≈ 5 mm of
    // the straight line.
    EXPECT_NEAR(c["length_mm"].get<double>(), c["planned_length_mm"].get<double>(),
                0.15 * c["planned_length_mm"].get<double>());
    EXPECT_LT(c["max_lateral_deviation_mm"].get<double>(), 5.0);
    // The blade meets the puncture force (2 N) and the cutting force; never a hammer.
    EXPECT_GT(c["peak_force_n"].get<double>(), 1.5);
    EXPECT_LT(c["peak_force_n"].get<double>(), 10.0);
    if (i < 14) {
      EXPECT_EQ(c["crossed_incisions"], 0);
    }
  }
  // The snapshots draw every incision: a mark per 4 mm of it.
  double total_mm = 0.0;
  for (const nlohmann::json& c : s["cuts"]) total_mm += c["length_mm"].get<double>();
  EXPECT_GE(s["marks_drawn"].get<double>(), 0.9 * total_mm / 4.0);
  EXPECT_LE(s["marks_drawn"].get<double>(), 1.1 * total_mm / 4.0 + 16);
  // The last two run across most of the first fourteen.
  EXPECT_GE(s["cuts"][14]["crossed_incisions"].get<int>(), 8);
  EXPECT_GE(s["cuts"][15]["crossed_incisions"].get<int>(), 8);
  // The hand, left pressing when the device went to the scalpel, keeps pressing, steadily, and
  // the pad stays where it was.
  EXPECT_GT(s["hold_force_min_n"].get<double>(), 5.0);
  EXPECT_LT(s["hold_force_n"].get<double>(), 20.0);
  EXPECT_LT(s["hold_force_std_n"].get<double>(), 0.5);
  EXPECT_EQ(s["pad_max_slip_mm"].get<double>(), 0.0);
  for (const char* arm : {"left", "right"}) {
    EXPECT_EQ(s[arm]["limit_violations"], 0) << arm;
    EXPECT_LE(s[arm]["max_torque_rate_nm_s"].get<double>(), 1000.0) << arm;
  }
}

TEST(Scalpel, AnUnheldPadSlidesWithTheBladeAndTheRunIsNotStable) {
  const nlohmann::json s = scalpel("unheld", {"task.press_depth_m=0.002"});  // the hand hovers
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_FALSE(s["stable"].get<bool>());
  EXPECT_LT(s["hold_force_n"].get<double>(), 0.5);
  EXPECT_GT(s["pad_max_slip_mm"].get<double>(), 5.0);
  // The crossing cuts, drawn while the pad is dragged along, are short of their plan.
  EXPECT_LT(s["cuts"][15]["length_mm"].get<double>(),
            0.9 * defaultRun()["cuts"][15]["length_mm"].get<double>());
}

TEST(Scalpel, ALongerLossierLinkStillCutsCleanly) {
  const nlohmann::json s = scalpel("slow_link", {"link.delay_s=0.2", "link.loss=0.1"});
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["stable"].get<bool>());
  EXPECT_EQ(s["incisions"], 16);
  EXPECT_LT(s["max_lateral_deviation_mm"].get<double>(), 5.0);
}

TEST(Scalpel, ACutOffThePadOrBeyondTheWristIsRefusedByName) {
  const auto errorOf = [](const std::string& set) {
    try {
      scalpel("bad", {set});
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOf("task.cuts=[[0.09, 0.0, 0.0, 0.03]]").find("task.cuts[0]' runs off the pad"),
            std::string::npos);
  EXPECT_NE(errorOf("task.cuts=[[0.0, 0.0, 3.0, 0.03]]").find("task.cuts[0][2]' (heading)"),
            std::string::npos);
  EXPECT_NE(errorOf("task.cuts=[[0.0, 0.0, 0.0, -0.03]]").find("task.cuts[0][3]' (length)"),
            std::string::npos);
}

}  // namespace
}  // namespace fictel::scenarios
