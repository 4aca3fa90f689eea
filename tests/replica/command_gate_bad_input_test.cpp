// The bad-input corpus at the replica's last gate before the arm: NaN, +Inf or −Inf in any double
// of the addressed arm's command (what a buggy or hostile local sender could hand it without the
// codec in between) is never followed. The arm holds the pose it had, and the target and
// feed-forward twist it passes on stay finite, for every field and every value.
#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/link/codec.h>
#include <fictel/link/message_conversions.h>
#include <fictel/replica/command_gate.h>

namespace fictel::replica {
namespace {

link::Command followedCommand() {
  link::Command c;
  c.operator_state = link::OperatorState::kEnabled;
  c.target_arms = 0x01;
  link::setDesiredPose(c.arms[0], math::Pose{Vec3(0.5, 0.0, 0.5), Quat::Identity()});
  return c;
}

// A gate configured, reset at the arm's pose x and following good commands for 1 s.
bool following(CommandGate& gate, const math::Pose& x, GateOutput& out) {
  if (!gate.configure({}, 0, 1e-3).ok()) return false;
  if (!gate.reset(x, {}).ok()) return false;
  link::Command good = followedCommand();
  for (int k = 0; k < 1000; ++k) gate.update(&good, true, x, out);
  return out.state == GateState::kFollowing;
}

// Every double of arm 0's command the gate could pass on.
std::vector<std::pair<std::string, double*>> doublesOf(link::Command& c) {
  std::vector<std::pair<std::string, double*>> out;
  link::ArmCommand& a = c.arms[0];
  for (std::size_t i = 0; i < 3; ++i) out.emplace_back("p_W_ee_d", &a.p_W_ee_d[i]);
  for (std::size_t i = 0; i < 4; ++i) out.emplace_back("q_W_ee_d", &a.q_W_ee_d[i]);
  for (std::size_t i = 0; i < 6; ++i) out.emplace_back("v_W_ee_d", &a.v_W_ee_d[i]);
  return out;
}

TEST(CommandGateBadInput, NoNonFiniteFieldIsEverPassedOnToTheArm) {
  const std::array<double, 3> bad = {std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity()};
  const math::Pose x{Vec3(0.51, 0.01, 0.5), Quat::Identity()};
  const std::size_t fields = [] {
    link::Command probe;
    return doublesOf(probe).size();
  }();
  for (std::size_t f = 0; f < fields; ++f) {
    for (const double v : bad) {
      CommandGate gate;
      GateOutput out;
      ASSERT_TRUE(following(gate, x, out));
      link::Command c = followedCommand();
      const auto [name, at] = doublesOf(c)[f];
      *at = v;
      for (int k = 0; k < 10; ++k) {
        gate.update(&c, true, x, out);
        EXPECT_EQ(out.reason, HoldReason::kBadCommand) << name << " = " << v;
        EXPECT_TRUE(out.x_d.p.allFinite()) << name << " = " << v;
        EXPECT_TRUE(out.x_d.q.coeffs().allFinite()) << name << " = " << v;
        EXPECT_TRUE(out.twist_d.allFinite()) << name << " = " << v;
        EXPECT_LT((out.x_d.p - x.p).norm(), 1e-12) << name << ": holds where the arm was";
      }
    }
  }
}

TEST(CommandGateBadInput, AFiniteButInvalidPoseIsHeldToTheCodecsRules) {
  // Finite values the codec's validate() refuses: a zero, a scaled or a slightly off quaternion,
  // a position beyond the bound. The gate holds where the arm was, as for NaN.
  const math::Pose x{Vec3(0.51, 0.01, 0.5), Quat::Identity()};
  const std::vector<std::pair<std::string, std::function<void(link::ArmCommand&)>>> cases = {
      {"zero quaternion",
       [](link::ArmCommand& a) {
         a.q_W_ee_d = {0.0, 0.0, 0.0, 0.0};
       }},
      {"scaled quaternion",
       [](link::ArmCommand& a) {
         a.q_W_ee_d = {2.0, 0.0, 0.0, 0.0};
       }},
      {"off by 1e-5",
       [](link::ArmCommand& a) {
         a.q_W_ee_d = {1.0 + 1e-5, 0.0, 0.0, 0.0};
       }},
      {"far position", [](link::ArmCommand& a) { a.p_W_ee_d[1] = -2.0 * link::kMaxAbsPosition_m; }},
  };
  for (const auto& [name, spoil] : cases) {
    CommandGate gate;
    GateOutput out;
    ASSERT_TRUE(following(gate, x, out));
    link::Command c = followedCommand();
    spoil(c.arms[0]);
    gate.update(&c, true, x, out);
    EXPECT_EQ(out.reason, HoldReason::kBadCommand) << name;
    EXPECT_LT((out.x_d.p - x.p).norm(), 1e-12) << name << ": holds where the arm was";
    EXPECT_NEAR(out.x_d.q.norm(), 1.0, 1e-12) << name;
  }
  // A quaternion within the codec's tolerance is followed.
  CommandGate gate;
  ASSERT_TRUE(gate.configure({}, 0, 1e-3).ok());
  ASSERT_TRUE(gate.reset(x, {}).ok());
  GateOutput out;
  link::Command c = followedCommand();
  c.arms[0].q_W_ee_d = {1.0 + 1e-7, 0.0, 0.0, 0.0};
  for (int k = 0; k < 1000; ++k) gate.update(&c, true, x, out);
  EXPECT_EQ(out.reason, HoldReason::kNone);
}

// reset() seeds the hold from the arm's measured pose: a NaN or a non-unit quaternion there is
// refused and the gate keeps holding where it was (it used to take any pose as the hold).
TEST(CommandGate, ResetRefusesABadMeasuredPoseAndKeepsTheHold) {
  CommandGate gate;
  ASSERT_TRUE(gate.configure({}, 0, 1e-3).ok());
  const math::Pose x{Vec3(0.5, 0.0, 0.5), Quat::Identity()};
  ASSERT_TRUE(gate.reset(x, {}).ok());
  math::Pose nan_pose = x;
  nan_pose.p.z() = std::numeric_limits<double>::quiet_NaN();
  math::Pose long_q = x;
  long_q.q = Quat(1.0 + 1e-3, 0.0, 0.0, 0.0);
  for (const math::Pose& bad : {nan_pose, long_q}) {
    const Status s = gate.reset(bad, {});
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find("command_gate.reset"), std::string::npos) << s.message();
  }
  GateOutput out;
  gate.update(nullptr, false, x, out);
  EXPECT_EQ(out.state, GateState::kHolding);
  EXPECT_EQ(out.x_d.p, x.p);
}

}  // namespace
}  // namespace fictel::replica
