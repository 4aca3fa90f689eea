// The reactive operator: what it feels reaches its hand reaction_time_s later, its corrections
// are band-limited, it settles on the felt force it aims at against springs of any stiffness a
// rendered contact has, and it co-contracts only while the handle moves on its own.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include <fictel/sim/operator_hand.h>
#include <fictel/sim/reactive_operator.h>

#include "alloc_counter.h"

namespace fictel::sim {
namespace {

constexpr double kDt = 1e-3;

ReactiveOperator configured(const ReactiveOperatorParams& p = {}) {
  ReactiveOperator op;
  EXPECT_EQ(op.configure(p, kDt).message(), "");
  return op;
}

master::HapticDeviceState still() {
  return {};
}

ForceGoal pressDown(double felt_n) {
  return {.active = true, .direction_D = -Vec3::UnitZ(), .felt_force_N = felt_n};
}

// The handle pushes back up with `f` N (what a rendered contact feels like when pressing down).
Vec3 feltUp(double f) {
  return Vec3(0.0, 0.0, f);
}

TEST(ReactiveOperator, ActsOnWhatItFeltOneReactionTimeAgo) {
  ReactiveOperator op = configured();
  const ForceGoal goal = pressDown(5.0);
  // Feeling the 5 N it aims at (after the first reaction time, when it had felt nothing yet):
  // the lean settles.
  for (int k = 0; k < 3000; ++k) op.update({}, goal, feltUp(5.0), still());
  const Vec3 held = op.lean();
  // The felt force vanishes at t0: nothing changes for reaction_time_s, then the hand leans in.
  int first_move = -1;
  for (int k = 0; k < 600; ++k) {
    op.update({}, goal, feltUp(0.0), still());
    if (first_move < 0 && (op.lean() - held).norm() > 1e-9) first_move = k;
  }
  const int expected =
      static_cast<int>(std::lround(ReactiveOperatorParams{}.reaction_time_s / kDt));
  EXPECT_NEAR(first_move, expected, 1);
  EXPECT_LT(op.lean().z(), held.z());  // further down, along the goal's direction
}

TEST(ReactiveOperator, CorrectsSlowFeltChangesAndIgnoresFastOnes) {
  // The lean's rate answers a felt force oscillating about the goal like a first-order low-pass
  // at bandwidth_hz: full at 0.1 Hz, ≥ 5× smaller at 10 Hz.
  const auto rateAmplitude = [](double hz) {
    ReactiveOperator op = configured();
    const ForceGoal goal = pressDown(5.0);
    double lo = 1e9, hi = -1e9, last = 0.0;
    const int settle = 3000, ticks = settle + static_cast<int>(std::ceil(2.0 / hz / kDt));
    for (int k = 0; k < ticks; ++k) {
      const double f = 5.0 + std::sin(2.0 * std::numbers::pi * hz * k * kDt);
      op.update({}, goal, feltUp(f), still());
      const double rate = (op.lean().z() - last) / kDt;
      last = op.lean().z();
      if (k >= settle) {
        lo = std::min(lo, rate);
        hi = std::max(hi, rate);
      }
    }
    return 0.5 * (hi - lo);
  };
  const double gain = ReactiveOperatorParams{}.force_gain;  // 1 N of error → gain m/s
  EXPECT_NEAR(rateAmplitude(0.1), gain, 0.02 * gain);
  EXPECT_LT(rateAmplitude(10.0), gain / 5.0);
}

TEST(ReactiveOperator, SettlesOnTheFeltForceItAimsAtWithoutRinging) {
  // The hand (300 N/m relaxed) leans on a handle held by a rendered spring k; in series the push
  // is k_s·(lean) with k_s = K·k/(K + k). From a soft to a stiff rendering it ends within 2 % of
  // the goal and overshoots it by less than 20 %.
  for (const double k : {50.0, 250.0, 1000.0}) {
    ReactiveOperator op = configured();
    OperatorHand hand;
    const double K = hand.params().stiffness_linear;
    const ForceGoal goal = pressDown(4.0);
    double peak = 0.0, push = 0.0;
    for (int i = 0; i < 15000; ++i) {
      const double k_series = K * k / (K + k);
      const double lean_depth = -op.lean().z();
      push = k_series * lean_depth;
      op.update({}, goal, feltUp(push), still());
      peak = std::max(peak, push);
    }
    EXPECT_NEAR(push, 4.0, 0.08) << "k " << k;
    EXPECT_LT(peak, 4.8) << "k " << k;
  }
}

TEST(ReactiveOperator, LeansNoFurtherThanItsReach) {
  ReactiveOperatorParams p;
  p.max_offset_m = 0.03;
  ReactiveOperator op = configured(p);
  for (int k = 0; k < 20000; ++k) op.update({}, pressDown(10.0), feltUp(0.0), still());
  EXPECT_NEAR(op.lean().norm(), 0.03, 1e-12);  // nothing pushes back: it stops at its reach
}

TEST(ReactiveOperator, EasesOffWhenTheGoalEnds) {
  ReactiveOperator op = configured();
  for (int k = 0; k < 3000; ++k) op.update({}, pressDown(5.0), feltUp(0.0), still());
  const double leaned = op.lean().norm();
  ASSERT_GT(leaned, 0.01);
  const double release = ReactiveOperatorParams{}.release_s;
  for (int k = 0; k < static_cast<int>(release / kDt); ++k) {
    op.update({}, ForceGoal{}, feltUp(0.0), still());
  }
  EXPECT_NEAR(op.lean().norm(), leaned * std::exp(-1.0), 0.01 * leaned);  // first order
}

TEST(ReactiveOperator, StiffensWhileTheHandleMovesOnItsOwnAndRelaxesAfter) {
  ReactiveOperatorParams p;
  ReactiveOperator op = configured(p);
  master::HapticDeviceState pushed;
  pushed.twist_D_handle.head<3>() = Vec3(0.2, 0.0, 0.0);  // the handle moves, the hand does not
  double grip = 1.0;
  for (int k = 0; k < 1000; ++k) {
    const OperatorIntent in = op.update({}, ForceGoal{}, Vec3::Zero(), pushed);
    ASSERT_GE(in.grip, 1.0);
    ASSERT_LE(in.grip, p.max_grip);
    if (k < static_cast<int>(p.reaction_time_s / kDt)) {
      ASSERT_EQ(in.grip, 1.0) << k;
    }
    grip = in.grip;
  }
  EXPECT_NEAR(grip, p.max_grip, 0.01);  // 0.8 s of co-contraction: 8 rise times
  // Moving with the handle as intended is no reason to stiffen.
  OperatorIntent moving;
  moving.twist_D.head<3>() = pushed.twist_D_handle.head<3>();
  for (int k = 0; k < 5000; ++k) grip = op.update(moving, ForceGoal{}, Vec3::Zero(), pushed).grip;
  EXPECT_LT(grip, 1.05);
}

TEST(ReactiveOperator, TheHandItGripsWithIsStifferByTheGrip) {
  OperatorHand hand;
  master::HapticDeviceState device;
  OperatorIntent in;
  in.pose_D.p = Vec3(0.01, 0.0, 0.0);
  const double relaxed = hand.update(in, device).wrench_D.x();
  in.grip = 4.0;
  EXPECT_NEAR(hand.update(in, device).wrench_D.x(), 4.0 * relaxed, 1e-12);
  in.grip = 0.5;  // no co-contraction below relaxed
  EXPECT_EQ(hand.update(in, device).wrench_D.norm(), 0.0);
  EXPECT_EQ(hand.faultCount(), 1u);
}

TEST(ReactiveOperator, ANonFiniteFeelingIsIgnoredAndCounted) {
  ReactiveOperator op = configured();
  for (int k = 0; k < 1000; ++k) op.update({}, pressDown(5.0), feltUp(0.0), still());
  const Vec3 lean = op.lean();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const OperatorIntent in = op.update({}, pressDown(5.0), Vec3(nan, 0.0, 0.0), still());
  EXPECT_EQ(op.faults(), 1u);
  EXPECT_TRUE(in.pose_D.p.allFinite());
  EXPECT_EQ(op.lean(), lean);
  ForceGoal bad = pressDown(5.0);
  bad.direction_D.setZero();
  op.update({}, bad, feltUp(0.0), still());
  EXPECT_EQ(op.faults(), 2u);
  EXPECT_EQ(op.lean(), lean);
}

TEST(ReactiveOperator, BadParametersAreNamed) {
  ReactiveOperator op;
  ReactiveOperatorParams p;
  p.reaction_time_s = 2.0;
  EXPECT_NE(op.configure(p, kDt).message().find("operator.reaction_time_s"), std::string::npos);
  p = {};
  p.max_grip = 0.5;
  EXPECT_NE(op.configure(p, kDt).message().find("operator.max_grip"), std::string::npos);
  p = {};
  p.bandwidth_hz = std::numeric_limits<double>::infinity();
  EXPECT_NE(op.configure(p, kDt).message().find("operator.bandwidth_hz"), std::string::npos);
}

TEST(ReactiveOperator, UpdateDoesNotAllocate) {
  ReactiveOperator op = configured();
  master::HapticDeviceState moving;
  moving.twist_D_handle.head<3>() = Vec3(0.1, 0.0, 0.0);
  testing::AllocationGuard guard;
  for (int k = 0; k < 2000; ++k) {
    op.update({}, k < 1000 ? pressDown(3.0) : ForceGoal{}, feltUp(0.001 * k), moving);
  }
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace fictel::sim
