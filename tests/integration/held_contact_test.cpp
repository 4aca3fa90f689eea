// Held contact under delay (scenario contact-hold, realistic sensing and model mismatch as
// configured): the tool rests on the stiff table and in the soft block for 10 s each. With the
// default local-model feedback it stays there over delay × feedback rate × loss × K_H; direct
// feedback is reported unstable where it hammers; the verdicts are honest (too short, no link).
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/teleop_rig.h>

#include "alloc_counter.h"

namespace fictel::scenarios {
namespace {

constexpr double kFicMaxForce_N = 50.0;  // interaction.nlpd.linear.max_force (gains.yaml)

nlohmann::json hold(const std::string& tag, std::vector<std::string> o) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("held_" + tag);
  return runScenario("contact-hold", o, {.out_dir = dir.string(), .progress = false});
}

std::vector<std::string> link(double delay, double fb, double loss, double k_h) {
  return {"link.delay_s=" + std::to_string(delay), "link.feedback_hz=" + std::to_string(fb),
          "link.loss=" + std::to_string(loss), "master.feedback.k_h.from_grasp=false",
          "master.feedback.k_h.fixed=" + std::to_string(k_h)};
}

// Engage, press the tool onto the table, hold it from 3 s to 9 s, lift at 10 s.
sim::KeyframeScript pressHoldLift() {
  return sim::KeyframeScript({{0.0, {}, 1.0, 0},
                              {0.3, {}, 1.0, master::kButtonEngage},
                              {0.35, {}, 1.0, 0},
                              {1.5, {Vec3(0.0, -0.035, 0.0), Quat::Identity()}, 0.5, 0},
                              {3.0, {Vec3(0.0, -0.035, -0.05), Quat::Identity()}, 0.5, 0},
                              {9.0, {Vec3(0.0, -0.035, -0.05), Quat::Identity()}, 0.5, 0},
                              {10.0, {Vec3(0.0, -0.035, 0.0), Quat::Identity()}, 0.5, 0}});
}

using Point = std::tuple<double, double, double, double>;  // delay, feedback, loss, K_H

class HeldContact : public ::testing::TestWithParam<Point> {};

TEST_P(HeldContact, TheToolRestsOnBothSurfacesWithBoundedForce) {
  const auto [delay, fb, loss, k_h] = GetParam();
  const nlohmann::json s = hold("p" + std::to_string(static_cast<int>(1e3 * delay)) + "_" +
                                    std::to_string(static_cast<int>(fb)) + "_" +
                                    std::to_string(static_cast<int>(100 * loss)) + "_" +
                                    std::to_string(static_cast<int>(10 * k_h)),
                                link(delay, fb, loss, k_h));
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["verdict"], "stable");
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_EQ(s["simulator_overflows"], 0);  // every contact fitted the model's <size>
  EXPECT_EQ(s["holds"], 2);                // the table and the block, both in contact
  EXPECT_EQ(s["bounces_during_hold"], 0);
  EXPECT_GE(s["hold_min_within_band"].get<double>(), 0.9);
  EXPECT_LE(s["max_contact_force_after_impact_n"].get<double>(),
            std::min(1.2 * kFicMaxForce_N, 70.0));
  // One press each; an impact on the stiff table may rebound once (tens of ms) before it rests.
  EXPECT_GE(s["contact_episodes"].get<int>(), 2);
  EXPECT_LE(s["contact_episodes"].get<int>(), 4);
  // Transparency: in steady held contact the operator feels K_H·h_e (settling takes round trips:
  // at 2 s each way the soft block has not converged within its 10 s hold).
  if (delay <= 1.0) {
    EXPECT_LE(s["steady_force_error_rel"].get<double>(), 0.2);
  }
  EXPECT_EQ(s["limit_violations"], 0);
}

INSTANTIATE_TEST_SUITE_P(DelayFeedbackLossGain, HeldContact,
                         ::testing::Values(Point{0.0, 1000.0, 0.0, 1.0}, Point{0.1, 10.0, 0.0, 0.5},
                                           Point{0.25, 100.0, 0.1, 1.0}, Point{0.5, 10.0, 0.2, 1.0},
                                           Point{1.0, 10.0, 0.2, 0.5}, Point{2.0, 10.0, 0.1, 1.0}));

TEST(HeldContactVerdicts, DirectFeedbackThatBouncesIsNotCalledStable) {
  // Direct K_H·h_e at 1 s one way: the tool leaves the table during the hold and comes back.
  const nlohmann::json s = hold("direct", [] {
    auto o = link(1.0, 10.0, 0.0, 0.5);
    o.push_back("master.feedback.method=direct");
    return o;
  }());
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["verdict"], "unstable");
  EXPECT_FALSE(s["stable"].get<bool>());
  EXPECT_EQ(s["feedback_method"], "direct");
  EXPECT_GT(s["max_contact_force_after_impact_n"].get<double>(), 70.0);
  EXPECT_FALSE(s["unstable_reasons"].empty());
}

TEST(HeldContactVerdicts, ALinkThatLosesEverythingIsNeverStable) {
  const nlohmann::json s = hold("loss1", link(0.1, 10.0, 1.0, 0.5));
  EXPECT_EQ(s["verdict"], "no teleoperation");
  EXPECT_FALSE(s["stable"].get<bool>());
}

TEST(HeldContactVerdicts, ARunTooShortForItsWindowsSaysSo) {
  // 2 s each way: the last window would start after the run ends.
  auto o = link(2.0, 10.0, 0.0, 0.5);
  o.push_back("teleop.duration=20");
  const nlohmann::json s = hold("short", o);
  EXPECT_EQ(s["verdict"], "too short") << s.dump();
  EXPECT_FALSE(s["stable"].get<bool>());
}

TEST(HeldContactTwoPortTdpa, TheChannelStaysPassiveAndTheForceBounded) {
  // The peer with energy across the channel: it never hammers (its holds may creep while the
  // energy the operator supplies trickles across, docs/held_contact.md); at 1 s with 20 % loss
  // each port, every tick, has put out no more than the other side had put in as last heard.
  auto near = link(0.25, 10.0, 0.0, 0.5);
  near.push_back("master.feedback.method=tdpa-2port");
  const nlohmann::json s = hold("tdpa2", near);
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_EQ(s["bounces_during_hold"], 0);
  EXPECT_LE(s["max_contact_force_after_impact_n"].get<double>(), 1.2 * kFicMaxForce_N);

  auto o = link(1.0, 10.0, 0.2, 1.0);
  o.push_back("master.feedback.method=tdpa-2port");
  TeleopRig rig(loadScenarioConfig("contact-hold", o));
  const sim::KeyframeScript script = pressHoldLift();
  double peak = 0.0;
  for (int k = 0; k < 11000; ++k) {
    ASSERT_TRUE(rig.tick(script.at(rig.time())));
    const master::TwoPortTdpaMaster& m = rig.master().virtualFeedback().twoPortTdpa();
    const replica::TwoPortTdpaReplica& r = rig.replicaTdpa();
    ASSERT_GE(m.observedEnergy(), -1e-9) << "t = " << rig.time();
    ASSERT_GE(r.observedEnergy(), -1e-12) << "t = " << rig.time();
    // What each side heard is no more than what the other side has booked.
    ASSERT_LE(m.energyOut(), r.energyIn() + 1e-9);
    ASSERT_LE(r.energyOut(), m.energyIn() + 1e-9);
    if (rig.time() > 4.0) peak = std::max(peak, rig.replica().plant().contactForce().norm());
  }
  EXPECT_EQ(rig.master().virtualFeedback().twoPortTdpa().clippedTicks(), 0u);
  EXPECT_GT(rig.replicaTdpa().energyOut(), 0.0);  // it did press, with energy from the master
  EXPECT_LT(peak, 1.2 * kFicMaxForce_N);
}

TEST(HeldContactWaveVariables, TheChannelStaysPassiveAndTheForceBounded) {
  // Wave variables at 0.5 s one way, 10 Hz feedback, 10 % loss: at every tick each side has
  // played no more wave energy than the other side sent, so the channel has given out no more
  // energy than it took in; the held press stays bounded.
  auto o = link(0.5, 10.0, 0.1, 1.0);
  o.push_back("master.feedback.method=wave");
  TeleopRig rig(loadScenarioConfig("contact-hold", o));
  const sim::KeyframeScript script = pressHoldLift();
  double peak = 0.0, pressed = 0.0;
  for (int k = 0; k < 11000; ++k) {
    ASSERT_TRUE(rig.tick(script.at(rig.time())));
    const master::VirtualFeedback& m = rig.master().virtualFeedback();
    const replica::WaveCommand& r = rig.replicaWave();
    ASSERT_LE(r.waveEnergyIn(), m.waveEnergyOut() + 1e-12) << "t = " << rig.time();
    ASSERT_LE(m.waveEnergyIn(), r.waveEnergyOut() + 1e-12) << "t = " << rig.time();
    const double force = rig.replica().plant().contactForce().norm();
    if (rig.time() > 4.0) peak = std::max(peak, force);
    if (rig.time() > 8.0 && rig.time() < 9.0) pressed = std::max(pressed, force);
  }
  EXPECT_GT(rig.replicaWave().waveEnergyIn(), 0.0);
  EXPECT_GT(pressed, 1.0);  // it did press
  EXPECT_LT(peak, 1.2 * kFicMaxForce_N);
}

TEST(HeldContactRig, TheTickDoesNotAllocateWhileTheModelRendersAContact) {
  TeleopRig rig(loadScenarioConfig("contact-hold", link(0.25, 10.0, 0.1, 1.0)));
  sim::KeyframeScript script({{0.0, {}, 1.0, 0},
                              {0.3, {}, 1.0, master::kButtonEngage},
                              {0.35, {}, 1.0, 0},
                              {1.5, {Vec3(0.0, -0.035, 0.0), Quat::Identity()}, 0.5, 0},
                              {3.0, {Vec3(0.0, -0.035, -0.05), Quat::Identity()}, 0.5, 0}});
  for (int k = 0; k < 5000; ++k) ASSERT_TRUE(rig.tick(script.at(rig.time())));  // pressed
  ASSERT_TRUE(rig.master().diagnostics().feedback.local_model.has_plane);
  std::size_t allocations = 0;
  for (int k = 0; k < 2000; ++k) {
    const sim::OperatorIntent intent = script.at(rig.time());
    fictel::testing::AllocationGuard guard;
    ASSERT_TRUE(rig.tick(intent));
    allocations += guard.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(rig.replica().plant().contactForce().norm(), 2.0);
}

}  // namespace
}  // namespace fictel::scenarios
