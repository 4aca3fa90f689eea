// The emergency stop and the deadman in closed loop (TeleopRig, contact-hold and free-space under
// the link's delay): a stop from the operator's console during a held press, the replica's own
// stop on a plant fault, and the deadman let go and held again.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/master/haptic_device.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/teleop_operator.h>
#include <fictel/scenarios/teleop_rig.h>

namespace fictel::scenarios {
namespace {

using link::OperatorState;
using replica::HoldReason;

constexpr double kDt = 1e-3;

struct Sample {
  double t;
  OperatorState master;
  HoldReason reason;
  bool following;
  double contact_n;
  double speed;
  Vec3 x_r;
};

// Runs `seconds` of the scenario; `before(t, rig, intent)` may act on the rig and edit the
// operator's intent each tick.
template <class Before>
std::vector<Sample> runRig(TeleopRig& rig, TeleopOperator& op, double seconds, Before before) {
  std::vector<Sample> out;
  Vec3 prev = rig.replicaPose().p;
  const auto n = static_cast<int>(std::lround(seconds / kDt));
  for (int k = 0; k < n; ++k) {
    const double t = rig.time();
    sim::OperatorIntent in = op.intent(t, rig);
    before(t, rig, in);
    rig.tick(in);
    const Vec3 p = rig.replicaPose().p;
    out.push_back({t, rig.master().state(), rig.gate().reason,
                   rig.gate().state == replica::GateState::kFollowing,
                   rig.replica().plant().contactForce().norm(), (p - prev).norm() / kDt,
                   rig.gate().x_d.p});
    prev = p;
  }
  return out;
}

TEST(EStop, AStopDuringAHeldPressHoldsTheArmUntilTheOperatorResetsAndEngagesAgain) {
  const config::Config c = loadScenarioConfig("contact-hold", {"link.delay_s=0.25"});
  TeleopRig rig(c);
  TeleopOperator op(c, kDt);
  constexpr double kStop = 8.0, kTryEngage = 9.5, kReset = 11.0, kEngage = 12.0;
  const auto s = runRig(rig, op, 14.0, [&](double t, TeleopRig& r, sim::OperatorIntent& in) {
    if (std::abs(t - kStop) < 0.5 * kDt) r.requestStop();  // the console's stop button
    if (std::abs(t - kReset) < 0.5 * kDt) r.requestStopReset();
    // Engage gestures: one while stopped (ignored), one after the reset.
    for (double g : {kTryEngage, kEngage}) {
      if (t >= g - 0.2 && t < g + 0.3) in.grasp = 1.0;
      if (t >= g && t < g + 0.05) in.buttons |= master::kButtonEngage;
    }
  });
  double peak_before = 0.0, peak_after = 0.0, max_speed_held = 0.0, max_step = 0.0, t_step = 0.0;
  bool engaged_while_stopped = false, resumed = false;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const Sample& x = s[i];
    if (x.t > 6.0 && x.t < kStop) peak_before = std::max(peak_before, x.contact_n);
    if (x.t > kStop && x.t < kReset) peak_after = std::max(peak_after, x.contact_n);
    if (x.t > kStop + 0.001 && x.t < kReset) {
      EXPECT_EQ(x.master, OperatorState::kStopped) << x.t;
    }
    // The replica holds a delay after the stop, and stays held through the ignored gesture.
    if (x.t > kStop + 0.26 && x.t < kReset + 0.25) {
      EXPECT_EQ(x.reason, HoldReason::kStopped) << x.t;
      engaged_while_stopped = engaged_while_stopped || x.following;
    }
    if (x.t > kStop + 0.5 && x.t < kReset) max_speed_held = std::max(max_speed_held, x.speed);
    if (x.t > kReset + 0.27 && x.t < kEngage) {
      EXPECT_EQ(x.reason, HoldReason::kNotEngaged) << "reset: Disabled, not following " << x.t;
    }
    if (x.t > kEngage + 0.8) resumed = resumed || x.following;
    if (x.t > kStop && x.following && s[i - 1].following &&
        (x.x_r - s[i - 1].x_r).norm() > max_step) {
      max_step = (x.x_r - s[i - 1].x_r).norm();
      t_step = x.t;
    }
  }
  EXPECT_FALSE(engaged_while_stopped);
  EXPECT_TRUE(resumed) << "a gesture after the reset engages again";
  EXPECT_EQ(rig.master().state(), OperatorState::kEnabled);
  EXPECT_EQ(rig.replicaNode().stops(), 1u);
  EXPECT_GT(peak_before, 5.0) << "it was pressing on the table";
  EXPECT_LE(peak_after, 1.1 * peak_before) << "the hold does not hit harder";
  EXPECT_LT(max_speed_held, 0.005) << "m/s: at rest while stopped";
  EXPECT_LT(max_step, 0.001) << "m per tick: no jump once it follows again (at " << t_step << " s)";
}

TEST(EStop, APlantFaultIsTheReplicasOwnStopTheMasterLatchesItAndTheResetTakesTheOperator) {
  // A collision reflex well under the press's force: the plant faults on the table.
  const config::Config c =
      loadScenarioConfig("contact-hold", {"link.delay_s=0.05", "plant.collision.force_limit_n=4"});
  TeleopRig rig(c);
  TeleopOperator op(c, kDt);
  const auto s = runRig(rig, op, 8.0, [](double, TeleopRig&, sim::OperatorIntent&) {});
  ASSERT_TRUE(rig.replica().plant().faulted());
  const double t_fault = rig.replica().plant().fault().time;
  EXPECT_TRUE(rig.replicaNode().stopLatched());
  EXPECT_TRUE(rig.lastFeedback().status & link::kReplicaStopLatched);
  EXPECT_EQ(rig.master().state(), OperatorState::kStopped) << "the operator sees the stop";
  for (const Sample& x : s) {
    if (x.t > t_fault + 0.2) {
      EXPECT_EQ(x.reason, HoldReason::kStopped) << x.t;
      EXPECT_EQ(x.master, OperatorState::kStopped) << x.t;
    }
  }
  // The operator resets; the plant's fault stays (a real Panda needs its recovery): the replica
  // latches its stop again, so the operator's reset does not make it follow.
  rig.requestStopReset();
  const auto after = runRig(rig, op, 1.0, [](double, TeleopRig&, sim::OperatorIntent&) {});
  for (const Sample& x : after) EXPECT_FALSE(x.following) << x.t;
  EXPECT_TRUE(rig.replicaNode().stopLatched());
}

TEST(Deadman, LettingItGoHoldsTheReplicaAndHoldingItAgainResumesWithoutAJump) {
  const config::Config c = loadScenarioConfig(
      "free-space", {"link.delay_s=0.1", "master.operator.require_deadman=true"});
  TeleopRig rig(c);
  TeleopOperator op(c, kDt);
  constexpr double kRelease = 4.0, kHoldAgain = 5.5;
  const auto s = runRig(rig, op, 9.0, [&](double t, TeleopRig&, sim::OperatorIntent& in) {
    if (t < kRelease || t >= kHoldAgain) in.buttons |= master::kButtonDeadman;
  });
  double max_step = 0.0, max_speed_released = 0.0;
  bool followed_before = false, followed_after = false;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const Sample& x = s[i];
    if (x.t > 1.0 && x.t < kRelease) followed_before = followed_before || x.following;
    if (x.t > kRelease + 0.002 && x.t < kHoldAgain) {
      EXPECT_EQ(x.master, OperatorState::kClutched) << x.t;
    }
    if (x.t > kRelease + 0.11 && x.t < kHoldAgain + 0.1) {
      EXPECT_FALSE(x.following) << x.t;
      if (x.t > kRelease + 0.6) max_speed_released = std::max(max_speed_released, x.speed);
    }
    if (x.t > kHoldAgain + 0.5) followed_after = followed_after || x.following;
    if (x.following && s[i - 1].following) {
      max_step = std::max(max_step, (x.x_r - s[i - 1].x_r).norm());
    }
  }
  EXPECT_TRUE(followed_before);
  EXPECT_TRUE(followed_after);
  EXPECT_LT(max_speed_released, 0.005);
  EXPECT_LT(max_step, 0.001);
}

}  // namespace
}  // namespace fictel::scenarios
