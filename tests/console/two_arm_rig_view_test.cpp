// The console on the two-arm rig (one device, two Pandas): the frame shows both arms without
// allocating, the page's arm selection moves the selected arm only, coordination takes both arms
// and refuses a single one, the stop latches both, and the link changes online.
#include <alloc_counter.h>
#include <cmath>
#include <cstdio>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fictel/console/console_operator.h>
#include <fictel/console/replica_view.h>
#include <fictel/console/rig_view.h>
#include <fictel/console/scene_json.h>
#include <fictel/console/two_arm_rig_view.h>
#include <fictel/link/messages.h>
#include <fictel/scenarios/scenario.h>

#include "console_test_inputs.h"

namespace fictel::console {
namespace {

using scenarios::TwoArmReplicaInputs;
using scenarios::TwoArmTeleopRig;

config::Config bimanual() {
  return scenarios::loadScenarioConfig("bimanual-teleop", {});
}

ConsoleInput toggle(ConsoleSwitch which, bool on) {
  ConsoleInput in;
  in.kind = InputKind::kSwitch;
  in.which = which;
  in.on = on;
  return in;
}

// The console's operator on a rig, as `fictel console bimanual-teleop` runs it.
struct Session {
  explicit Session(double sized_for_delay_s = 0.0)
      : rig(bimanual(), sized_for_delay_s), op(test::operatorFor(rig.device())) {
    in.object = scenarios::readCarriedObject(bimanual(), rig.replica());
  }
  void run(double seconds) {
    const int n = static_cast<int>(seconds / kConsolePeriod_s + 0.5);
    for (int k = 0; k < n; ++k) {
      ASSERT_TRUE(rig.tick(op.intent(rig.time(), kConsolePeriod_s), in));
    }
  }
  void apply(const ConsoleInput& i) { op.apply(i, rig.time()); }
  // The engage gesture, then until both gates follow.
  void engage() {
    apply(test::pressed(ConsoleButton::kEngage));
    run(1.0);
    ASSERT_EQ(rig.master().state(), link::OperatorState::kEnabled);
    ASSERT_EQ(rig.gate(0).state, replica::GateState::kFollowing);
    ASSERT_EQ(rig.gate(1).state, replica::GateState::kFollowing);
  }
  TwoArmTeleopRig rig;
  ConsoleOperator op;
  TwoArmReplicaInputs in;
};

TEST(TwoArmConsole, TheFrameShowsBothArmsAndAllocatesNothing) {
  Session s;
  s.run(0.01);
  scenarios::RealtimeLoop loop(net::NodeClock{}, kConsolePeriod_s);
  ConsoleFrame f;
  {
    fictel::testing::AllocationGuard guard;
    fillFrame(s.rig, Vec3::Zero(), loop, 10.0, 0, f);
    EXPECT_EQ(guard.count(), 0u);
  }
  EXPECT_EQ(f.arm_count, 2);
  EXPECT_EQ(f.body_count, s.rig.replica().plant().model().nbody);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(f.tcp_p[i], s.rig.replica().tcp(0).p[i], 1e-12);
    EXPECT_NEAR(f.arm1.tcp_p[i], s.rig.replica().tcp(1).p[i], 1e-12);
  }
  // The hands face each other across the box: 2 × grasp.half_width apart along y.
  EXPECT_NEAR(f.tcp_p[1] - f.arm1.tcp_p[1], 0.10, 0.005);
  for (const auto* margins : {&f.joint_margin, &f.arm1.joint_margin}) {
    for (float m : *margins) {
      EXPECT_GT(m, 0.0f);
      EXPECT_LE(m, 1.0f);
    }
  }
  EXPECT_EQ(f.two_arm.selected_arms, link::kAllArms);  // one device, both arms, at the start
  EXPECT_FALSE(f.two_arm.coordinated);

  const nlohmann::json j = nlohmann::json::parse(frameJson(f));
  EXPECT_EQ(j["arm_count"], 2);
  EXPECT_EQ(j["arm1"]["joint_margin"].size(), 7u);
  EXPECT_EQ(j["two_arm"]["selected_arms"], 3);
  EXPECT_EQ(j["master_switches"]["coordination"], false);

  const nlohmann::json info =
      nlohmann::json::parse(sceneInfo(s.rig, "bimanual-teleop", 0.04, 0.5, 0.07, true));
  ASSERT_EQ(info["arms"].size(), 2u);
  std::set<int> all;
  for (const auto& arm : info["arms"]) {
    const auto bodies = arm["joint_bodies"].get<std::vector<int>>();
    ASSERT_EQ(bodies.size(), 7u);
    all.insert(bodies.begin(), bodies.end());
  }
  EXPECT_EQ(all.size(), 14u) << "each arm's joints move bodies of their own";
  const auto names = info["switches"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(names.begin(), names.end(), "coordination"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "relative_cartesian"), names.end());
}

// The page's arm selection: the handle moves the selected arm, the other keeps its target. Each
// hand moves away from the box between them (the right arm −y, the left +y).
TEST(TwoArmConsole, TheHandleMovesOnlyTheSelectedArm) {
  Session s;
  s.engage();
  for (const std::uint8_t arm : {std::uint8_t{2}, std::uint8_t{1}}) {
    const int moved = arm == 2 ? 1 : 0, kept = 1 - moved;
    ASSERT_TRUE(applyArmSelection(s.rig, arm));
    s.run(0.3);
    const Vec3 p0[2] = {s.rig.replica().tcp(0).p, s.rig.replica().tcp(1).p};
    const double hand0 = s.op.intendedPose().p.y();
    ConsoleInput drive;
    drive.v = {0.0, moved == 1 ? -1.0 : 1.0, 0.0};  // 4 cm/s
    s.apply(drive);
    s.run(1.0);
    s.apply(ConsoleInput{});
    s.run(1.5);  // the link's round trip and the arm's settling
    const double asked =
        s.rig.master().params().mapping.translation_scale * (s.op.intendedPose().p.y() - hand0);
    const Vec3 d_moved = s.rig.replica().tcp(moved).p - p0[moved];
    const Vec3 d_kept = s.rig.replica().tcp(kept).p - p0[kept];
    std::printf("arm %d selected: it moved %.1f mm in y (asked %.1f), the other %.2f mm\n", moved,
                1e3 * d_moved.y(), 1e3 * asked, 1e3 * d_kept.norm());
    EXPECT_NEAR(std::abs(asked), 0.04, 0.012);
    EXPECT_NEAR(d_moved.y(), asked, 0.005) << "arm " << moved;
    EXPECT_LT(std::abs(d_moved.x()) + std::abs(d_moved.z()), 0.005) << "arm " << moved;
    EXPECT_LT(d_kept.norm(), 0.003) << "arm " << kept << " kept its target";
    EXPECT_EQ(s.rig.master().selectedArms(), arm);
  }
}

TEST(TwoArmConsole, CoordinationTakesBothArmsAndRefusesASingleOne) {
  Session s;
  s.engage();
  ASSERT_TRUE(applyArmSelection(s.rig, 2));
  s.run(0.1);
  ASSERT_TRUE(applySwitch(s.rig, toggle(ConsoleSwitch::kCoordination, true), 10.0));
  ASSERT_TRUE(applySwitch(s.rig, toggle(ConsoleSwitch::kRelativeCartesian, true), 10.0));
  s.run(0.5);
  EXPECT_EQ(s.rig.master().selectedArms(), link::kAllArms);
  EXPECT_TRUE(s.rig.replica().output().coordinated);
  EXPECT_TRUE(s.rig.replicaCommand().relative_cartesian);
  EXPECT_FALSE(applyArmSelection(s.rig, 1)) << "the handle moves the object: both arms";
  EXPECT_EQ(s.rig.master().selectedArms(), link::kAllArms);
  // Coordinated, the hands' targets are where the object's target puts them; the handle lifts the
  // box 2 cm and the hands follow them.
  ConsoleInput up;
  up.v = {0.0, 0.0, 1.0};
  s.apply(up);
  s.run(0.5);
  s.apply(ConsoleInput{});
  s.run(1.5);
  scenarios::RealtimeLoop loop(net::NodeClock{}, kConsolePeriod_s);
  ConsoleFrame f;
  fillFrame(s.rig, Vec3::Zero(), loop, 10.0, 0, f);
  EXPECT_TRUE(f.two_arm.coordinated);
  EXPECT_LT(f.tracking_error_m, 0.005);
  EXPECT_LT(f.arm1.tracking_error_m, 0.005);

  ASSERT_TRUE(applySwitch(s.rig, toggle(ConsoleSwitch::kCoordination, false), 10.0));
  s.run(0.5);
  EXPECT_FALSE(s.rig.replica().output().coordinated);
  EXPECT_TRUE(applyArmSelection(s.rig, 1));
}

TEST(TwoArmConsole, TheIcSwitchesReachBothArms) {
  Session s;
  s.engage();
  ASSERT_TRUE(applySwitch(s.rig, toggle(ConsoleSwitch::kPosturalPd, false), 10.0));
  s.run(0.3);
  EXPECT_FALSE(s.rig.gate(0).switches.postural);
  EXPECT_FALSE(s.rig.gate(1).switches.postural);
  scenarios::RealtimeLoop loop(net::NodeClock{}, kConsolePeriod_s);
  ConsoleFrame f;
  fillFrame(s.rig, Vec3::Zero(), loop, 10.0, 0, f);
  EXPECT_FALSE(f.postural_pd);
  ASSERT_TRUE(applySwitch(s.rig, toggle(ConsoleSwitch::kPosturalPd, true), 10.0));
  s.run(0.3);
  EXPECT_TRUE(s.rig.gate(0).switches.postural);
  EXPECT_TRUE(s.rig.gate(1).switches.postural);
}

TEST(TwoArmConsole, TheStopLatchesBothArmsAndItsResetClearsIt) {
  Session s;
  s.engage();
  s.rig.requestStop();
  s.run(0.3);
  for (int h = 0; h < 2; ++h) {
    EXPECT_EQ(s.rig.gate(h).reason, replica::HoldReason::kStopped) << "arm " << h;
  }
  EXPECT_NE(s.rig.lastFeedback().status & link::kReplicaStopLatched, 0u);
  s.rig.requestStopReset();
  s.run(0.3);
  EXPECT_EQ(s.rig.master().state(), link::OperatorState::kDisabled);
  for (int h = 0; h < 2; ++h) {
    EXPECT_NE(s.rig.gate(h).reason, replica::HoldReason::kStopped) << "arm " << h;
  }
}

TEST(TwoArmConsole, TheLinkDelayChangesOnlineUpToWhatTheRigWasSizedFor) {
  Session s(1.0);
  EXPECT_EQ(s.rig.setLinkImpairment(0.8, 0.1), "");
  EXPECT_DOUBLE_EQ(s.rig.linkConfig().delay_s, 0.8);
  EXPECT_DOUBLE_EQ(s.rig.commandWire().params().delay_s, 0.8);
  EXPECT_DOUBLE_EQ(s.rig.feedbackWire().params().loss_probability, 0.1);
  EXPECT_NE(s.rig.setLinkImpairment(1.5, 0.0), "");
  EXPECT_DOUBLE_EQ(s.rig.linkConfig().delay_s, 0.8) << "refused: nothing changed";
  EXPECT_NE(s.rig.setLinkImpairment(0.1, 1.5), "");
}

// A run without an operator (reach, bimanual-lift) watched: the replica alone in the frame.
TEST(WatchedRunView, TheFrameShowsTheReplicaAloneAndAllocatesNothing) {
  scenarios::ReplicaRig one(scenarios::loadScenarioConfig("reach", {}));
  const replica::ArmCommand hold = one.holdCommand();
  ASSERT_TRUE(one.step(hold));
  scenarios::TwoArmRig two(scenarios::loadScenarioConfig("bimanual-lift", {}));
  const replica::BimanualCommand hold2 = two.holdCommand();
  ASSERT_TRUE(two.step(hold2));
  scenarios::RealtimeLoop loop(net::NodeClock{}, kConsolePeriod_s);
  ConsoleFrame f1, f2;
  {
    fictel::testing::AllocationGuard guard;
    fillFrame(one, hold, loop, f1);
    fillFrame(two, hold2, loop, f2);
    EXPECT_EQ(guard.count(), 0u);
  }
  EXPECT_EQ(f1.arm_count, 1);
  EXPECT_EQ(f2.arm_count, 2);
  EXPECT_LT(f1.tracking_error_m, 0.002);  // holding where it started
  EXPECT_LT(f2.arm1.tracking_error_m, 0.002);
  EXPECT_NEAR(f2.arm1.tcp_p[1], two.tcp(1).p.y(), 1e-12);
  // Coordinated (as bimanual-lift runs it), each hand's target is where the object's target puts
  // it, not the arm's own command, which stays where it started: the box lifted 2 cm.
  replica::BimanualCommand lift = hold2;
  lift.coordination = lift.relative_cartesian = true;
  lift.object = {0.2, 0.5 * (two.tcp(0).p + two.tcp(1).p)};
  lift.object_d = {lift.object.com, Quat::Identity()};         // the object's frame, where it is
  for (int k = 0; k < 1200; ++k) ASSERT_TRUE(two.step(lift));  // the squeeze fades in
  lift.object_d.p.z() += 0.02;
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(two.step(lift));
  fillFrame(two, lift, loop, f2);
  ASSERT_TRUE(f2.two_arm.coordinated);
  EXPECT_GT(f2.arm1.tcp_p[2] - hold2.arm[1].x_d.p.z(), 0.015) << "the right hand rose";
  EXPECT_LT(f2.tracking_error_m, 0.005);
  EXPECT_LT(f2.arm1.tracking_error_m, 0.005);
  EXPECT_NEAR(f2.two_arm.object_target_p[2], lift.object_d.p.z(), 1e-12);

  for (const std::string& info : {sceneInfo(one, "reach"), sceneInfo(two, "bimanual-lift")}) {
    const nlohmann::json j = nlohmann::json::parse(info);
    EXPECT_EQ(j["operator"], false);
    EXPECT_TRUE(j["switches"].empty()) << "no operator: nothing to switch";
  }
}

}  // namespace
}  // namespace fictel::console
