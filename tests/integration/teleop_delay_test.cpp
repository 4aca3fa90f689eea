// Closed-loop bilateral teleoperation through the simulated link (scenarios free-space and
// contact, TeleopRig): the stability sweep over one-way delay × feedback rate × loss, contact
// under delay, the force path master ← replica, the watchdog, and config validation.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/teleop_rig.h>

#include "alloc_counter.h"

namespace fictel::scenarios {
namespace {

constexpr double kDeviceForceLimit_N = 12.0;  // Sigma.7 translational force
constexpr double kFicMaxForce_N = 50.0;       // interaction.nlpd.linear.max_force (gains.yaml)

std::string outDir(const std::string& tag) {
  const std::filesystem::path p = std::filesystem::path(::testing::TempDir()) / ("teleop_" + tag);
  return p.string();
}

nlohmann::json run(const std::string& scenario, double delay, double feedback_hz, double loss,
                   const std::string& tag, std::vector<std::string> extra = {}) {
  std::vector<std::string> o{"link.delay_s=" + std::to_string(delay),
                             "link.feedback_hz=" + std::to_string(feedback_hz),
                             "link.loss=" + std::to_string(loss)};
  o.insert(o.end(), extra.begin(), extra.end());
  return runScenario(scenario, o, {.out_dir = outDir(tag), .progress = false});
}

/// Column `name` of a CSV written by sim::Recorder.
std::vector<double> column(const std::string& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  std::string cell;
  int idx = -1;
  for (int i = 0; std::getline(header, cell, ','); ++i) {
    if (cell == name) idx = i;
  }
  EXPECT_GE(idx, 0) << name;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    for (int i = 0; std::getline(row, cell, ','); ++i) {
      if (i == idx) out.push_back(std::stod(cell));
    }
  }
  return out;
}

// ---- The sweep: every combination is bounded, safe, and ends where the operator left it. -------

using SweepPoint = std::tuple<double, double, double>;  // delay [s], feedback [Hz], loss

class TeleopSweep : public ::testing::TestWithParam<SweepPoint> {};

TEST_P(TeleopSweep, FreeSpaceIsStableWithinLimitsAndTheReplicaEndsAtTheTarget) {
  const auto [delay, fb, loss] = GetParam();
  const std::string tag = "fs_" + std::to_string(static_cast<int>(delay * 1000)) + "_" +
                          std::to_string(static_cast<int>(fb)) + "_" +
                          std::to_string(static_cast<int>(loss * 100));
  const nlohmann::json s = run("free-space", delay, fb, loss, tag);
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_EQ(s["limit_violations"], 0);
  EXPECT_LE(s["max_device_force_n"].get<double>(), kDeviceForceLimit_N + 1e-9);  // C_M clips to it
  EXPECT_TRUE(s["energy_window_after_rest"].get<bool>());
  EXPECT_LE(s["energy_growth_ratio"].get<double>(), 1.0);
  EXPECT_TRUE(s["stable"].get<bool>());
  // The operator stops at 11 s; two delays and a few seconds later the replica is on x_d.
  EXPECT_LT(s["final_error_m"].get<double>(), 1e-3);
  // The replica moved (the operator's 4 cm moves arrived): the tracking error is not trivial
  // but stays below the size of the moves.
  EXPECT_GT(s["tracking_rms_m"].get<double>(), 1e-3);
  EXPECT_LT(s["tracking_rms_m"].get<double>(), 0.04);
  EXPECT_EQ(s["qp_failures"], 0);
  EXPECT_EQ(s["contact_episodes"], 0);  // free space
  EXPECT_GE(s["engage_time_s"].get<double>(), 0.0);

  // The link did what it was told: loss fraction within 5 σ of the binomial, feedback rate.
  const double sent = s["command_link"]["sent"].get<double>();
  const double lost = s["command_link"]["lost"].get<double>();
  EXPECT_NEAR(lost / sent, loss, 5.0 * std::sqrt(loss * (1.0 - loss) / sent) + 1e-12);
  const double sim_s = s["sim_seconds"].get<double>();
  const double fb_sent = s["feedback_link"]["sent"].get<double>();
  EXPECT_NEAR(fb_sent, std::min(fb, 1000.0) * sim_s, 2.0);
  EXPECT_EQ(s["master_feedback_faults"], 0);
  EXPECT_EQ(s["master_lag_lookups_missed"], 0);
  // With lossy commands at 1 kHz the 0.1 s watchdog never fires (that needs ~100 losses in a row).
  EXPECT_EQ(s["gate_holds"], 0);
}

INSTANTIATE_TEST_SUITE_P(DelayFeedbackLoss, TeleopSweep,
                         ::testing::Combine(::testing::Values(0.0, 0.05, 0.25, 0.5, 1.0),
                                            ::testing::Values(1000.0, 10.0),
                                            ::testing::Values(0.0, 0.1)));

TEST(TeleopDelay, TrackingErrorGrowsWithTheDelay) {
  // x_d is compared with the replica at the same instant: a longer delay must mean a larger RMS.
  double prev = 0.0;
  for (double d : {0.0, 0.05, 0.25, 0.5, 1.0}) {
    const nlohmann::json s = run("free-space", d, 10.0, 0.0, "mono");
    const double rms = s["tracking_rms_m"].get<double>();
    EXPECT_GT(rms, prev) << "delay " << d;
    prev = rms;
  }
}

TEST(TeleopDelay, SameSeedSameRunDifferentSeedDifferentLosses) {
  const nlohmann::json a = run("free-space", 0.05, 10.0, 0.1, "seed_a");
  const nlohmann::json b = run("free-space", 0.05, 10.0, 0.1, "seed_b");
  const nlohmann::json c = run("free-space", 0.05, 10.0, 0.1, "seed_c", {"link.seed=7"});
  EXPECT_EQ(a["tracking_rms_m"].get<double>(), b["tracking_rms_m"].get<double>());
  EXPECT_EQ(a["command_link"]["lost"], b["command_link"]["lost"]);
  EXPECT_NE(a["command_link"]["lost"], c["command_link"]["lost"]);
}

// ---- Contact ----------------------------------------------------------------------------------

class TeleopContact : public ::testing::TestWithParam<double> {};

TEST_P(TeleopContact, PressingTheSurfaceAndTheBlockStaysBounded) {
  const double delay = GetParam();
  const nlohmann::json s =
      run("contact", delay, 10.0, 0.0, "contact_" + std::to_string(static_cast<int>(delay * 1e3)));
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_EQ(s["limit_violations"], 0);
  EXPECT_GT(s["max_contact_force_n"].get<double>(), 5.0);  // contact did happen
  // Bounded by the FIC's force saturation (plus impact transients on the F/T sensor).
  EXPECT_LT(s["max_contact_force_n"].get<double>(), 2.0 * kFicMaxForce_N);
  EXPECT_LE(s["max_device_force_n"].get<double>(), kDeviceForceLimit_N + 1e-9);  // C_M clips to it
  EXPECT_GT(s["force_feedback_rms_n"].get<double>(), 0.5);  // the operator felt it
  // Two presses: at least two contact episodes (the tool may also re-touch on lift-off, and
  // bounces on the stiff surface under delay; the sweep reports the count).
  EXPECT_GE(s["contact_episodes"].get<int>(), 2);
  EXPECT_TRUE(s["energy_window_after_rest"].get<bool>());
  EXPECT_LE(s["energy_growth_ratio"].get<double>(), 1.0);
  EXPECT_TRUE(s["stable"].get<bool>());
  EXPECT_LT(s["final_error_m"].get<double>(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Delays, TeleopContact, ::testing::Values(0.0, 0.5));

TEST(TeleopContact, WithoutDelayTheHandleRendersKhTimesTheReplicaForce) {
  // Steady press on the stiff surface (4.5–5.5 s of the script) at 1 kHz feedback, no delay: the
  // device force is K_H·|h_e| (K_H = 0.5 at grasp 0.5; centring and limit terms are small).
  const nlohmann::json s = run("contact", 0.0, 1000.0, 0.0, "kh");
  const std::string csv = (std::filesystem::path(outDir("kh")) / "log.csv").string();
  const auto t = column(csv, "time"), h = column(csv, "h_e_norm"),
             f = column(csv, "device_force_n"), kh = column(csv, "k_h");
  ASSERT_EQ(t.size(), h.size());
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 4.5 || t[i] > 5.5) continue;
    ASSERT_GT(h[i], 3.0) << "not in contact at t = " << t[i];
    EXPECT_NEAR(kh[i], 0.5, 0.01);
    EXPECT_NEAR(f[i], kh[i] * h[i], 0.15 * kh[i] * h[i]) << "t = " << t[i];
    ++n;
  }
  EXPECT_GT(n, 900);
}

// ---- Watchdog and configuration ----------------------------------------------------------------

TEST(TeleopRigTest, ALinkThatLosesEverythingLeavesTheReplicaHolding) {
  config::Config c = loadScenarioConfig("free-space", {"link.loss=1.0"});
  TeleopRig rig(c);
  sim::KeyframeScript script({{0.0, {}, 1.0, 0},
                              {0.3, {}, 1.0, master::kButtonEngage},
                              {0.35, {}, 1.0, 0},
                              {0.8, {}, 0.5, 0},
                              {2.0, {Vec3(0.04, 0.0, 0.0), Quat::Identity()}, 0.5, 0}});
  for (int k = 0; k < 3000; ++k) ASSERT_TRUE(rig.tick(script.at(rig.time())));
  EXPECT_EQ(rig.master().state(), link::OperatorState::kEnabled);
  EXPECT_GT((rig.master().mapping().desired(0).p - rig.replica().startPose().p).norm(), 0.03);
  EXPECT_EQ(rig.gate().state, replica::GateState::kHolding);
  EXPECT_EQ(rig.gate().reason, replica::HoldReason::kNoCommand);
  EXPECT_LT((rig.replicaPose().p - rig.replica().startPose().p).norm(), 1e-3);
  EXPECT_EQ(rig.master().counters().feedback_messages, 0u);
}

TEST(TeleopRigTest, TheTickDoesNotAllocateOnALossyDelayedLink) {
  // Both sides' 1 kHz paths, the channels and the receivers: everything is sized at construction.
  TeleopRig rig(loadScenarioConfig("free-space",
                                   {"link.delay_s=0.25", "link.feedback_hz=10", "link.loss=0.1"}));
  sim::KeyframeScript script({{0.0, {}, 1.0, 0},
                              {0.3, {}, 1.0, master::kButtonEngage},
                              {0.35, {}, 1.0, 0},
                              {0.8, {}, 0.5, 0},
                              {3.0, {Vec3(0.0, 0.03, -0.02), Quat::Identity()}, 0.5, 0}});
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(rig.tick(script.at(rig.time())));  // warm-up
  std::size_t allocations = 0;
  for (int k = 0; k < 3000; ++k) {
    const sim::OperatorIntent intent = script.at(rig.time());
    fictel::testing::AllocationGuard guard;
    ASSERT_TRUE(rig.tick(intent));
    allocations += guard.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(rig.master().state(), link::OperatorState::kEnabled);
  EXPECT_GT(rig.master().counters().feedback_messages, 30u);
}

TEST(TeleopRigTest, TheOperatorsSwitchesStartAsTheGainsFileSays) {
  // interaction.*.enabled = false must reach the replica through the master's commands.
  TeleopRig rig(loadScenarioConfig(
      "free-space", {"interaction.postural.enabled=false",
                     "interaction.dynamics_compensation.enabled=false", "link.delay_s=0.05"}));
  sim::KeyframeScript script({{0.0, {}, 1.0, 0},
                              {0.3, {}, 1.0, master::kButtonEngage},
                              {0.35, {}, 1.0, 0},
                              {0.8, {}, 0.5, 0}});
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(rig.tick(script.at(rig.time())));
  ASSERT_EQ(rig.gate().state, replica::GateState::kFollowing);
  EXPECT_TRUE(rig.gate().switches.load_compensation);
  EXPECT_FALSE(rig.gate().switches.postural);
  EXPECT_FALSE(rig.gate().switches.dynamics_compensation);
}

TEST(TeleopRigTest, BadLinkFieldsAreRejectedByName) {
  for (const auto& [assignment, field] : std::vector<std::pair<std::string, std::string>>{
           {"link.delay_s=-0.1", "link.delay_s"},
           {"link.jitter_s=-0.001", "link.jitter_s"},
           {"link.loss=1.5", "link.loss"},
           {"link.loss=-0.1", "link.loss"},
           {"link.feedback_hz=0", "link.feedback_hz"},
           {"link.feedback_hz=5000", "link.feedback_hz"},
           {"link.seed=-1", "link.seed"},
           {"link.command_timeout_s=0.001", "link.command_timeout_s"}}) {
    const config::Config c = loadScenarioConfig("free-space", {assignment});
    try {
      readLinkConfig(c);
      ADD_FAILURE() << assignment << " accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(readLinkConfig(loadScenarioConfig("free-space", {})));
}

}  // namespace
}  // namespace fictel::scenarios
