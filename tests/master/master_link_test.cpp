// The master side wired to the link as a scenario wires it: simulated device + operator hand +
// MasterController, a delayed command channel (1 kHz) and a delayed, 10 Hz feedback channel, and a
// stand-in replica (a first-order follower of x_d that cannot pass a plane in x and meets a wall in
// z). It checks what only the whole chain shows: the replica-limit feedback compares the replica
// with the target it was tracking a round trip ago, the wall is felt through K_H·h_e, a silent
// feedback link fades out, and nothing in the per-tick path allocates.
#include <cmath>

#include <gtest/gtest.h>

#include <fictel/link/channel.h>
#include <fictel/link/codec.h>
#include <fictel/link/latest_receiver.h>
#include <fictel/link/message_conversions.h>
#include <fictel/link/simulated_channel.h>

#include "alloc_counter.h"
#include "master_rig.h"

namespace fictel::master {
namespace {

constexpr double kDt = 1e-3;
constexpr double kDelay = 0.05;  // one way [s]

struct StandInReplica {
  Vec3 p = Vec3(0.4, 0.0, 0.3);
  Quat q = Quat::Identity();
  double x_max = 0.42;    // cannot go further than this in x [m]
  double z_wall = 0.29;   // a stiff surface below [m]
  double k_wall = 500.0;  // [N/m]
  bool clamped = false;

  void step(const link::Command& c) {
    if (c.operator_state != link::OperatorState::kEnabled) return;
    const math::Pose x_d = link::desiredPose(c.arms[0]);
    p += (x_d.p - p) * (kDt / 0.05);
    clamped = p.x() > x_max;
    if (clamped) p.x() = x_max;
    q = x_d.q;
  }
  Vec6 wrench() const {  // environment on the end-effector, W
    Vec6 h = Vec6::Zero();
    if (p.z() < z_wall) h(2) = k_wall * (z_wall - p.z());
    return h;
  }
};

struct LinkedMaster {
  test::MasterRig rig;
  link::SimulatedChannel command_wire, feedback_wire;
  link::Channel<link::Command> command_tx{command_wire}, command_rx{command_wire};
  link::Channel<link::Feedback> feedback_tx{feedback_wire}, feedback_rx{feedback_wire};
  link::LatestReceiver<link::Command> replica_in{command_rx};
  link::LatestReceiver<link::Feedback> master_in{feedback_rx};
  StandInReplica replica;
  bool feedback_on = true;

  static MasterParams params() {
    MasterParams p;
    p.mapping.translation_scale = 0.5;
    p.feedback.k_h.from_grasp = false;  // the test's operator keeps the grasp open
    p.feedback.k_h.fixed = 0.5;
    return p;
  }
  static link::SimulatedChannelParams wire(double rate_hz) {
    link::SimulatedChannelParams w;
    w.delay_s = kDelay;
    w.max_rate_hz = rate_hz;
    return w;
  }
  LinkedMaster() : rig(params(), {Vec3(0.4, 0.0, 0.3), Quat::Identity()}) {
    EXPECT_TRUE(command_wire.configure(wire(0.0)).ok());
    EXPECT_TRUE(feedback_wire.configure(wire(10.0)).ok());
    EXPECT_TRUE(replica_in.configure({.silence_timeout_s = 0.1}).ok());
    EXPECT_TRUE(master_in.configure({.silence_timeout_s = 0.3}).ok());
  }

  void tick() {
    const double t = rig.time();
    // Master: the latest feedback and its age on the master clock, one tick, publish.
    master_in.update(t);
    const link::Feedback* fb = master_in.hasMessage() ? &master_in.latest() : nullptr;
    const double age = fb != nullptr ? t - master_in.monitor().lastArrivalTime() : 0.0;
    rig.master.update(fb, age);
    command_tx.publish(rig.master.command(), rig.master.diagnostics().device.time_s);
    // The operator and the device.
    HapticDeviceState s;
    rig.device.read(s);
    rig.device.step(rig.hand.update(rig.intent, s));
    // Replica: the latest command, one step, feedback (the wire keeps 10 Hz of it).
    replica_in.update(t);
    if (replica_in.hasMessage()) replica.step(replica_in.latest());
    if (feedback_on) {
      link::Feedback out;
      if (replica_in.hasMessage()) {
        out.status = link::kReplicaCommandReceived;
        out.last_command_sequence = replica_in.latest().header.sequence;
        out.last_command_send_time_s = replica_in.latest().header.send_time_s;
      }
      out.arms[0].h_e_W = link::toArray(replica.wrench());
      link::setMeasuredPose(out.arms[0], {replica.p, replica.q});
      out.arms[0].status = replica.clamped ? link::kArmMaInfeasible : 0u;
      feedback_tx.publish(out, t);
    }
  }
  void run(int n) {
    for (int k = 0; k < n; ++k) tick();
  }
};

TEST(MasterLink, TheOperatorFeelsTheReplicaLimitAndTheWallThroughTheDelayedLink) {
  LinkedMaster m;
  m.rig.engage();
  ASSERT_EQ(m.rig.master.state(), link::OperatorState::kEnabled);
  // Push +6 cm on the handle: +3 cm on x_d at scale 0.5, but the replica stops at +2 cm.
  m.rig.intent.pose_D.p = Vec3(0.06, 0.0, 0.0);
  m.run(3000);
  const MasterDiagnostics& d = m.rig.master.diagnostics();
  ASSERT_TRUE(m.replica.clamped);
  EXPECT_TRUE(d.replica_at_limit);
  const double x_d = m.rig.master.mapping().desired(0).p.x();
  EXPECT_NEAR(d.lag_p_W.x(), x_d - m.replica.x_max, 1e-4);  // target settled: echo = now
  EXPECT_LT(d.feedback.replica_limit_D(0), -0.5);           // pushes the handle back
  EXPECT_LT(m.rig.hand.feltWrench()(0), -0.5);              // and the hand feels it
  EXPECT_LT(d.feedback_age_s, 0.1 + 1e-9);  // 10 Hz feedback: never older than a period

  // Back off and move down into the wall: h_e pushes up, scaled by K_H = 0.5.
  m.rig.intent.pose_D.p = Vec3(0.0, 0.0, -0.06);
  m.run(4000);
  EXPECT_FALSE(m.replica.clamped);
  const double h_e_z = m.replica.wrench()(2);
  ASSERT_GT(h_e_z, 2.0);
  EXPECT_NEAR(m.rig.master.diagnostics().feedback.haptic_D(2), 0.5 * h_e_z, 0.05 * h_e_z);
  EXPECT_GT(m.rig.hand.feltWrench()(2), 0.0);
  EXPECT_EQ(m.rig.master.counters().feedback_faults, 0u);

  // The feedback link goes silent: the wall force fades out smoothly instead of being held.
  m.feedback_on = false;
  double prev = m.rig.master.diagnostics().feedback.haptic_D(2), max_step = 0.0;
  for (int k = 0; k < 800; ++k) {
    m.tick();
    const double f = m.rig.master.diagnostics().feedback.haptic_D(2);
    max_step = std::max(max_step, std::abs(f - prev));
    prev = f;
  }
  EXPECT_EQ(prev, 0.0);
  EXPECT_LT(max_step, 0.1);
}

TEST(MasterLink, TheLagIsMeasuredAgainstTheEchoedTargetNotTheCurrentOne) {
  LinkedMaster m;
  m.replica.x_max = 0.41;
  m.rig.engage();
  // A steady push: x_d keeps moving while the replica sits at its limit.
  for (int k = 0; k < 3000; ++k) {
    m.rig.intent.pose_D.p = Vec3(0.07 * k / 3000.0, 0.0, 0.0);
    m.tick();
  }
  const MasterDiagnostics& d = m.rig.master.diagnostics();
  ASSERT_TRUE(d.replica_at_limit);
  // The feedback was measured against the command sent about a round trip (plus up to one
  // feedback period) ago; x_d has moved on since, so lag < x_d(now) − x_replica.
  const double lag_now = m.rig.master.mapping().desired(0).p.x() - m.replica.x_max;
  EXPECT_LT(d.lag_p_W.x(), lag_now - 1e-4);
  EXPECT_GT(d.lag_p_W.x(), 0.0);
  EXPECT_EQ(m.rig.master.counters().lag_lookups_missed, 0u);
}

TEST(MasterLink, EveryCommandIsValidAndTheTickDoesNotAllocate) {
  LinkedMaster m;
  m.rig.engage();
  std::size_t allocations = 0;
  for (int k = 0; k < 4000; ++k) {
    m.rig.intent.pose_D.p = Vec3(0.05 * std::sin(k * 2e-3), 0.0, -0.05 * std::sin(k * 1e-3));
    testing::AllocationGuard guard;
    m.tick();
    allocations += guard.count();
    ASSERT_TRUE(link::validate(m.rig.master.command()).ok());
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GE(m.rig.master.counters().feedback_messages, 39u);  // 10 Hz for 4 s
  EXPECT_EQ(m.command_wire.counters().lost, 0u);
}

}  // namespace
}  // namespace fictel::master
