#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <fictel/master/operator_state_machine.h>

namespace fictel::master {
namespace {

using S = OperatorState;
constexpr std::uint32_t kEngage = kButtonEngage;
constexpr std::uint32_t kClutch = kButtonClutch;

struct Driver {
  OperatorStateMachine sm;
  double t = 0.0;
  Driver() { EXPECT_TRUE(sm.configure({}).ok()); }
  S tick(std::uint32_t buttons, double grasp, double align_err = 0.0, bool needed = true,
         bool fault = false) {
    t += 1e-3;
    OperatorInputs in;
    in.time_s = t;
    in.buttons = buttons;
    in.grasp = grasp;
    in.alignment_error_rad = align_err;
    in.alignment_needed = needed;
    in.fault = fault;
    return sm.update(in);
  }
};

TEST(OperatorStateMachine, ConfigureNamesTheBadField) {
  OperatorStateMachine sm;
  OperatorStateMachineParams p;
  p.grasp_closed = 0.0;
  EXPECT_EQ(sm.configure(p).message(), "operator.grasp_closed (0) must be in (0, 1]");
  p = {};
  p.clutch_button = p.engage_button;
  EXPECT_EQ(sm.configure(p).message(),
            "operator.engage_button and clutch_button must not share bits");
  p = {};
  p.alignment_tolerance_rad = -0.1;
  EXPECT_EQ(sm.configure(p, "master.operator_states").message(),
            "master.operator_states.alignment_tolerance_rad (-0.1) must be in (0, pi]");
}

TEST(OperatorStateMachine, EngagesOnlyWithTheGestureAndTheAlignment) {
  Driver d;
  const double misaligned = 0.3;  // 17°
  // Button alone, grasp alone, both at once but held from the start: nothing.
  EXPECT_EQ(d.tick(kEngage, 0.0, 0.0), S::kDisabled);
  EXPECT_EQ(d.tick(0, 0.0, 0.0), S::kDisabled);
  EXPECT_EQ(d.tick(0, 1.0, 0.0), S::kDisabled);
  EXPECT_EQ(d.tick(0, 0.5, 0.0), S::kDisabled);
  EXPECT_EQ(d.tick(kEngage, 0.5, 0.0), S::kDisabled);  // grasp not closed enough (0.8)
  EXPECT_EQ(d.tick(0, 0.5, 0.0), S::kDisabled);
  EXPECT_EQ(d.sm.eventCount(), 0u);
  // The gesture while misaligned → Aligning, and it waits there.
  EXPECT_EQ(d.tick(kEngage, 0.9, misaligned), S::kAligning);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(d.tick(0, 0.2, misaligned), S::kAligning);
  EXPECT_EQ(d.tick(0, 0.2, 0.09), S::kAligning);  // 5.2° > 5°
  EXPECT_FALSE(d.sm.enteredEnabled());
  EXPECT_EQ(d.tick(0, 0.2, 0.08), S::kEnabled);  // 4.6°
  EXPECT_TRUE(d.sm.enteredEnabled());
  EXPECT_EQ(d.tick(0, 0.2, 0.5), S::kEnabled);  // alignment no longer matters
  EXPECT_FALSE(d.sm.enteredEnabled());
  ASSERT_EQ(d.sm.eventCount(), 2u);
  EXPECT_EQ(d.sm.event(0).from, S::kDisabled);
  EXPECT_EQ(d.sm.event(0).to, S::kAligning);
  EXPECT_EQ(d.sm.event(0).cause, TransitionCause::kGesture);
  EXPECT_EQ(d.sm.event(1).to, S::kEnabled);
  EXPECT_EQ(d.sm.event(1).cause, TransitionCause::kAligned);
  EXPECT_NEAR(d.sm.event(1).time_s, 0.109, 1e-12);
}

TEST(OperatorStateMachine, WithoutAlignmentTheGestureEnablesDirectly) {
  Driver d;
  d.tick(0, 0.0, NAN, false);
  EXPECT_EQ(d.tick(kEngage, 1.0, NAN, false), S::kEnabled);
  EXPECT_TRUE(d.sm.enteredEnabled());
  ASSERT_EQ(d.sm.eventCount(), 1u);
  EXPECT_EQ(d.sm.lastEvent().from, S::kDisabled);
  // With alignment needed, a NaN alignment error never counts as aligned.
  Driver e;
  e.tick(0, 0.0);
  EXPECT_EQ(e.tick(kEngage, 1.0, NAN, true), S::kAligning);
  EXPECT_EQ(e.tick(0, 1.0, NAN, true), S::kAligning);
}

TEST(OperatorStateMachine, ClutchSuspendsAndReleaseReEnables) {
  Driver d;
  d.tick(0, 0.0);
  ASSERT_EQ(d.tick(kEngage, 1.0), S::kEnabled);  // aligned already: both transitions at once
  ASSERT_EQ(d.sm.eventCount(), 2u);
  d.tick(0, 1.0);
  EXPECT_EQ(d.tick(kClutch, 1.0), S::kClutched);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(d.tick(kClutch, 0.3, 1.0), S::kClutched);
  EXPECT_EQ(d.tick(0, 0.3, 1.0), S::kEnabled);  // no re-alignment after a clutch
  EXPECT_TRUE(d.sm.enteredEnabled());
  EXPECT_EQ(d.sm.lastEvent().cause, TransitionCause::kClutchReleased);
}

TEST(OperatorStateMachine, EngagePressFaultAndRequestStopTeleoperation) {
  Driver d;
  d.tick(0, 0.0);
  d.tick(kEngage, 1.0);
  d.tick(0, 0.0);
  EXPECT_EQ(d.tick(kEngage, 0.0), S::kDisabled);  // any new press stops
  EXPECT_EQ(d.sm.lastEvent().cause, TransitionCause::kEngagePressed);
  d.tick(0, 0.0);
  d.tick(kEngage, 1.0, 0.5);  // → Aligning
  d.tick(0, 1.0, 0.5);
  EXPECT_EQ(d.tick(kEngage, 0.0, 0.5), S::kDisabled);  // cancels the alignment
  d.tick(0, 0.0);
  d.tick(kEngage, 1.0);
  d.tick(kClutch, 1.0);
  ASSERT_EQ(d.sm.state(), S::kClutched);
  EXPECT_EQ(d.tick(kClutch, 1.0, 0.0, true, true), S::kDisabled);
  EXPECT_EQ(d.sm.lastEvent().cause, TransitionCause::kFault);
  d.tick(0, 0.0);
  d.tick(kEngage, 1.0);
  ASSERT_EQ(d.sm.state(), S::kEnabled);
  d.sm.requestDisable();
  EXPECT_EQ(d.tick(kEngage, 1.0), S::kDisabled);
  EXPECT_EQ(d.sm.lastEvent().cause, TransitionCause::kRequest);
  // Holding the gesture does not re-engage; it has to be made again.
  EXPECT_EQ(d.tick(kEngage, 1.0), S::kDisabled);
}

// Random button/grasp/alignment sequences: every logged transition is one of the edges of the
// diagram, consecutive events chain, the ring keeps the newest ones, and Enabled is only ever
// entered from Aligning (when aligned), directly on a gesture without alignment, or from Clutched.
TEST(OperatorStateMachine, RandomSequencesFollowTheDiagram) {
  std::mt19937_64 rng(41);
  std::uniform_int_distribution<int> buttons(0, 3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Driver d;
  std::uint64_t prev_count = 0;
  S prev_state = S::kDisabled;
  for (int k = 0; k < 200000; ++k) {
    const std::uint32_t b = k % 7 == 0 ? static_cast<std::uint32_t>(buttons(rng)) : 0u;
    const double align = u(rng) * 0.2;
    const bool needed = u(rng) < 0.8;
    const bool fault = u(rng) < 1e-4;
    const S s = d.tick(b, u(rng), align, needed, fault);
    const std::uint64_t n = d.sm.eventCount();
    ASSERT_LE(n - prev_count, 2u);
    if (n == prev_count) {
      ASSERT_EQ(s, prev_state);
    } else {
      ASSERT_EQ(d.sm.lastEvent().to, s);
      const OperatorEvent& e = d.sm.lastEvent();
      const bool edge = (e.from == S::kDisabled && e.to == S::kAligning) ||
                        (e.from == S::kDisabled && e.to == S::kEnabled && !needed) ||
                        (e.from == S::kAligning && e.to == S::kEnabled &&
                         (!needed || align <= 5.0 * std::numbers::pi / 180.0)) ||
                        (e.from == S::kEnabled && e.to == S::kClutched) ||
                        (e.from == S::kClutched && e.to == S::kEnabled) || e.to == S::kDisabled;
      ASSERT_TRUE(edge) << toString(e.from) << " -> " << toString(e.to);
      if (fault) {
        ASSERT_EQ(s, S::kDisabled);
      }
      ASSERT_EQ(d.sm.enteredEnabled(), s == S::kEnabled);
    }
    prev_count = n;
    prev_state = s;
  }
  ASSERT_GT(d.sm.eventCount(), OperatorStateMachine::kEventCapacity);
  const std::size_t kept = OperatorStateMachine::kEventCapacity;
  for (std::size_t i = 1; i < kept; ++i) {
    EXPECT_EQ(d.sm.event(i).from, d.sm.event(i - 1).to);
    EXPECT_GE(d.sm.event(i).time_s, d.sm.event(i - 1).time_s);
  }
  EXPECT_EQ(d.sm.event(kept - 1).to, d.sm.state());
}

TEST(OperatorStateMachine, TheStopLatchesFromEveryStateAndOnlyAnExplicitResetLeavesIt) {
  constexpr std::uint32_t kStop = kButtonStop;
  for (const S from : {S::kDisabled, S::kAligning, S::kEnabled, S::kClutched}) {
    Driver d;
    d.tick(0, 0.0);
    if (from != S::kDisabled) {
      d.tick(kEngage, 1.0, from == S::kAligning ? 1.0 : 0.0);  // gesture
      d.tick(0, 1.0, from == S::kAligning ? 1.0 : 0.0);
      if (from == S::kClutched) d.tick(kClutch, 1.0);
    }
    ASSERT_EQ(d.sm.state(), from);
    EXPECT_EQ(d.tick(kStop, 1.0), S::kStopped) << toString(from);
    EXPECT_EQ(d.sm.lastEvent().cause, TransitionCause::kStop);
    // Nothing else leaves it: the stop released, gestures, clutch, a fault, a disable request.
    d.tick(0, 1.0);
    d.tick(kEngage, 1.0);
    d.tick(0, 1.0);
    d.tick(kClutch, 1.0);
    d.tick(0, 1.0, 0.0, true, /*fault=*/true);
    d.sm.requestDisable();
    EXPECT_EQ(d.tick(0, 1.0), S::kStopped);
    // A reset asked while the stop button is still held is ignored.
    d.sm.requestStopReset();
    EXPECT_EQ(d.tick(kStop, 1.0), S::kStopped);
    EXPECT_EQ(d.tick(0, 1.0), S::kStopped) << "the ignored reset is not kept for later";
    d.sm.requestStopReset();
    EXPECT_EQ(d.tick(0, 1.0), S::kDisabled);
    EXPECT_EQ(d.sm.lastEvent().cause, TransitionCause::kStopReset);
    // Then the usual engagement, and a requestStop() latches again.
    d.tick(kEngage, 1.0);
    EXPECT_EQ(d.tick(0, 1.0), S::kEnabled);
    d.sm.requestStop();
    EXPECT_EQ(d.tick(0, 1.0), S::kStopped);
  }
}

TEST(OperatorStateMachine, WithADeadmanEnabledLastsOnlyWhileItIsHeld) {
  OperatorStateMachine sm;
  OperatorStateMachineParams p;
  p.require_deadman = true;
  ASSERT_TRUE(sm.configure(p).ok());
  double t = 0.0;
  auto tick = [&](std::uint32_t b, double grasp = 1.0) {
    OperatorInputs in;
    in.time_s = t += 1e-3;
    in.buttons = b;
    in.grasp = grasp;
    return sm.update(in);
  };
  constexpr std::uint32_t kDead = kButtonDeadman;
  tick(0);
  tick(kEngage | kDead);
  EXPECT_EQ(tick(kDead), S::kEnabled);
  EXPECT_EQ(tick(0), S::kClutched) << "deadman released: the replica holds";
  EXPECT_EQ(sm.lastEvent().cause, TransitionCause::kDeadmanReleased);
  EXPECT_EQ(tick(0), S::kClutched);
  EXPECT_EQ(tick(kDead), S::kEnabled);
  EXPECT_TRUE(sm.enteredEnabled()) << "re-indexed: the target does not jump";
  // Clutch and deadman: Enabled again only with the clutch released and the deadman held.
  EXPECT_EQ(tick(kDead | kClutch), S::kClutched);
  EXPECT_EQ(tick(0), S::kClutched);
  EXPECT_EQ(tick(kDead), S::kEnabled);
  // Without require_deadman the button means nothing.
  OperatorStateMachine free;
  ASSERT_TRUE(free.configure({}).ok());
  OperatorInputs in;
  in.grasp = 1.0;
  free.update(in);
  in.buttons = kEngage;
  free.update(in);
  in.buttons = 0;
  EXPECT_EQ(free.update(in), S::kEnabled);
  EXPECT_EQ(free.update(in), S::kEnabled);
}

TEST(OperatorStateMachine, TheStopAndDeadmanButtonsMayNotShareBits) {
  OperatorStateMachine sm;
  OperatorStateMachineParams p;
  p.stop_button = p.engage_button;
  EXPECT_NE(sm.configure(p).message().find("must not share bits"), std::string::npos);
  p = {};
  p.deadman_button = 0;
  EXPECT_EQ(sm.configure(p).message(), "operator.deadman_button must name a button bit");
}

}  // namespace
}  // namespace fictel::master
