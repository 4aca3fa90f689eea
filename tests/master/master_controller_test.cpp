#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <fictel/link/codec.h>
#include <fictel/link/message_conversions.h>
#include <fictel/master/master_controller.h>

#include "alloc_counter.h"
#include "master_rig.h"
#include "master_test_support.h"

namespace fictel::master {
namespace {

using link::OperatorState;
using link::TeleopMode;
using test::MasterRig;

link::Feedback feedbackWith(const Vec6& h_e_W, double send_time_s = 0.0) {
  link::Feedback fb;
  fb.header.sequence = 1;
  fb.header.send_time_s = send_time_s;
  fb.arms[0].h_e_W = link::toArray(h_e_W);
  return fb;
}

TEST(MasterController, ConfigureNamesTheBadField) {
  sim::HapticDeviceSim device;
  MasterController m(device);
  MasterParams p;
  p.driven_arms = 0;
  EXPECT_EQ(m.configure(p).message(),
            "master.driven_arms (0) must select at least one arm and only existing arms");
  p = {};
  p.mapping.translation_scale = -0.2;
  EXPECT_EQ(m.configure(p).message(), "master.mapping.translation_scale (-0.2) must be positive");
  p = {};
  p.feedback.fade.fade_s = std::nan("");
  EXPECT_EQ(m.configure(p).message(), "master.feedback.fade.fade_s (nan) must be finite");
  p = {};
  p.operator_states.grasp_closed = 2.0;
  EXPECT_EQ(m.configure(p).message(), "master.operator_states.grasp_closed (2) must be in (0, 1]");
  p = {};
  p.initial_switches.force[1].axes = 0x40;
  EXPECT_EQ(m.configure(p).message(),
            "master.initial_switches.force[1].axes has bits beyond the 6 Cartesian axes");
  p = {};
  p.history_s = 0.0;
  EXPECT_EQ(m.configure(p).message(), "master.history_s (0) must be positive");
  EXPECT_EQ(m.update(), MasterStatus::kNotConfigured);
  EXPECT_EQ(device.counters().writes, 0u);
}

// The operator's hand makes the gesture, the state machine goes Disabled → Aligning → Enabled,
// and from then on x_d reproduces the handle's displacement times the scale.
TEST(MasterController, EngagesThenTheTargetFollowsTheHandleWithTheScale) {
  MasterParams p;
  p.mapping.translation_scale = 0.2;
  MasterRig rig(p);
  const math::Pose x_d0 = rig.master.mapping().desired(0);
  rig.run(100);
  EXPECT_EQ(rig.master.state(), OperatorState::kDisabled);
  rig.engage();
  ASSERT_EQ(rig.master.state(), OperatorState::kEnabled);
  ASSERT_EQ(rig.master.stateMachine().eventCount(), 2u);
  EXPECT_EQ(rig.master.stateMachine().event(0).to, OperatorState::kAligning);
  const math::Pose at_engage = rig.master.mapping().desired(0);
  EXPECT_LT((at_engage.p - x_d0.p).norm(), 1e-3);  // the handle barely moved while engaging
  const Vec3 h_engaged = rig.device.pose().p;
  rig.intent.pose_D.p = Vec3(0.03, -0.02, 0.01);
  rig.run(1500);
  // Relative to the pose at the re-index, scaled: compare with the handle's own displacement.
  rig.tick();
  const Vec3 h_now = rig.master.diagnostics().device.pose_D_handle.p;
  EXPECT_LT((rig.master.mapping().desired(0).p - at_engage.p - 0.2 * (h_now - h_engaged)).norm(),
            1e-6);
  const link::Command& c = rig.master.command();
  EXPECT_EQ(c.operator_state, OperatorState::kEnabled);
  EXPECT_EQ(c.mode, TeleopMode::kPosition);
  EXPECT_LT((link::desiredPose(c.arms[0]).p - rig.master.mapping().desired(0).p).norm(), 1e-15);
  EXPECT_TRUE(link::validate(c).ok());
}

TEST(MasterController, ClutchHoldsTheTargetAndReleaseDoesNotMakeItJump) {
  MasterRig rig;
  rig.engage();
  ASSERT_EQ(rig.master.state(), OperatorState::kEnabled);
  rig.intent.pose_D.p = Vec3(0.04, 0.0, 0.0);
  rig.run(1000);
  rig.intent.buttons = kButtonClutch;
  rig.run(5);
  ASSERT_EQ(rig.master.state(), OperatorState::kClutched);
  const Vec3 held = rig.master.mapping().desired(0).p;
  rig.intent.pose_D.p = Vec3(-0.04, 0.0, 0.0);  // bring the handle back across the workspace
  for (int k = 0; k < 1000; ++k) {
    rig.tick();
    ASSERT_EQ(rig.master.mapping().desired(0).p, held);
    ASSERT_EQ(link::toVec6(rig.master.command().arms[0].v_W_ee_d), Vec6::Zero());
  }
  rig.intent.buttons = 0;
  Vec3 prev = held;
  double max_step = 0.0;
  for (int k = 0; k < 1000; ++k) {
    rig.tick();
    max_step = std::max(max_step, (rig.master.mapping().desired(0).p - prev).norm());
    prev = rig.master.mapping().desired(0).p;
  }
  EXPECT_EQ(rig.master.state(), OperatorState::kEnabled);
  EXPECT_LT(max_step, 1e-4);  // ≤ handle speed · dt: no jump
  EXPECT_LT((rig.master.mapping().desired(0).p - held).norm(), 2e-3);
  rig.intent.pose_D.p = Vec3(0.0, 0.0, 0.0);  // a further +4 cm moves x_d by +4 cm again
  rig.run(1500);
  EXPECT_NEAR(rig.master.mapping().desired(0).p.x() - held.x(), 0.04, 2e-3);
}

TEST(MasterController, VelocityModeIntegratesAndTheOperatorFeelsTheCentringSpring) {
  MasterParams p;
  p.initial_switches.mode = TeleopMode::kVelocity;
  MasterRig rig(p);
  rig.engage();  // no alignment needed in velocity mode
  ASSERT_EQ(rig.master.state(), OperatorState::kEnabled);
  EXPECT_EQ(rig.master.stateMachine().eventCount(), 1u);
  const Vec3 start = rig.master.mapping().desired(0).p;
  rig.intent.pose_D.p = Vec3(0.0, 0.03, 0.0);
  rig.run(2000);
  const Vec3 h = rig.device.pose().p;
  // The centring spring pushes the handle back: it rests short of the intent.
  EXPECT_LT(h.y(), 0.03);
  EXPECT_LT(rig.master.wrench()(1), -1.0);
  EXPECT_NEAR(rig.master.wrench()(1), -100.0 * h.y(), 0.05);  // K0·|p| in the linear range
  // x_d moved along +y at about g·(|p| − δ).
  const Vec3 moved = rig.master.mapping().desired(0).p - start;
  EXPECT_GT(moved.y(), 0.05);
  EXPECT_LT(std::abs(moved.x()) + std::abs(moved.z()), 1e-9);
  EXPECT_NEAR(link::toVec6(rig.master.command().arms[0].v_W_ee_d)(1),
              p.mapping.velocity_gain_linear * (h.norm() - p.mapping.deadband_linear_m), 1e-3);
}

TEST(MasterController, ModeSwitchOnlineDoesNotMoveTheTarget) {
  MasterRig rig;
  rig.engage();
  rig.intent.pose_D.p = Vec3(0.02, 0.01, 0.0);
  rig.run(800);
  MasterSwitches sw = rig.master.switches();
  Vec3 prev = rig.master.mapping().desired(0).p;
  double max_step = 0.0;
  for (int round = 0; round < 6; ++round) {
    sw.mode = sw.mode == TeleopMode::kPosition ? TeleopMode::kVelocity : TeleopMode::kPosition;
    ASSERT_TRUE(rig.master.setSwitches(sw));
    for (int k = 0; k < 400; ++k) {
      rig.tick();
      max_step = std::max(max_step, (rig.master.mapping().desired(0).p - prev).norm());
      prev = rig.master.mapping().desired(0).p;
    }
  }
  // Velocity mode moves x_d by at most 0.25 m/s·1 ms; position mode by the handle's step.
  EXPECT_LT(max_step, 2.6e-4);
  EXPECT_EQ(rig.master.state(), OperatorState::kEnabled);
}

// One device, two arms, switched online by the console: the handle moves the selected arm only
// (re-indexed at the switch, so no target jumps), the other keeps its target where the handle left
// it and is still commanded; the operator feels the selected arm's h_e alone.
TEST(MasterController, SwitchingTheDeviceBetweenArmsFreezesTheOtherArmsTarget) {
  MasterParams p;
  p.driven_arms = link::kAllArms;
  p.feedback.k_h.from_grasp = false;
  p.feedback.k_h.fixed = 1.0;
  MasterRig rig(p);
  EXPECT_FALSE(rig.master.selectArms(0));
  EXPECT_FALSE(rig.master.selectArms(0x04));
  EXPECT_EQ(rig.master.selectedArms(), link::kAllArms);
  rig.engage();
  link::Feedback fb = feedbackWith(Vec6::Zero());
  fb.active_arms = link::kAllArms;
  std::uint64_t seq = 1;
  const auto tick = [&] {  // a fresh message every tick: it never ages
    fb.header.sequence = ++seq;
    fb.header.send_time_s = rig.time();
    rig.tick(&fb, 0.0);
  };
  rig.intent.pose_D.p = Vec3(0.02, 0.0, 0.0);
  for (int k = 0; k < 1500; ++k) tick();
  ASSERT_TRUE(rig.master.selectArms(0x02));
  std::array<Vec3, 2> prev{rig.master.mapping().desired(0).p, rig.master.mapping().desired(1).p};
  const Vec3 frozen = prev[0];
  double max_step = 0.0;  // across the switch, the handle at rest
  for (int k = 0; k < 50; ++k) {
    tick();
    max_step = std::max(max_step, (rig.master.mapping().desired(1).p - prev[1]).norm());
    prev[1] = rig.master.mapping().desired(1).p;
  }
  EXPECT_LT(max_step, 1e-6);
  const Vec3 at_switch = prev[1];
  rig.intent.pose_D.p = Vec3(-0.02, 0.01, 0.0);
  for (int k = 0; k < 1500; ++k) {
    tick();
    ASSERT_EQ(rig.master.mapping().desired(0).p, frozen);
    ASSERT_EQ(link::toVec6(rig.master.command().arms[0].v_W_ee_d), Vec6::Zero());
  }
  EXPECT_EQ(rig.master.selectedArms(), 0x02);
  EXPECT_EQ(rig.master.command().target_arms, link::kAllArms);  // both still commanded
  EXPECT_NEAR((rig.master.mapping().desired(1).p - at_switch).x(), -0.04, 2e-3);  // followed
  // Arm 0 presses on something, arm 1 touches nothing: the operator feels arm 1 only.
  fb.arms[0].h_e_W = {0.0, 0.0, 3.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 200; ++k) tick();
  EXPECT_NEAR(rig.master.diagnostics().feedback.haptic_D(2), 0.0, 1e-9);
  ASSERT_TRUE(rig.master.selectArms(link::kAllArms));
  for (int k = 0; k < 200; ++k) tick();
  EXPECT_NEAR(rig.master.diagnostics().feedback.haptic_D(2), 3.0, 1e-3);
  EXPECT_EQ(rig.master.state(), OperatorState::kEnabled);
  EXPECT_TRUE(link::validate(rig.master.command()).ok());
}

// NaN from the device: zero wrench written, x_d held, no NaN anywhere in the command, the fault
// counted, teleoperation stopped.
TEST(MasterController, NonFiniteDeviceStateHoldsTheTargetAndWritesZero) {
  MasterRig rig;
  rig.engage();
  rig.intent.pose_D.p = Vec3(0.072, 0.0, 0.0);  // near the boundary: C_M renders a force
  rig.run(800);
  ASSERT_GT(rig.master.wrench().norm(), 0.5);
  const Vec3 held = rig.master.mapping().desired(0).p;
  rig.device.injectNonFiniteRead(true);
  EXPECT_EQ(rig.tick(), MasterStatus::kDeviceFault);
  EXPECT_EQ(rig.master.wrench(), Vec6::Zero());
  EXPECT_EQ(rig.device.renderedWrench(), Vec6::Zero());
  EXPECT_EQ(rig.master.counters().device_faults, 1u);
  EXPECT_EQ(rig.master.state(), OperatorState::kDisabled);
  EXPECT_EQ(rig.master.stateMachine().lastEvent().cause, TransitionCause::kFault);
  const link::Command& c = rig.master.command();
  EXPECT_TRUE(link::validate(c).ok());
  EXPECT_EQ(link::desiredPose(c.arms[0]).p, held);
  EXPECT_EQ(link::toVec6(c.arms[0].v_W_ee_d), Vec6::Zero());
  rig.run(10);
  EXPECT_EQ(rig.master.counters().device_faults, 11u);
  rig.device.injectNonFiniteRead(false);
  EXPECT_EQ(rig.tick(), MasterStatus::kOk);
  EXPECT_EQ(link::desiredPose(rig.master.command().arms[0]).p, held);
}

// NaN in the feedback: counted once per message and ignored; the last good h_e keeps ageing and
// fades out rather than stopping dead or going NaN.
TEST(MasterController, NonFiniteFeedbackIsCountedAndTheLastGoodOneFades) {
  MasterParams p;
  p.feedback.k_h.from_grasp = false;
  p.feedback.k_h.fixed = 1.0;
  MasterRig rig(p);
  rig.engage();
  const Vec6 h_e = (Vec6() << 0.0, 0.0, 3.0, 0.0, 0.0, 0.0).finished();
  link::Feedback good = feedbackWith(h_e, rig.time());
  rig.run(200, &good, 0.0);  // the controller ages a message it has seen: 0.2 s < timeout
  EXPECT_NEAR(rig.master.diagnostics().feedback.haptic_D(2), 3.0, 1e-6);
  link::Feedback bad = good;
  bad.header.sequence = 2;
  bad.arms[0].h_e_W[2] = std::numeric_limits<double>::quiet_NaN();
  const double fade_end = p.feedback.fade.timeout_s + p.feedback.fade.fade_s;
  double prev = 3.0;
  for (int k = 0; k < static_cast<int>(fade_end * 1000) + 50; ++k) {
    rig.tick(&bad, 0.0);
    const double f = rig.master.diagnostics().feedback.haptic_D(2);
    ASSERT_TRUE(link::validate(rig.master.command()).ok());
    ASSERT_TRUE(rig.master.wrench().allFinite());
    ASSERT_LE(f, prev + 1e-6);  // (+ the last ~1e-9 N of the h_e filter settling)
    ASSERT_LT(prev - f, 0.05);
    prev = f;
  }
  EXPECT_EQ(prev, 0.0);
  EXPECT_EQ(rig.master.counters().feedback_faults, 1u);
  EXPECT_EQ(rig.master.counters().feedback_messages, 1u);
  EXPECT_TRUE(link::validate(rig.master.command()).ok());
}

TEST(MasterController, StaleFeedbackFadesThroughTheController) {
  MasterParams p;
  p.feedback.k_h.from_grasp = false;
  p.feedback.k_h.fixed = 1.0;
  MasterRig rig(p);
  rig.engage();
  link::Feedback fb = feedbackWith((Vec6() << 4.0, 0, 0, 0, 0, 0).finished(), rig.time());
  rig.run(200, &fb, 0.0);
  ASSERT_NEAR(rig.master.diagnostics().feedback.haptic_D(0), 4.0, 1e-6);
  // The same message keeps being offered: the controller ages it on its own clock.
  for (int k = 0; k < 600; ++k) rig.tick(&fb, 0.0);
  EXPECT_NEAR(rig.master.diagnostics().feedback_age_s, 0.799, 1e-9);  // 0 at first sight
  EXPECT_EQ(rig.master.diagnostics().feedback.haptic_D(0), 0.0);
  // A fresh message brings it back (through the fade curve from the new age).
  fb.header.sequence = 2;
  rig.run(200, &fb, 0.0);
  EXPECT_NEAR(rig.master.diagnostics().feedback.haptic_D(0), 4.0, 1e-6);
}

// The feedback echoes the send time of the command the replica applied; the master compares the
// replica's measured pose with the x_d it sent then (not with the current x_d).
TEST(MasterController, ReplicaLagIsMeasuredAgainstTheEchoedTarget) {
  MasterParams p;
  p.feedback.replica_limit_filter_s = 0.0;
  MasterRig rig(p);
  rig.engage();
  rig.intent.pose_D.p = Vec3(0.05, 0.0, 0.0);
  rig.run(200);
  const double echo_time = rig.master.diagnostics().device.time_s;
  const math::Pose sent = rig.master.mapping().desired(0);
  rig.intent.pose_D.p = Vec3(-0.03, 0.02, 0.0);
  rig.run(300);  // the target moved on
  ASSERT_GT((rig.master.mapping().desired(0).p - sent.p).norm(), 0.005);
  const Vec3 lag(0.02, -0.01, 0.0);
  link::Feedback fb;
  fb.header.sequence = 5;
  fb.header.send_time_s = rig.time();
  fb.status = link::kReplicaCommandReceived;
  fb.last_command_send_time_s = echo_time;
  link::setMeasuredPose(fb.arms[0], {sent.p - lag, sent.q});
  fb.arms[0].status = link::kArmMaInfeasible;
  rig.tick(&fb, 0.0);
  const MasterDiagnostics& d = rig.master.diagnostics();
  EXPECT_TRUE(d.replica_at_limit);
  EXPECT_LT((d.lag_p_W - lag).norm(), 1e-12);
  EXPECT_LT(d.lag_r_W.norm(), 1e-12);
  EXPECT_LT(d.feedback.replica_limit_D.head<3>().dot(lag), 0.0);  // R_WD = I: resists the lag
  // Without the status flag nothing is rendered.
  fb.header.sequence = 6;
  fb.arms[0].status = 0;
  rig.tick(&fb, 0.0);
  EXPECT_FALSE(rig.master.diagnostics().replica_at_limit);
  EXPECT_EQ(rig.master.diagnostics().feedback.replica_limit_D, Vec6::Zero());
  // Near a singularity (the MA's weakest direction covers < half a step) the lag is rendered too.
  fb.header.sequence = 7;
  fb.arms[0].status = link::kArmSingularityNear;
  rig.tick(&fb, 0.0);
  EXPECT_TRUE(rig.master.diagnostics().replica_at_limit);
  EXPECT_LT(rig.master.diagnostics().feedback.replica_limit_D.head<3>().dot(lag), 0.0);
  // An echo older than the history is a counted miss.
  fb.header.sequence = 7;
  fb.arms[0].status = link::kArmMaInfeasible;
  fb.last_command_send_time_s = 0.0;
  MasterParams short_history = p;
  short_history.history_s = 0.1;
  MasterRig rig2(short_history);
  rig2.run(500);
  rig2.tick(&fb, 0.0);
  EXPECT_EQ(rig2.master.counters().lag_lookups_missed, 1u);
  EXPECT_FALSE(rig2.master.diagnostics().replica_at_limit);
}

TEST(MasterController, NlpdSourceLetsTheOperatorFeelAReplicaThatCannotFollow) {
  // The replica stops (a joint limit, an unknown load) while the sensor reads nothing and no limit
  // is flagged: with the sensor source the operator feels nothing; with the nlpd source the handle
  // resists the lag (h_limit's profile on the master–replica error).
  for (const FeedbackSource source : {FeedbackSource::kSensor, FeedbackSource::kReplicaNlpd}) {
    MasterParams p;
    p.feedback.source = source;
    p.feedback.method = FeedbackMethod::kDirect;
    p.feedback.replica_limit_filter_s = 0.0;
    p.feedback.k_h.from_grasp = false;
    p.feedback.k_h.fixed = 1.0;
    MasterRig rig(p);
    rig.engage();
    rig.run(100);
    const math::Pose stuck = rig.master.mapping().desired(0);
    rig.intent.pose_D.p = Vec3(0.03, 0.0, 0.0);
    rig.run(300);
    const double echo_time = rig.master.diagnostics().device.time_s;
    const Vec3 lag = rig.master.mapping().desired(0).p - stuck.p;
    ASSERT_GT(lag.norm(), 0.02);
    link::Feedback fb;
    fb.header.sequence = 9;
    fb.header.send_time_s = rig.time();
    fb.status = link::kReplicaCommandReceived;
    fb.last_command_send_time_s = echo_time;
    link::setMeasuredPose(fb.arms[0], stuck);  // the tool stayed; no limit flag, no force sensed
    rig.run(200, &fb);
    const VirtualFeedbackOutput& out = rig.master.diagnostics().feedback;
    const Vec3 felt = out.haptic_D.head<3>() + out.replica_limit_D.head<3>();
    if (source == FeedbackSource::kSensor) {
      EXPECT_LT(felt.norm(), 1e-9);
    } else {
      const double expected =
          p.feedback.replica_limit_linear.force(lag.norm() - p.feedback.replica_limit_deadzone_m);
      EXPECT_GT(expected, 1.0);
      EXPECT_NEAR(felt.norm(), expected, 1e-6 * expected);
      EXPECT_LT(felt.dot(lag), -0.99 * felt.norm() * lag.norm());  // R_WD = I: against the lag
    }
  }
}

TEST(MasterController, SwitchesReachTheCommand) {
  MasterRig rig;
  MasterSwitches sw;
  sw.relative_cartesian = true;
  sw.multi_arm_coordination = true;
  sw.force[0].enabled = true;
  sw.force[0].axes = 0x04;
  sw.force[0].h_d_W = {0, 0, -5.0, 0, 0, 0};
  sw.interaction[0].postural_pd = false;
  ASSERT_TRUE(rig.master.setSwitches(sw));
  rig.tick();
  const link::Command& c = rig.master.command();
  EXPECT_TRUE(c.relative_cartesian);
  EXPECT_TRUE(c.multi_arm_coordination);
  EXPECT_TRUE(c.arms[0].force.enabled);
  EXPECT_EQ(c.arms[0].force.axes, 0x04);
  EXPECT_EQ(c.arms[0].force.h_d_W[2], -5.0);
  EXPECT_FALSE(c.arms[0].interaction.postural_pd);
  EXPECT_TRUE(c.arms[0].interaction.load_compensation);
  EXPECT_TRUE(link::validate(c).ok());
  sw.force[0].axes = 0xFF;
  EXPECT_FALSE(rig.master.setSwitches(sw));
  EXPECT_EQ(rig.master.switches().force[0].axes, 0x04);
  sw.force[0].axes = 0x04;
  sw.haptic_feedback = false;
  ASSERT_TRUE(rig.master.setSwitches(sw));
  rig.intent.grasp = 1.0;
  rig.run(500);
  EXPECT_EQ(rig.master.command().k_h, 0.0);
}

// A long random session (gestures, clutching, mode switches, feedback with random wrenches and
// ages, device faults): every command is valid, every wrench inside the limits, no allocation.
TEST(MasterController, RandomSessionsGiveValidCommandsWithoutAllocating) {
  std::mt19937_64 rng(51);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MasterParams p;
  p.driven_arms = link::kAllArms;
  MasterRig rig(p);
  link::Feedback fb;
  fb.active_arms = link::kAllArms;
  fb.status = link::kReplicaCommandReceived;
  MasterSwitches sw = rig.master.switches();
  std::uint64_t sequence = 0;
  rig.run(10);
  std::size_t allocations = 0;
  for (int k = 0; k < 20000; ++k) {
    if (k % 100 == 0) {
      rig.intent.pose_D = {test::randomVector(rng, 0.09), test::randomRotation(rng, 0.6)};
      rig.intent.grasp = u(rng);
      rig.intent.buttons =
          (u(rng) < 0.3 ? kButtonEngage : 0u) | (u(rng) < 0.2 ? kButtonClutch : 0u);
      if (u(rng) < 0.2) {
        sw.mode = u(rng) < 0.5 ? TeleopMode::kPosition : TeleopMode::kVelocity;
        rig.master.setSwitches(sw);
      }
      rig.device.injectNonFiniteRead(u(rng) < 0.05);
    }
    if (k % 100 == 50) {
      fb.header.sequence = ++sequence;
      fb.header.send_time_s = rig.time();
      fb.last_command_send_time_s = std::max(0.0, rig.time() - 0.2 * u(rng));
      for (auto& arm : fb.arms) {
        arm.h_e_W = link::toArray(
            (Vec6() << test::randomVector(rng, 60.0), test::randomVector(rng, 10.0)).finished());
        arm.status = u(rng) < 0.5 ? link::kArmMaInfeasible : 0u;
        link::setMeasuredPose(arm, test::randomPose(rng, 0.8, 3.0));
      }
      if (u(rng) < 0.1) fb.arms[1].h_e_W[4] = std::numeric_limits<double>::quiet_NaN();
    }
    const double age = 0.5 * u(rng);
    {
      testing::AllocationGuard guard;
      rig.tick(&fb, age);
      allocations += guard.count();
    }
    const link::Command& c = rig.master.command();
    ASSERT_TRUE(link::validate(c).ok()) << link::describe(link::validate(c));
    ASSERT_LE(rig.master.wrench().head<3>().norm(), 12.0 + 1e-12);
    ASSERT_LE(rig.master.wrench().tail<3>().norm(), 0.2 + 1e-12);
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(rig.master.stateMachine().eventCount(), 10u);
  EXPECT_GT(rig.master.counters().device_faults, 0u);
  EXPECT_GT(rig.master.counters().feedback_faults, 0u);
}

TEST(MasterController, RunsAreDeterministic) {
  const auto run = [] {
    MasterRig rig;
    rig.engage();
    rig.intent.pose_D = {Vec3(0.03, 0.02, -0.01), math::quatExp(Vec3(0.1, 0.2, 0.0))};
    link::Feedback fb = feedbackWith((Vec6() << 1, 2, 3, 0.1, 0.2, 0.3).finished());
    rig.run(2000, &fb, 0.01);
    return std::make_pair(rig.master.wrench(), rig.master.mapping().desired(0).p);
  };
  const auto a = run(), b = run();
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
}

TEST(DesiredPoseHistory, FindsTheTargetSentAtOrBeforeATime) {
  DesiredPoseHistory h;
  h.configure(100);
  DesiredPoseHistory::Poses poses, out;
  for (int k = 0; k < 250; ++k) {
    poses[0].p = Vec3(k, 0, 0);
    h.push(k * 1e-3, poses);
  }
  EXPECT_EQ(h.size(), 100u);
  ASSERT_TRUE(h.lookup(0.2, out));
  EXPECT_EQ(out[0].p.x(), 200.0);
  ASSERT_TRUE(h.lookup(0.20049, out));
  EXPECT_EQ(out[0].p.x(), 200.0);
  ASSERT_TRUE(h.lookup(0.151, out));
  EXPECT_EQ(out[0].p.x(), 151.0);
  ASSERT_TRUE(h.lookup(5.0, out));
  EXPECT_EQ(out[0].p.x(), 249.0);
  EXPECT_FALSE(h.lookup(0.149, out));  // older than the history
  EXPECT_FALSE(h.lookup(std::nan(""), out));
}

// The contract (docs/contract.md): reset() seeds x_d from the replica's pose, so a bad pose is
// refused with the reason and nothing changes (it used to be replaced by the identity pose).
TEST(MasterController, ResetRefusesABadPoseAndChangesNothing) {
  sim::HapticDeviceSim device;
  MasterController m(device);
  ASSERT_TRUE(m.configure(MasterParams{}).ok());
  const math::Pose good{Vec3(0.4, 0.1, 0.3), Quat::Identity()};
  ASSERT_TRUE(m.reset(good).ok());
  math::Pose bad = good;
  bad.p.y() = std::numeric_limits<double>::quiet_NaN();
  Status s = m.reset(bad);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("non-finite"), std::string::npos) << s.message();
  bad = good;
  bad.q = Quat(0.0, 0.0, 0.0, 0.0);
  EXPECT_FALSE(m.reset(bad).ok());
  EXPECT_EQ(m.update(), MasterStatus::kOk);
  EXPECT_EQ(link::desiredPose(m.command().arms[0]).p, good.p);
}

// reseed() follows the same contract, and only while Disabled: once the operator is engaged a
// re-seed would move the target under the operator's hand.
TEST(MasterController, ReseedRefusesABadPoseAndAnEngagedOperator) {
  MasterRig rig(MasterParams{});
  std::array<math::Pose, link::kMaxArms> poses;
  poses.fill(math::Pose{Vec3(0.45, 0.05, 0.35), Quat::Identity()});
  ASSERT_TRUE(rig.master.reseed(poses).ok());
  EXPECT_EQ(rig.master.mapping().desired(0).p, poses[0].p);
  std::array<math::Pose, link::kMaxArms> bad = poses;
  bad[1].q = Quat(0.0, 0.0, 0.0, 0.0);
  const Status s = rig.master.reseed(bad);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("arm 1"), std::string::npos) << s.message();
  EXPECT_EQ(rig.master.mapping().desired(0).p, poses[0].p);
  rig.engage();
  ASSERT_EQ(rig.master.state(), OperatorState::kEnabled);
  const math::Pose engaged = rig.master.mapping().desired(0);
  poses.fill(math::Pose{Vec3(0.3, 0.0, 0.3), Quat::Identity()});
  const Status e = rig.master.reseed(poses);
  EXPECT_FALSE(e.ok());
  EXPECT_NE(e.message().find("Disabled"), std::string::npos) << e.message();
  EXPECT_EQ(rig.master.mapping().desired(0).p, engaged.p);
}

TEST(MasterController, TheReplicasOwnStopLatchesTheOperatorsOnceAndTheResetHoldsUntilReengaged) {
  MasterRig rig;
  rig.engage();
  ASSERT_EQ(rig.master.state(), OperatorState::kEnabled);
  link::Feedback fb = feedbackWith(Vec6::Zero());
  fb.status = link::kReplicaStopLatched;  // a fault on the replica
  rig.run(5, &fb);
  EXPECT_EQ(rig.master.state(), OperatorState::kStopped);
  EXPECT_EQ(rig.master.command().operator_state, OperatorState::kStopped);
  // The operator resets while the replica still reports the stop (a round trip away): it is not
  // latched again by the same report.
  rig.master.requestStopReset();
  rig.run(5, &fb);
  EXPECT_EQ(rig.master.state(), OperatorState::kDisabled);
  fb.status = 0;  // the replica cleared it on the Disabled commands
  rig.run(5, &fb);
  EXPECT_EQ(rig.master.state(), OperatorState::kDisabled) << "engaging again takes a gesture";
  rig.master.requestStop();  // a console's stop
  rig.run(1, &fb);
  EXPECT_EQ(rig.master.state(), OperatorState::kStopped);
}

}  // namespace
}  // namespace fictel::master
