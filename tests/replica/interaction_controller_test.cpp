// The IC as a whole on the Panda model: activation from τ = 0, bad input held, online switching
// never steps the torque, bad configuration named.
#include <limits>

#include <gtest/gtest.h>

#include <fictel/config/gains.h>
#include <fictel/replica/interaction_controller.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::replica {
namespace {

struct Fixture {
  robot::MujocoArmModel model{FICTEL_SOURCE_DIR "/models/panda.xml"};
  robot::ArmData data = model.makeData();
  InteractionController ic;
  robot::ArmState state;
  InteractionParams params;
  InteractionSwitches switches;

  Fixture() {
    const auto cfg = config::readInteraction(
        config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"), 1e-3);
    params = cfg.params;
    switches = cfg.initial_switches;
    EXPECT_TRUE(ic.configure(params, model));
    state.q = robot::panda::kHome;
    model.compute(state.q, state.qd, data);
    EXPECT_TRUE(ic.reset(state, data, switches));
  }
  InteractionInput holdInput() {
    InteractionInput in;
    in.x_d = data.sitePose(ic.controlSite());
    in.q_ref = state.q;
    in.switches = switches;
    return in;
  }
};

TEST(InteractionController, StartsFromZeroTorqueAndRampsWithinTheRate) {
  Fixture f;
  InteractionInput in = f.holdInput();
  in.x_d.p.z() -= 0.2;  // a large error right at activation
  InteractionOutput out;
  JointVec last = JointVec::Zero();
  for (int k = 0; k < 200; ++k) {
    f.ic.update(f.state, f.data, in, out);
    for (int i = 0; i < kArmDof; ++i) {
      ASSERT_LE(std::abs(out.tau[i] - last[i]), f.params.shaper.tau_rate_max * 1e-3 + 1e-12);
    }
    last = out.tau;
  }
  EXPECT_GT(last.norm(), 1.0) << "the error should produce torque";
}

TEST(InteractionController, NonFiniteTargetIsRejectedAndThePreviousOneHeld) {
  Fixture f;
  InteractionInput in = f.holdInput();
  InteractionOutput good, bad;
  for (int k = 0; k < 50; ++k) f.ic.update(f.state, f.data, in, good);
  InteractionInput nan_in = in;
  nan_in.x_d.p.x() = std::numeric_limits<double>::quiet_NaN();
  f.ic.update(f.state, f.data, nan_in, bad);
  EXPECT_TRUE(bad.input_rejected);
  EXPECT_TRUE(bad.tau.allFinite());
  EXPECT_NEAR(bad.pose_error.norm(), good.pose_error.norm(), 1e-12);
}

TEST(InteractionController, SwitchingATermOnlineNeverStepsTheTorque) {
  Fixture f;
  f.state.qd << 0.3, -0.2, 0.1, 0.4, -0.3, 0.2, 0.5;  // moving: the dynamics term is non-zero
  f.model.compute(f.state.q, f.state.qd, f.data);
  InteractionInput in = f.holdInput();
  in.x_d.p.x() += 0.03;
  InteractionOutput out;
  for (int k = 0; k < 1000; ++k) f.ic.update(f.state, f.data, in, out);  // settled, ramped in
  JointVec last = out.tau;
  in.switches.dynamics_compensation = false;
  in.switches.postural = false;
  double max_step = 0.0;
  for (int k = 0; k < 1000; ++k) {
    f.ic.update(f.state, f.data, in, out);
    max_step = std::max(max_step, (out.tau - last).cwiseAbs().maxCoeff());
    last = out.tau;
  }
  EXPECT_DOUBLE_EQ(out.w_dynamics, 0.0);
  EXPECT_DOUBLE_EQ(out.w_posture, 0.0);
  // Ramped over switch_ramp_s: the per-cycle change is a small fraction of the term.
  EXPECT_LT(max_step, 0.05);
}

TEST(InteractionController, ConfigureNamesBadFieldsAndUnknownSites) {
  Fixture f;
  InteractionController ic;
  InteractionParams p = f.params;
  p.control_site = "no_such_site";
  Status s = ic.configure(p, f.model);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("interaction.control_site"), std::string::npos) << s.message();
  p = f.params;
  p.nlpd.linear.k0 = -1.0;
  s = ic.configure(p, f.model);
  EXPECT_NE(s.message().find("interaction.nlpd.linear"), std::string::npos) << s.message();
  // Nothing was applied: the controller is still unconfigured and refuses a reset.
  robot::ArmState state;
  state.q = robot::panda::kHome;
  f.model.compute(state.q, state.qd, f.data);
  EXPECT_FALSE(ic.reset(state, f.data, InteractionSwitches{}).ok());
}

TEST(InteractionController, ResetRefusesANonFiniteStateAndCommandsNothingUntilReset) {
  // The contract (docs/contract.md): reset() seeds the references from the measured state, so a
  // NaN there is refused (it used to be replaced by zeros), and update() before a successful
  // reset() commands zero torque.
  Fixture f;
  InteractionController ic;
  ASSERT_TRUE(ic.configure(f.params, f.model).ok());
  robot::ArmState state;
  state.q = robot::panda::kHome;
  f.model.compute(state.q, state.qd, f.data);
  InteractionInput in;
  in.x_d = f.data.sitePose(ic.controlSite());
  in.q_ref = state.q;
  InteractionOutput out;
  out.tau.setConstant(1.0);
  ic.update(state, f.data, in, out);
  EXPECT_FALSE(out.active);
  EXPECT_EQ(out.tau, JointVec::Zero());
  robot::ArmState bad = state;
  bad.q[4] = std::numeric_limits<double>::quiet_NaN();
  const Status s = ic.reset(bad, f.data, InteractionSwitches{});
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("non-finite"), std::string::npos) << s.message();
  ic.update(state, f.data, in, out);
  EXPECT_FALSE(out.active);
  EXPECT_EQ(out.tau, JointVec::Zero());
  ASSERT_TRUE(ic.reset(state, f.data, InteractionSwitches{}).ok());
  ic.update(state, f.data, in, out);
  EXPECT_TRUE(out.active);
}

}  // namespace
}  // namespace fictel::replica
