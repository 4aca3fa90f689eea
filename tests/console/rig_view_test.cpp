// What the console reads from the rig: the frame (poses, the residual range of each joint), the
// scene's info, without allocating in the loop.
#include <algorithm>
#include <alloc_counter.h>
#include <cstdio>
#include <cstdlib>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fictel/console/console_operator.h>
#include <fictel/console/rig_view.h>
#include <fictel/console/scene_json.h>
#include <fictel/link/messages.h>
#include <fictel/scenarios/scenario.h>

#include "console_test_inputs.h"

namespace fictel::console {
namespace {

TEST(ConsoleRigView, TheFrameGivesEachJointsResidualRangeAndAllocatesNothing) {
  // Joint 1 at 2.75 rad: 0.147 rad from its 2.8973 rad limit, 5 % of its half-range.
  const config::Config c = scenarios::loadScenarioConfig(
      "contact", {"plant.initial_q=[2.75, 0, 0, -1.5707963, 0, 1.5707963, 0.7853982]"});
  scenarios::TeleopRig rig(c);
  ASSERT_TRUE(rig.tick(sim::OperatorIntent{}));
  scenarios::RealtimeLoop loop(net::NodeClock{}, kConsolePeriod_s);
  ConsoleFrame f;
  {
    fictel::testing::AllocationGuard guard;
    fillFrame(rig, Vec3::Zero(), loop, 10.0, 0, f);
    EXPECT_EQ(guard.count(), 0u);
  }
  EXPECT_NEAR(f.joint_margin[0], (2.8973 - 2.75) / 2.8973, 0.01);
  EXPECT_GT(f.joint_margin[3], 0.95);  // joint 4 at mid-range
  for (float m : f.joint_margin) {
    EXPECT_GE(m, 0.0f);
    EXPECT_LE(m, 1.0f);
  }
  EXPECT_GT(f.body_count, 8);
  EXPECT_NEAR(f.tcp_p[2], rig.replicaPose().p.z(), 1e-12);
  const nlohmann::json j = nlohmann::json::parse(frameJson(f));
  EXPECT_EQ(j["joint_margin"].size(), 7u);
  EXPECT_EQ(j["bodies"].size(), static_cast<std::size_t>(f.body_count));

  const nlohmann::json info =
      nlohmann::json::parse(sceneInfo(rig, "contact", 0.04, 0.5, 0.07, true));
  const auto bodies = info["arms"][0]["joint_bodies"].get<std::vector<int>>();
  ASSERT_EQ(bodies.size(), 7u);
  EXPECT_EQ(std::set<int>(bodies.begin(), bodies.end()).size(), 7u);  // one body per joint
  EXPECT_TRUE(std::is_sorted(bodies.begin(), bodies.end()));          // the chain, base to hand
  const nlohmann::json scene =
      nlohmann::json::parse(sceneJson(rig.replica().plant().model(), info.dump()));
  EXPECT_GE(scene["geoms"].size(), 20u);
  EXPECT_EQ(scene["info"]["scenario"], "contact");
}

TEST(ConsoleRigView, NearASingularityTheFrameShowsTheLagAndTheFeedbackSaysSo) {
  // Joint 4 at −0.5 rad from the home posture: the wrist over joint 1's axis (tracking_margin.h).
  const config::Config near = scenarios::loadScenarioConfig(
      "free-space", {"plant.initial_q=[0, 0, 0, -0.5, 0, 1.5707963, 0.7853982]"});
  const config::Config home = scenarios::loadScenarioConfig("free-space", {});
  scenarios::RealtimeLoop loop(net::NodeClock{}, kConsolePeriod_s);
  for (const bool singular : {true, false}) {
    scenarios::TeleopRig rig(singular ? near : home);
    for (int k = 0; k < 20; ++k) ASSERT_TRUE(rig.tick(sim::OperatorIntent{}));
    ConsoleFrame f;
    fillFrame(rig, Vec3::Zero(), loop, 10.0, 0, f);
    const bool flagged = (rig.lastFeedback().arms[0].status & link::kArmSingularityNear) != 0;
    if (singular) {
      EXPECT_GT(f.tracking_lag_s, 0.3f);
      EXPECT_TRUE(flagged);
    } else {
      EXPECT_LT(f.tracking_lag_s, 0.005f);
      EXPECT_FALSE(flagged);
    }
    double norm = 0.0;
    for (float d : f.weak_direction) norm += static_cast<double>(d) * static_cast<double>(d);
    EXPECT_NEAR(norm, 1.0, 1e-5);
    const nlohmann::json j = nlohmann::json::parse(frameJson(f));
    EXPECT_EQ(j["weak_direction"].size(), 6u);
    EXPECT_NEAR(j["tracking_lag_s"].get<double>(), f.tracking_lag_s, 1e-6);
  }
}

// The safety envelope is the replica's map of obstacles: a forbidden sphere 3 cm under the tool.
// The page gets its geometry and the tool's clearance to it; an operator who pushes down into it
// is stopped at its surface and feels C_M resist (the MA's rows bind: the lag is rendered).
TEST(ConsoleRigView, AnOperatorPushingIntoAForbiddenSphereSeesItAndFeelsIt) {
  const config::Config plain = scenarios::loadScenarioConfig("free-space", {});
  const Vec3 tool0 = scenarios::TeleopRig(plain).replicaPose().p;
  const double r = 0.02;
  const Vec3 c = tool0 - Vec3(0.0, 0.0, 0.03 + r);
  char sphere[160];
  std::snprintf(sphere, sizeof sphere, "safety.forbidden_spheres=[[%.17g, %.17g, %.17g, %.17g]]",
                c.x(), c.y(), c.z(), r);
  const config::Config cfg = scenarios::loadScenarioConfig("free-space", {sphere});
  scenarios::TeleopRig rig(cfg);
  const nlohmann::json info =
      nlohmann::json::parse(sceneInfo(rig, "free-space", 0.04, 0.5, 0.07, true));
  ASSERT_EQ(info["envelope"]["spheres"].size(), 1u);
  EXPECT_NEAR(info["envelope"]["spheres"][0]["r"].get<double>(), r, 1e-12);
  EXPECT_TRUE(info["envelope"]["box"].is_null());

  ConsoleOperator op = test::operatorFor(rig.device());
  const ConsoleInput engage = test::pressed(ConsoleButton::kEngage);
  ConsoleInput down;
  down.v = {0.0, 0.0, -1.0};  // 4 cm/s: 6 cm in 1.5 s, twice the way to the sphere
  ConsoleInput still;
  scenarios::RealtimeLoop loop(net::NodeClock{}, kConsolePeriod_s);
  ConsoleFrame f;
  double least = 1.0, most_resisting = 0.0;
  bool flagged = false;
  for (int k = 0; k < 5000; ++k) {
    const double t = rig.time();
    if (k == 200) op.apply(engage, t);
    if (k == 1500) op.apply(down, t);
    if (k == 3000) op.apply(still, t);
    ASSERT_TRUE(rig.tick(op.intent(t, kConsolePeriod_s)));
    if (k % 10 == 0) {
      fillFrame(rig, op.intendedPose().p, loop, 10.0, 0, f);
      EXPECT_EQ(f.envelope_nearest, 0);
      least = std::min(least, f.envelope_clearance_m);
    }
    flagged |= (rig.lastFeedback().arms[0].status & link::kArmMaInfeasible) != 0;
    // C_M's residual range of motion on the handle: up, against the push (R_WD = I here).
    most_resisting =
        std::max(most_resisting, rig.master().diagnostics().feedback.replica_limit_D.z());
  }
  std::printf("forbidden sphere: least clearance %.2f mm, C_M's push back up to %.1f N\n",
              1e3 * least, most_resisting);
  ASSERT_EQ(rig.master().state(), link::OperatorState::kEnabled);
  EXPECT_LT(op.intendedPose().p.z(), -0.05) << "the hand went 6 cm down";
  EXPECT_LT(least, 0.005) << "the tool came to the sphere";
  EXPECT_GT(least, -0.001) << "and stayed out of it";
  EXPECT_TRUE(flagged) << "the MA's rows bound";
  EXPECT_GT(most_resisting, 1.0) << "the operator felt it [N]";
  const nlohmann::json j = nlohmann::json::parse(frameJson(f));
  EXPECT_EQ(j["envelope_nearest"], 0);
}

TEST(ConsoleRigView, TheLinkDelayChangesOnlineUpToWhatTheRigWasSizedFor) {
  const config::Config c = scenarios::loadScenarioConfig("contact", {});
  scenarios::TeleopRig sized(c, 1.0);
  EXPECT_EQ(sized.setLinkImpairment(0.8, 0.1), "");
  EXPECT_DOUBLE_EQ(sized.linkConfig().delay_s, 0.8);
  EXPECT_DOUBLE_EQ(sized.commandWire().params().delay_s, 0.8);
  EXPECT_DOUBLE_EQ(sized.feedbackWire().params().loss_probability, 0.1);
  const std::string refused = sized.setLinkImpairment(1.5, 0.0);
  EXPECT_NE(refused.find("link.delay_s"), std::string::npos) << refused;
  EXPECT_DOUBLE_EQ(sized.linkConfig().delay_s, 0.8);  // nothing changed
  EXPECT_NE(sized.setLinkImpairment(0.2, 1.5), "");
  for (int k = 0; k < 2000; ++k) ASSERT_TRUE(sized.tick(sim::OperatorIntent{}));
  // As configured (0.05 s + 2 ms of jitter), a rig can shorten its delay, not lengthen it.
  scenarios::TeleopRig plain(c);
  EXPECT_NE(plain.setLinkImpairment(0.2, 0.0), "");
  EXPECT_EQ(plain.setLinkImpairment(0.01, 0.0), "");
}

}  // namespace
}  // namespace fictel::console
