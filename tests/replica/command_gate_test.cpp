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

}  // namespace
}  // namespace fictel::replica
