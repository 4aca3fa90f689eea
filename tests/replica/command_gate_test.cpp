// The replica watchdog: holds on stale / disengaged / bad commands, resumes without a jump.
#include <limits>

#include <gtest/gtest.h>

#include <fictel/link/message_conversions.h>
#include <fictel/replica/command_gate.h>

namespace fictel::replica {
namespace {

link::Command commandAt(const Vec3& p) {
  link::Command c;
  c.operator_state = link::OperatorState::kEnabled;
  c.target_arms = 0x01;
  link::setDesiredPose(c.arms[0], math::Pose{p, Quat::Identity()});
  c.arms[0].interaction.postural_pd = true;
  return c;
}

struct Gate {
  CommandGate gate;
  Gate() {
    EXPECT_TRUE(gate.configure({}, 0, 1e-3).ok());
    EXPECT_TRUE(gate.reset(math::Pose{Vec3(0.5, 0, 0.5), Quat::Identity()}, {}).ok());
  }
};

TEST(CommandGate, HoldsUntilTheFirstFreshEngagedCommand) {
  Gate g;
  GateOutput out;
  const math::Pose x{Vec3(0.5, 0, 0.5), Quat::Identity()};
  g.gate.update(nullptr, false, x, out);
  EXPECT_EQ(out.state, GateState::kHolding);
  EXPECT_EQ(out.reason, HoldReason::kNoCommand);
  link::Command c = commandAt(Vec3(0.6, 0, 0.5));
  c.operator_state = link::OperatorState::kAligning;
  g.gate.update(&c, true, x, out);
  EXPECT_EQ(out.reason, HoldReason::kNotEngaged);
  EXPECT_NEAR((out.x_d.p - x.p).norm(), 0.0, 1e-15);
  EXPECT_TRUE(out.switches.postural) << "switches follow fresh commands even when holding";
}

TEST(CommandGate, StaleStreamHoldsTheMeasuredPoseAndResumesWithoutAJump) {
  Gate g;
  GateOutput out;
  math::Pose x{Vec3(0.5, 0, 0.5), Quat::Identity()};
  link::Command c = commandAt(Vec3(0.5, 0, 0.5));
  for (int k = 0; k < 1000; ++k) g.gate.update(&c, true, x, out);  // ramped in, following
  ASSERT_EQ(out.state, GateState::kFollowing);
  ASSERT_DOUBLE_EQ(out.blend, 1.0);

  x.p = Vec3(0.52, 0.01, 0.5);  // where the arm is when the stream goes silent
  g.gate.update(&c, false, x, out);
  EXPECT_EQ(out.reason, HoldReason::kStale);
  EXPECT_NEAR((out.x_d.p - x.p).norm(), 0.0, 1e-15);
  EXPECT_EQ(g.gate.holdCount(), 1u);

  // Commands return far away: the target moves continuously from the held pose.
  c = commandAt(Vec3(0.7, 0.1, 0.4));
  Vec3 last = out.x_d.p;
  double max_step = 0.0;
  for (int k = 0; k < 600; ++k) {
    g.gate.update(&c, true, x, out);
    max_step = std::max(max_step, (out.x_d.p - last).norm());
    last = out.x_d.p;
  }
  // Minimum-jerk blend over 0.5 s: peak speed 1.875·d/T ≈ 0.85 m/s → < 1 mm per tick.
  EXPECT_LT(max_step, 1e-3);
  EXPECT_NEAR((out.x_d.p - Vec3(0.7, 0.1, 0.4)).norm(), 0.0, 1e-12);
}

TEST(CommandGate, NonFiniteOrUnaddressedCommandsAreNotFollowed) {
  Gate g;
  GateOutput out;
  const math::Pose x{Vec3(0.5, 0, 0.5), Quat::Identity()};
  link::Command c = commandAt(Vec3(0.6, 0, 0.5));
  c.arms[0].p_W_ee_d[1] = std::numeric_limits<double>::quiet_NaN();
  g.gate.update(&c, true, x, out);
  EXPECT_EQ(out.reason, HoldReason::kBadCommand);
  EXPECT_TRUE(out.x_d.p.allFinite());
  c = commandAt(Vec3(0.6, 0, 0.5));
  c.target_arms = 0x02;
  g.gate.update(&c, true, x, out);
  EXPECT_EQ(out.reason, HoldReason::kNotAddressed);
}

TEST(CommandGate, RejectsBadParameters) {
  CommandGate gate;
  CommandGateParams p;
  p.resume_ramp_s = -1.0;
  EXPECT_FALSE(gate.configure(p, 0, 1e-3).ok());
  const Status s = gate.configure({}, 5, 1e-3);
  EXPECT_NE(s.message().find("command_gate.arm_index (5)"), std::string::npos) << s.message();
}

TEST(CommandGate, AStopLatchesAndOnlyADisabledCommandAfterItClearsIt) {
  Gate g;
  GateOutput out;
  const math::Pose x{Vec3(0.5, 0, 0.5), Quat::Identity()};
  link::Command c = commandAt(Vec3(0.5, 0, 0.5));
  for (int k = 0; k < 500; ++k) g.gate.update(&c, true, x, out);
  ASSERT_EQ(out.state, GateState::kFollowing);
  link::Command stop = c;
  stop.operator_state = link::OperatorState::kStopped;
  g.gate.update(&stop, true, x, out);
  EXPECT_EQ(out.reason, HoldReason::kStopped);
  EXPECT_TRUE(g.gate.stopLatched());
  EXPECT_EQ(g.gate.stopCount(), 1u);
  // Enabled commands (a master that never heard of the stop, a replayed one) are held; so are
  // stale Disabled ones.
  link::Command far = commandAt(Vec3(0.8, 0.2, 0.3));
  for (int k = 0; k < 100; ++k) g.gate.update(&far, true, x, out);
  EXPECT_EQ(out.reason, HoldReason::kStopped);
  EXPECT_NEAR((out.x_d.p - x.p).norm(), 0.0, 1e-15);
  link::Command disabled = c;
  disabled.operator_state = link::OperatorState::kDisabled;
  g.gate.update(&disabled, false, x, out);
  EXPECT_EQ(out.reason, HoldReason::kStopped) << "a stale Disabled command does not clear it";
  g.gate.update(&disabled, true, x, out);
  EXPECT_FALSE(g.gate.stopLatched());
  EXPECT_EQ(out.reason, HoldReason::kNotEngaged);
  // Engaging again ramps in from the held pose.
  g.gate.update(&far, true, x, out);
  EXPECT_EQ(out.state, GateState::kFollowing);
  EXPECT_LT((out.x_d.p - x.p).norm(), 0.01);
  EXPECT_EQ(g.gate.stopCount(), 1u);
}

TEST(CommandGate, TheReplicasOwnStopNeedsTheMasterToSayStoppedBeforeItClears) {
  Gate g;
  GateOutput out;
  const math::Pose x{Vec3(0.5, 0, 0.5), Quat::Identity()};
  link::Command disabled = commandAt(Vec3(0.5, 0, 0.5));
  disabled.operator_state = link::OperatorState::kDisabled;
  g.gate.latchStop();  // a fault here, while the operator is not engaged
  g.gate.update(&disabled, true, x, out);
  EXPECT_EQ(out.reason, HoldReason::kStopped) << "not acknowledged: Disabled does not clear it";
  link::Command stopped = disabled;
  stopped.operator_state = link::OperatorState::kStopped;
  g.gate.update(&stopped, true, x, out);
  g.gate.update(&disabled, true, x, out);
  EXPECT_FALSE(g.gate.stopLatched());
  // reset() forgets a latched stop.
  g.gate.latchStop();
  g.gate.update(&disabled, true, x, out);
  ASSERT_TRUE(g.gate.stopLatched());
  ASSERT_TRUE(g.gate.reset(x, {}).ok());
  EXPECT_FALSE(g.gate.stopLatched());
}

}  // namespace
}  // namespace fictel::replica
