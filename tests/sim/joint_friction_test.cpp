#include <random>

#include <gtest/gtest.h>

#include <fictel/sim/joint_friction.h>

namespace fictel::sim {
namespace {

TEST(SigmoidFriction, ZeroAtRestOpposesMotionAndSaturates) {
  const SigmoidFriction f = SigmoidFriction::pandaGaz();
  EXPECT_EQ(f.torque(JointVec::Zero()), JointVec::Zero());
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 0; n < 2000; ++n) {
    JointVec qd;
    for (int i = 0; i < kArmDof; ++i) qd[i] = u(rng);
    const JointVec tau = f.torque(qd);
    const JointVec faster = f.torque(qd + JointVec::Constant(1e-3));
    for (int i = 0; i < kArmDof; ++i) {
      EXPECT_GE(tau[i] * qd[i], 0.0);  // same sign as q̇: −τ_f dissipates
      EXPECT_GE(faster[i], tau[i]);    // increasing in q̇ (flat only where it has saturated)
      if (std::abs(qd[i]) < 0.3) {
        EXPECT_GT(faster[i], tau[i]);
      }
      EXPECT_LT(std::abs(tau[i]), f.phi1[i]);  // bounded by the saturation level
    }
  }
}

TEST(SigmoidFriction, MatchesTheGazFormulaAtKnownPoints) {
  // Large |q̇|: τ_f → φ1 − φ1/(1+e^{−φ2φ3}) (forward) and −φ1/(1+e^{−φ2φ3}) (backward).
  const SigmoidFriction f = SigmoidFriction::pandaGaz();
  const JointVec fwd = f.torque(JointVec::Constant(50.0));
  const JointVec bwd = f.torque(JointVec::Constant(-50.0));
  for (int i = 0; i < kArmDof; ++i) {
    const double offset = f.phi1[i] / (1.0 + std::exp(-f.phi2[i] * f.phi3[i]));
    EXPECT_NEAR(fwd[i], f.phi1[i] - offset, 1e-12);
    EXPECT_NEAR(bwd[i], -offset, 1e-12);
  }
  EXPECT_NEAR(f.phi1[3], 1.279, 0.0);
  EXPECT_NEAR(f.phi2[5], 17.13, 0.0);
  EXPECT_NEAR(f.phi3[2], -0.0461, 0.0);
}

TEST(SigmoidFriction, ValidateNamesTheBadField) {
  SigmoidFriction f = SigmoidFriction::pandaGaz();
  EXPECT_EQ(f.validate(), "");
  f.phi1[2] = std::nan("");
  EXPECT_EQ(f.validate(), "phi1[2] must be finite and >= 0");
}

}  // namespace
}  // namespace fictel::sim
