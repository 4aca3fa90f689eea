// ∂g/∂q of MujocoArmModel: the analytic subtree formula checked against central finite
// differences of gravity() (an independent computation: MuJoCo's RNE), its symmetry (g is the
// gradient of the potential energy) and its real-time contract.
#include <random>

#include <gtest/gtest.h>

#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

#include "alloc_counter.h"
#include "panda_dh.h"

namespace fictel::robot {
namespace {

using testing::pandaModelPath;
using testing::randomConfiguration;

// Central differences of g(q); h = 1e-6 rad puts the truncation error (~h²·g''' ≈ 1e-11 Nm/rad)
// and the rounding error (~ε·|g|/h ≈ 1e-9 Nm/rad) far below the tolerance.
JointMat finiteDifferenceGravityJacobian(MujocoArmModel& model, const JointVec& q) {
  constexpr double h = 1e-6;
  JointMat dg;
  for (int j = 0; j < kArmDof; ++j) {
    JointVec qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    model.update(qp, JointVec::Zero());
    const JointVec gp = model.gravity();
    model.update(qm, JointVec::Zero());
    const JointVec gm = model.gravity();
    dg.col(j) = (gp - gm) / (2.0 * h);
  }
  return dg;
}

TEST(GravityJacobian, MatchesCentralFiniteDifferencesOfGravity) {
  MujocoArmModel model(pandaModelPath());
  MujocoArmModel fd_model(pandaModelPath());
  std::mt19937 rng(7);
  double worst_rel = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const JointVec q = trial == 0 ? panda::kHome : randomConfiguration(rng);
    model.update(q, JointVec::Zero());
    JointMat analytic;
    model.gravityJacobian(analytic);
    const JointMat fd = finiteDifferenceGravityJacobian(fd_model, q);
    // Relative to the largest entry: single entries can be zero by symmetry.
    const double rel = (analytic - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
    worst_rel = std::max(worst_rel, rel);
    ASSERT_LE(rel, 1e-6) << "trial " << trial << "\nanalytic\n" << analytic << "\nfd\n" << fd;
  }
  std::printf("[ figures  ] worst relative deviation from finite differences: %.2e\n", worst_rel);
}

TEST(GravityJacobian, IsSymmetricAndIndependentOfVelocity) {
  MujocoArmModel model(pandaModelPath());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVec q = randomConfiguration(rng);
    model.update(q, JointVec::Zero());
    JointMat at_rest;
    model.gravityJacobian(at_rest);
    EXPECT_LE((at_rest - at_rest.transpose()).cwiseAbs().maxCoeff(),
              1e-12 * (1.0 + at_rest.cwiseAbs().maxCoeff()));
    model.update(q, testing::randomVelocity(rng));
    JointMat moving;
    model.gravityJacobian(moving);
    EXPECT_EQ(moving, at_rest);
    // Joint 1 turns about the vertical: gravity does not depend on it.
    EXPECT_LE(at_rest.col(0).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(GravityJacobian, VanishesWithoutGravity) {
  MjModelPtr weightless = loadMjModel(pandaModelPath());
  weightless->opt.gravity[2] = 0.0;
  MujocoArmModel model(*weightless);
  model.update(panda::kHome, JointVec::Zero());
  JointMat dg;
  model.gravityJacobian(dg);
  EXPECT_EQ(dg, JointMat::Zero());
}

TEST(GravityJacobian, DoesNotAllocate) {
  MujocoArmModel model(pandaModelPath());
  model.update(panda::kHome, JointVec::Zero());
  JointMat dg;
  fictel::testing::AllocationGuard guard;
  for (int i = 0; i < 100; ++i) model.gravityJacobian(dg);
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace fictel::robot
