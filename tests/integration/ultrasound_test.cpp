// `fictel run ultrasound`: the sonographer leans the probe onto the layered gel by feel, holds
// 5–15 N over a 10 cm scan across two inclusions, under 0.1 s of delay and 10 Hz feedback, the
// clinical ceiling never reached; B-mode images at the chosen instants, dark before contact.
#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

std::filesystem::path dirOf(const std::string& tag) {
  return std::filesystem::path(::testing::TempDir()) / ("ultrasound_" + tag);
}

nlohmann::json scan(const std::string& tag, const std::vector<std::string>& overrides = {}) {
  return runScenario("ultrasound", overrides,
                     {.out_dir = dirOf(tag).string(), .progress = false, .plot = false});
}

TEST(Ultrasound, TheScanHoldsContactAtTheForceAimedAtUnderTheCeiling) {
  const nlohmann::json s = scan("default");
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["verdict"], "stable");
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_GE(s["contact_fraction"].get<double>(), 0.9);
  EXPECT_LE(s["max_force_n"].get<double>(), 35.0);
  EXPECT_LE(s["max_scan_force_n"].get<double>(), 15.0);
  // Against the 10 N meant (5 N felt at K_H 0.5): robotic constant-force scans reach ≈ 0.6 N.
  EXPECT_LE(s["force_rms_error_n"].get<double>(), 1.0);
  // The replica's stiffness answers the gel (the FIC's profile past its knee), bounded.
  EXPECT_GE(s["scan_k_eff_min_n_m"].get<double>(), 499.0);
  EXPECT_GT(s["scan_k_eff_max_n_m"].get<double>(), s["scan_k_eff_min_n_m"].get<double>());
}

TEST(Ultrasound, BmodeImagesAtTheChosenInstantsDarkBeforeContact) {
  const nlohmann::json s = scan("images");
  const nlohmann::json& images = s["bmode_images"];
  ASSERT_EQ(images.size(), 5u);
  EXPECT_FALSE(images[0]["in_contact"].get<bool>());  // 2 s: still above the gel
  for (std::size_t i = 1; i < images.size(); ++i) {
    EXPECT_TRUE(images[i]["in_contact"].get<bool>()) << i;
    EXPECT_GT(images[i]["probe_force_n"].get<double>(), 5.0) << i;
  }
  // Over each inclusion when the script says so (within 1 cm: the probe lags the hand).
  EXPECT_NEAR(images[2]["probe_y_m"].get<double>(), 0.035, 0.01);
  EXPECT_NEAR(images[4]["probe_y_m"].get<double>(), -0.04, 0.01);
  for (const auto& image : images) {
    std::ifstream in(dirOf("images") / image["file"].get<std::string>(), std::ios::binary);
    std::string head(8, '\0');
    in.read(head.data(), 8);
    EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8)) << image["file"];
  }
}

TEST(Ultrasound, WithTheFcHoldingTheForceTheErrorStaysSmall) {
  const nlohmann::json s = scan("fc", {"teleop.force_control=[[6,1,4,0,0,-10],[40,0,0,0,0,0]]"});
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["verdict"], "stable");
  EXPECT_LE(s["force_rms_error_n"].get<double>(), 1.0);
  EXPECT_GE(s["contact_fraction"].get<double>(), 0.9);
}

TEST(Ultrasound, AnApproachThatRingsUnderHalfASecondAndLossIsNotCalledStable) {
  // At 0.5 s each way with 20 % loss the sonographer's lean meets the gel a round trip late: the
  // probe force swings 5–25 N for a second before it settles (what the figure shows).
  const nlohmann::json s = scan("slow_link", {"link.delay_s=0.5", "link.loss=0.2"});
  EXPECT_EQ(s["verdict"], "unstable");
  const auto reasons = s["unstable_reasons"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(reasons.begin(), reasons.end(), "force oscillation during approach"),
            reasons.end())
      << s["unstable_reasons"].dump();
  EXPECT_LE(s["max_force_n"].get<double>(), 35.0);  // the ceiling holds even so
}

TEST(Ultrasound, SnapshotsOfTheSceneAreRenderedHeadless) {
  // MuJoCo offscreen through EGL (Mesa's surfaceless platform: no display, no GPU needed).
  const auto dir = dirOf("snapshots");
  const nlohmann::json s =
      runScenario("ultrasound", {"teleop.duration=8"},
                  {.out_dir = dir.string(), .progress = false, .plot = false, .snapshots = true});
  ASSERT_FALSE(s.contains("snapshot_error")) << s["snapshot_error"];
  const nlohmann::json& shots = s["snapshots"];
  ASSERT_EQ(shots.size(), 1u);  // 7 s (the others fall after the run's end)
  const auto file = dir / shots[0]["file"].get<std::string>();
  std::string png(std::filesystem::file_size(file), '\0');
  std::ifstream(file, std::ios::binary).read(png.data(), static_cast<std::streamsize>(png.size()));
  ASSERT_GT(png.size(), 640u * 480u);  // stored blocks: ≈ 3 bytes a pixel
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png[25], '\x02');  // IHDR colour type: RGB
  // Not a blank frame: the bytes of the image vary (robot, phantom, floor, sky).
  std::size_t distinct = 0;
  std::array<bool, 256> seen{};
  for (std::size_t i = 100; i < png.size(); ++i) {
    const auto b = static_cast<unsigned char>(png[i]);
    if (!seen[b]) ++distinct;
    seen[b] = true;
  }
  EXPECT_GT(distinct, 100u);
}

TEST(Ultrasound, SweepsTakeNoSnapshotsUnlessAsked) {
  const nlohmann::json s = scan("no_snapshots", {"teleop.duration=8"});
  EXPECT_TRUE(s["snapshots"].empty());
}

}  // namespace
}  // namespace fictel::scenarios
