// ArmController (MA → IC) wiring, with the gains of configs/gains.yaml: the IC tracks the MA's
// adapted state when the MA is on and the raw command when it is off (each cross-checked against
// a separately composed MA + IC), a failing MA leaves the IC on the last feasible state, and bad
// set-ups are named.
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <fictel/config/gains.h>
#include <fictel/replica/arm_controller.h>

#include "motion_adaptation_test_support.h"

namespace fictel::replica {
namespace {

using test::pandaPath;

ArmControllerParams gains(bool ma_enabled = true) {
  ArmControllerParams p;
  p.ic = config::readInteraction(config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"),
                                 1e-3)
             .params;
  p.ma_enabled = ma_enabled;
  return p;
}

InteractionSwitches switchesFromGains() {
  return config::readInteraction(config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"),
                                 1e-3)
      .initial_switches;
}

robot::ArmState homeState() {
  robot::ArmState s;
  s.q = robot::panda::kHome;
  return s;
}

// A measured state that drifts a little each tick, so the IC model is evaluated off the MA's q.
robot::ArmState driftingState(int k) {
  robot::ArmState s = homeState();
  s.q[0] = 0.02 * std::sin(0.003 * k);
  s.qd[0] = 0.06 * std::cos(0.003 * k);
  s.time = 1e-3 * k;
  return s;
}

std::string configureError(const ArmControllerParams& p) {
  const robot::MujocoArmModel model(pandaPath());
  ArmController c(model);
  return c.configure(p).message();
}

TEST(ArmController, BadSetUpsAreNamed) {
  EXPECT_EQ(configureError(gains()), "");
  ArmControllerParams p = gains();
  p.ic.nlpd.damping_linear = -1.0;
  EXPECT_NE(configureError(p).find("interaction.nlpd"), std::string::npos) << configureError(p);
  p = gains();
  p.ma.step_weight = 0.0;
  EXPECT_NE(configureError(p).find("motion_adaptation.step_weight"), std::string::npos);
  p = gains();
  p.ma.control_site = "tool_mount";
  EXPECT_NE(configureError(p).find("motion_adaptation.control_site"), std::string::npos);
  p = gains();
  p.ma.flange_site = "ft_sensor";
  EXPECT_NE(configureError(p).find("motion_adaptation.flange_site"), std::string::npos);
  p = gains();
  p.ma.dt = 2e-3;
  EXPECT_NE(configureError(p).find("motion_adaptation.dt"), std::string::npos);
}

TEST(ArmController, RejectsANonFiniteResetAndCommandsNothingUntilReset) {
  const robot::MujocoArmModel model(pandaPath());
  ArmController c(model);
  EXPECT_TRUE(c.configure(gains()));
  ArmCommand cmd;
  ArmControllerOutput out;
  robot::ArmState s = homeState();
  s.qd[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(c.reset(s, switchesFromGains()));
  EXPECT_EQ(c.update(homeState(), cmd, out), JointVec::Zero());
  ASSERT_TRUE(c.reset(homeState(), switchesFromGains()));
  cmd.x_d = c.startPose();
  cmd.switches = switchesFromGains();
  c.update(homeState(), cmd, out);
  EXPECT_TRUE(out.tau.allFinite());
}

// MA on: the IC is fed exactly the MA's adapted pose, twist and posture, and the torque equals
// that of an MA and an IC composed by hand on their own models.
TEST(ArmController, WithMaTheIcTracksTheAdaptedState) {
  const ArmControllerParams params = gains(true);
  const robot::MujocoArmModel model(pandaPath());
  ArmController c(model);
  EXPECT_TRUE(c.configure(params));
  const robot::MujocoArmModel ref_model(pandaPath());
  robot::ArmData ref_ma_data = ref_model.makeData(), ref_ic_data = ref_model.makeData();
  MotionAdaptation ref_ma;
  EXPECT_TRUE(ref_ma.configure(params.ma, ref_model.limits(), ref_model));
  InteractionController ref_ic;
  EXPECT_TRUE(ref_ic.configure(params.ic, ref_model));

  const InteractionSwitches sw = switchesFromGains();
  ASSERT_TRUE(c.reset(homeState(), sw));
  ASSERT_TRUE(ref_ma.reset(ref_model, ref_ma_data, homeState().q));
  ref_model.compute(homeState().q, homeState().qd, ref_ic_data);
  EXPECT_TRUE(ref_ic.reset(homeState(), ref_ic_data, sw));

  ArmCommand cmd;
  cmd.switches = sw;
  cmd.x_d = c.startPose();
  cmd.x_d.p += Vec3(0.1, -0.05, 0.0);  // a 11 cm jump of the command
  cmd.twist_d << 9, 9, 9, 9, 9, 9;     // ignored with the MA on
  ArmControllerOutput out;
  InteractionOutput ref_out;
  const robot::MujocoArmModel check(pandaPath());
  robot::ArmData check_data = check.makeData();
  const int ee = check.siteId(params.ic.control_site);
  for (int k = 0; k < 300; ++k) {
    const robot::ArmState s = driftingState(k);
    check.compute(c.ma().output().q_adapted, JointVec::Zero(), check_data);  // the step's start
    Jacobian jac;
    check_data.siteJacobian(ee, jac);
    c.update(s, cmd, out);
    ASSERT_LE((out.ic_input.twist_d - jac * out.ma.qd_adapted).cwiseAbs().maxCoeff(), 1e-12);
    const MotionAdaptationOutput& ma =
        ref_ma.update(ref_model, ref_ma_data, cmd.x_d, &params.ic.load);
    InteractionInput in;
    in.x_d = ma.x_adapted;
    in.twist_d = ma.twist_adapted;
    in.q_ref = ma.q_adapted;
    in.switches = sw;
    ref_model.compute(s.q, s.qd, ref_ic_data);
    ref_ic.update(s, ref_ic_data, in, ref_out);

    ASSERT_EQ(out.ma.status, MotionAdaptationStatus::ok);
    ASSERT_EQ(out.ic_input.x_d.p, out.ma.x_adapted.p);
    ASSERT_EQ(out.ic_input.q_ref, out.ma.q_adapted);
    ASSERT_EQ(out.ic_input.twist_d, out.ma.twist_adapted);
    ASSERT_EQ(out.ma.q_adapted, ma.q_adapted) << "tick " << k;
    ASSERT_EQ(out.tau, ref_out.tau) << "tick " << k;
  }
  // The adapted pose reached the command.
  EXPECT_LT((out.ma.x_adapted.p - cmd.x_d.p).norm(), 2e-3);
}

// MA off: the command goes straight through, with the reset posture as the IC's q_ref.
TEST(ArmController, WithoutMaTheCommandPassesStraightThrough) {
  const ArmControllerParams params = gains(false);
  const robot::MujocoArmModel model(pandaPath());
  ArmController c(model);
  EXPECT_TRUE(c.configure(params));
  const robot::MujocoArmModel ref_model(pandaPath());
  robot::ArmData ref_data = ref_model.makeData();
  InteractionController ref_ic;
  EXPECT_TRUE(ref_ic.configure(params.ic, ref_model));
  const InteractionSwitches sw = switchesFromGains();
  ASSERT_TRUE(c.reset(homeState(), sw));
  ref_model.compute(homeState().q, homeState().qd, ref_data);
  EXPECT_TRUE(ref_ic.reset(homeState(), ref_data, sw));
  std::mt19937 rng(4);
  ArmControllerOutput out;
  InteractionOutput ref_out;
  for (int k = 0; k < 200; ++k) {
    ArmCommand cmd;
    cmd.switches = sw;
    cmd.x_d = test::randomNearbyPose(rng, c.startPose(), 0.02, 0.05);
    cmd.twist_d = 0.01 * Vec6::Random();
    const robot::ArmState s = driftingState(k);
    c.update(s, cmd, out);
    InteractionInput in;
    in.x_d = cmd.x_d;
    in.twist_d = cmd.twist_d;
    in.q_ref = homeState().q;
    in.switches = sw;
    ref_model.compute(s.q, s.qd, ref_data);
    ref_ic.update(s, ref_data, in, ref_out);
    ASSERT_EQ(out.ic_input.x_d.p, cmd.x_d.p);
    ASSERT_EQ(out.ic_input.twist_d, cmd.twist_d);
    ASSERT_EQ(out.ic_input.q_ref, homeState().q);
    ASSERT_EQ(out.tau, ref_out.tau);
  }
}

// The model breaks (NaN ∂g/∂q, which only the MA reads): the MA reports qp_failed every tick and
// the IC keeps the last feasible adapted pose with zero feed-forward twist; the MA recovers when
// the model does.
TEST(ArmController, AFailingMaLeavesTheIcOnTheLastFeasibleState) {
  test::CorruptibleModel model(pandaPath());
  ArmController c(model);
  EXPECT_TRUE(c.configure(gains(true)));
  const InteractionSwitches sw = switchesFromGains();
  ASSERT_TRUE(c.reset(homeState(), sw));
  ArmCommand cmd;
  cmd.switches = sw;
  cmd.x_d = c.startPose();
  cmd.x_d.p.z() -= 0.05;
  ArmControllerOutput out;
  for (int k = 0; k < 10; ++k) c.update(driftingState(k), cmd, out);
  ASSERT_EQ(out.ma.status, MotionAdaptationStatus::ok);
  const math::Pose last_feasible = out.ma.x_adapted;
  const JointVec q_feasible = out.ma.q_adapted;
  model.corrupt = true;
  for (int k = 10; k < 60; ++k) {
    c.update(driftingState(k), cmd, out);
    ASSERT_EQ(out.ma.status, MotionAdaptationStatus::qp_failed);
    ASSERT_EQ(out.ma.failures, k - 9);
    ASSERT_EQ(out.ic_input.x_d.p, last_feasible.p);
    ASSERT_EQ(out.ic_input.q_ref, q_feasible);
    ASSERT_EQ(out.ic_input.twist_d, Vec6::Zero());
    ASSERT_TRUE(out.tau.allFinite());
  }
  model.corrupt = false;
  c.update(driftingState(60), cmd, out);
  EXPECT_EQ(out.ma.status, MotionAdaptationStatus::ok);
  EXPECT_NE(out.ic_input.x_d.p, last_feasible.p);
}

}  // namespace
}  // namespace fictel::replica
