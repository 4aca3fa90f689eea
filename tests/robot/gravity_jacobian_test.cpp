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
JointMat finiteDifferenceGravityJacobian(const MujocoArmModel& model, ArmData& data,
                                         const JointVec& q) {
  constexpr double h = 1e-6;
  JointMat dg;
  for (int j = 0; j < kArmDof; ++j) {
    JointVec qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    model.compute(qp, JointVec::Zero(), data);
    const JointVec gp = data.gravity();
    model.compute(qm, JointVec::Zero(), data);
    const JointVec gm = data.gravity();
    dg.col(j) = (gp - gm) / (2.0 * h);
  }
  return dg;
}

TEST(GravityJacobian, MatchesCentralFiniteDifferencesOfGravity) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  MujocoArmModel fd_model(pandaModelPath());
  ArmData fd_data = fd_model.makeData();
  std::mt19937 rng(7);
  double worst_rel = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const JointVec q = trial == 0 ? panda::kHome : randomConfiguration(rng);
    model.compute(q, JointVec::Zero(), data);
    JointMat analytic;
    data.gravityJacobian(analytic);
    const JointMat fd = finiteDifferenceGravityJacobian(fd_model, fd_data, q);
    // Relative to the largest entry: single entries can be zero by symmetry.
    const double rel = (analytic - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
    worst_rel = std::max(worst_rel, rel);
    ASSERT_LE(rel, 1e-6) << "trial " << trial << "\nanalytic\n" << analytic << "\nfd\n" << fd;
  }
  std::printf("[ figures  ] worst relative deviation from finite differences: %.2e\n", worst_rel);
}

TEST(GravityJacobian, IsSymmetricAndIndependentOfVelocity) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVec q = randomConfiguration(rng);
    model.compute(q, JointVec::Zero(), data);
    JointMat at_rest;
    data.gravityJacobian(at_rest);
    EXPECT_LE((at_rest - at_rest.transpose()).cwiseAbs().maxCoeff(),
              1e-12 * (1.0 + at_rest.cwiseAbs().maxCoeff()));
    model.compute(q, testing::randomVelocity(rng), data);
    JointMat moving;
    data.gravityJacobian(moving);
    EXPECT_EQ(moving, at_rest);
    // Joint 1 turns about the vertical: gravity does not depend on it.
    EXPECT_LE(at_rest.col(0).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(GravityJacobian, VanishesWithoutGravity) {
  MjModelPtr weightless = loadMjModel(pandaModelPath());
  weightless->opt.gravity[2] = 0.0;
  MujocoArmModel model(*weightless);
  ArmData data = model.makeData();
  model.compute(panda::kHome, JointVec::Zero(), data);
  JointMat dg;
  data.gravityJacobian(dg);
  EXPECT_EQ(dg, JointMat::Zero());
}

TEST(GravityJacobian, DoesNotAllocate) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  model.compute(panda::kHome, JointVec::Zero(), data);
  JointMat dg;
  fictel::testing::AllocationGuard guard;
  for (int i = 0; i < 100; ++i) data.gravityJacobian(dg);
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace fictel::robot
