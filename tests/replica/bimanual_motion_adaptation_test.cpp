// The two-arm MA on the two-arm model (models/two_pandas.xml): what it promises every tick —
// the object in equilibrium, the grasp closed, every limit and contact cone kept — and that its
// QP's answer is the optimum (KKT residuals), while the hands carry the object to its target.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include <fictel/qp/kkt_residuals.h>
#include <fictel/replica/bimanual_motion_adaptation.h>
#include <fictel/replica/motion_adaptation_ik.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::replica {
namespace {

constexpr const char* kTwoPandas = FICTEL_SOURCE_DIR "/models/two_pandas.xml";
constexpr double kHalfWidth = 0.05;  // [m] the object's half width between the hands

// Two Pandas whose hands face each other across an object at (0.5, 0, 0.4): each arm is driven
// there from home by its own one-arm MA, so the grasp configuration is one the MA can reach.
class BimanualTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int h = 0; h < 2; ++h) {
      model_[h] = std::make_unique<robot::MujocoArmModel>(kTwoPandas, h == 0 ? "left_" : "right_");
      data_[h] = std::make_unique<robot::ArmData>(model_[h]->makeData());
      arms_.model[h] = model_[h].get();
      arms_.data[h] = data_[h].get();
    }
    // Left hand's approach axis along −y (towards the right hand), the right's along +y.
    const Status s =
        solveFacingHands(params_.arm, {model_[0].get(), model_[1].get()}, robot::panda::kHome,
                         Vec3(0.5, 0.0, 0.4), kHalfWidth, q_grasp_);
    ASSERT_TRUE(s.ok()) << s.message();
  }

  Status engage(double mass = 0.01) {
    if (Status s = ma_.configure(params_, arms_); !s.ok()) return s;
    return ma_.engage(arms_, q_grasp_[0], q_grasp_[1], {mass, Vec3(0.5, 0.0, 0.4)});
  }

  // Everything the MA promises after a tick, checked from its output and the arms' limits.
  void expectInvariants(const BimanualOutput& out, const std::array<JointVec, 2>& q_before,
                        const std::array<Vec3, 2>& p_before, const Vec3& c_before) {
    // Forces: exact (linear in w). Moments: the equality uses the poses where the tick started,
    // so after it they are off by at most the hands' motion relative to the CoM times the force.
    double bound = 1e-9;
    for (int h = 0; h < 2; ++h) {
      const Vec3 moved = (out.arm[h].x_adapted.p - out.object_pose.p) - (p_before[h] - c_before);
      bound += moved.norm() * out.arm[h].wrench.head<3>().norm() + 1e-9;
    }
    EXPECT_LT(out.equilibrium_residual.head<3>().norm(), 1e-9);
    EXPECT_LE(out.equilibrium_residual.tail<3>().norm(), bound);
    const GraspContactParams& c = params_.contact;
    for (int h = 0; h < 2; ++h) {
      const BimanualArmOutput& a = out.arm[h];
      const robot::JointLimits& lim = model_[h]->limits();
      for (int i = 0; i < kArmDof; ++i) {
        EXPECT_GE(a.q_adapted[i], lim.q_min[i]);
        EXPECT_LE(a.q_adapted[i], lim.q_max[i]);
        EXPECT_LE(std::abs(a.q_adapted[i] - q_before[h][i]),
                  params_.arm.dt * params_.arm.velocity_factor * lim.qd_max[i] + 1e-12);
        EXPECT_LE(std::abs(a.tau_static[i]), params_.arm.torque_factor * lim.tau_max[i] + 1e-6);
      }
      // The contact wrench in the hand's frame, once the squeeze holds it in its cones.
      const Mat3 rt = a.x_adapted.q.toRotationMatrix().transpose();
      const Vec3 f = rt * a.wrench.head<3>(), m = rt * a.wrench.tail<3>();
      // The cones are imposed in the hand's frame where the tick started; the hand turns a
      // little in the tick (µrad while holding), which a tolerance of 0.1 mN covers.
      const double tol = 1e-4;
      EXPECT_GE(f.z(), c.min_normal_force - tol);
      if (c.max_normal_force > 0.0) {
        EXPECT_LE(f.z(), c.max_normal_force + tol);
      }
      if (squeezed_) {
        EXPECT_LE(std::abs(f.x()), c.friction * f.z() + tol);
        EXPECT_LE(std::abs(f.y()), c.friction * f.z() + tol);
        EXPECT_LE(std::abs(m.x()), c.cop_y * f.z() + tol);
        EXPECT_LE(std::abs(m.y()), c.cop_x * f.z() + tol);
        EXPECT_LE(std::abs(m.z()), c.torsion_friction * f.z() + tol);
      }
    }
  }

  // Runs `ticks` ticks towards `target`, checking the invariants after each.
  void run(const math::Pose& target, int ticks, double closing = 0.0) {
    for (int k = 0; k < ticks; ++k) {
      const BimanualOutput& before = ma_.output();
      const std::array<JointVec, 2> q{before.arm[0].q_adapted, before.arm[1].q_adapted};
      const std::array<Vec3, 2> p{before.arm[0].x_adapted.p, before.arm[1].x_adapted.p};
      const Vec3 c = before.object_pose.p;
      const BimanualOutput& out = ma_.update(arms_, target, closing);
      ASSERT_EQ(out.status, MotionAdaptationStatus::ok) << "tick " << k;
      ASSERT_EQ(out.qp_status, qp::SolveStatus::optimal);
      expectInvariants(out, q, p, c);
      if (::testing::Test::HasFailure()) return;
      max_closure_ = std::max(max_closure_, out.closure_error.head<3>().norm());
    }
  }

  BimanualParams params_;
  std::array<std::unique_ptr<robot::MujocoArmModel>, 2> model_;
  std::array<std::unique_ptr<robot::ArmData>, 2> data_;
  ArmPair arms_;
  std::array<JointVec, 2> q_grasp_;
  BimanualMotionAdaptation ma_;
  bool squeezed_ = false;
  double max_closure_ = 0.0;
};

TEST_F(BimanualTest, EngageHoldsTheObjectWithTheLeastNormWrenches) {
  ASSERT_TRUE(engage(0.5).ok());
  const BimanualOutput& out = ma_.output();
  EXPECT_LT(out.equilibrium_residual.norm(), 1e-9);
  EXPECT_LT(out.closure_error.norm(), 1e-12);
  // Symmetric grasp about the CoM: each hand carries half the weight, no moment.
  for (int h = 0; h < 2; ++h) {
    EXPECT_NEAR(out.arm[h].wrench[2], 0.5 * 0.5 * 9.81, 1e-3) << h;
  }
  EXPECT_NEAR((out.object_pose.p - Vec3(0.5, 0.0, 0.4)).norm(), 0.0, 1e-12);
}

TEST_F(BimanualTest, TheTorqueRowsCarryTheDeclaredToolPayload) {
  // A 1.5 kg tool on each flange weighs on the motors: the static torque the torque rows bound
  // is g + τ_payload + Jᵀw, the payload's part as the IC's load compensation computes it.
  LoadParams payload;
  payload.payload_mass = 1.5;
  payload.payload_com_flange = Vec3(0.02, -0.01, 0.08);
  ASSERT_TRUE(ma_.configure(params_, arms_).ok());
  ma_.setPayload(payload);
  ASSERT_TRUE(ma_.engage(arms_, q_grasp_[0], q_grasp_[1], {0.05, Vec3(0.5, 0.0, 0.4)}).ok());
  for (int h = 0; h < 2; ++h) {
    robot::ArmData data = model_[h]->makeData();
    model_[h]->compute(q_grasp_[h], JointVec::Zero(), data);
    Jacobian jac, jac_flange;
    data.siteJacobian(model_[h]->siteId(params_.arm.control_site), jac);
    const int flange = model_[h]->siteId(params_.arm.flange_site);
    data.siteJacobian(flange, jac_flange);
    const JointVec by_payload = loadCompensationTorque(payload, data, flange, jac_flange);
    ASSERT_GT(by_payload.norm(), 1.0);
    const JointVec expected =
        data.gravity() + by_payload + jac.transpose() * ma_.output().arm[h].wrench;
    EXPECT_LT((ma_.output().arm[h].tau_static - expected).norm(), 1e-9) << "arm " << h;
  }
}

TEST_F(BimanualTest, HoldingStillBuildsTheSqueezeIntoTheFrictionCones) {
  ASSERT_TRUE(engage(0.01).ok());
  const math::Pose start = ma_.output().object_pose;
  run(start, 300);
  ASSERT_FALSE(HasFailure());
  // The squeeze reached its target (the weight is 0.1 N: the cone needs 0.12 N).
  for (int h = 0; h < 2; ++h) {
    const BimanualArmOutput& a = ma_.output().arm[h];
    const Vec3 n = a.x_adapted.q * Vec3::UnitZ();
    EXPECT_NEAR(n.dot(a.wrench.head<3>()), params_.contact.squeeze_force, 0.05) << h;
  }
  squeezed_ = true;
  run(start, 200);
  EXPECT_LT(max_closure_, 1e-4);
  EXPECT_LT(math::poseError(start, ma_.output().object_pose).head<3>().norm(), 1e-4);
}

TEST_F(BimanualTest, CarriesTheObjectToItsTargetWithTheGraspClosed) {
  ASSERT_TRUE(engage(0.01).ok());
  const math::Pose start = ma_.output().object_pose;
  run(start, 300);  // squeeze first
  squeezed_ = true;
  math::Pose target = start;
  target.p += Vec3(0.04, 0.02, 0.05);
  target.q = Quat(Eigen::AngleAxisd(0.25, Vec3::UnitZ()));
  run(target, 4000);
  ASSERT_FALSE(HasFailure());
  const Vec6 e = math::poseError(target, ma_.output().object_pose);
  EXPECT_LT(e.head<3>().norm(), 1e-3);
  EXPECT_LT(e.tail<3>().norm(), 1e-2);
  // The hands kept their grasp while the object moved 7 cm and turned 14°.
  EXPECT_LT(max_closure_, 5e-4);
}

// The tools' speed bound (safety.max_tool_speed_m_s) shortens both arms' steps by one factor: no
// hand moves faster than it, the grasp stays closed as tightly as unbounded, the object gets there.
TEST_F(BimanualTest, TheToolSpeedBoundSlowsBothHandsAlikeAndKeepsTheGrasp) {
  params_.arm.envelope.max_speed = 0.03;
  ASSERT_TRUE(engage(0.01).ok());
  const math::Pose start = ma_.output().object_pose;
  run(start, 300);
  squeezed_ = true;
  math::Pose target = start;
  target.p += Vec3(0.04, 0.02, 0.05);
  target.q = Quat(Eigen::AngleAxisd(0.25, Vec3::UnitZ()));
  double v_max = 0.0;
  int bound = 0;
  for (int k = 0; k < 4000; ++k) {
    const std::array<Vec3, 2> p{ma_.output().arm[0].x_adapted.p, ma_.output().arm[1].x_adapted.p};
    run(target, 1);
    ASSERT_FALSE(HasFailure()) << "tick " << k;
    for (int h = 0; h < 2; ++h) {
      v_max = std::max(v_max, (ma_.output().arm[h].x_adapted.p - p[h]).norm() / params_.arm.dt);
      EXPECT_EQ(ma_.output().arm[h].active.tool_speed, ma_.output().arm[0].active.tool_speed);
    }
    bound += ma_.output().arm[0].active.tool_speed;
  }
  std::printf("fastest hand %.5f m/s, the bound on %d ticks\n", v_max, bound);
  EXPECT_LE(v_max, params_.arm.envelope.max_speed * 1.002);
  EXPECT_GT(bound, 1000);  // 7 cm at 3 cm/s: more than 2 s of bound ticks
  const Vec6 e = math::poseError(target, ma_.output().object_pose);
  EXPECT_LT(e.head<3>().norm(), 1e-3);
  EXPECT_LT(e.tail<3>().norm(), 1e-2);
  EXPECT_LT(max_closure_, 5e-4);
}

TEST_F(BimanualTest, ClosingTheGraspBringsTheHandsCloserAndKeepsTheObjectWhereItIs) {
  ASSERT_TRUE(engage(0.01).ok());
  const math::Pose start = ma_.output().object_pose;
  const double apart = ma_.grasp().p.norm();
  run(start, 300);
  squeezed_ = true;
  // Ramped in as the squeeze loop would (5 mm/s), then held.
  for (int k = 1; k <= 800 && !HasFailure(); ++k) run(start, 1, 0.004 * std::min(1.0, k / 800.0));
  run(start, 1500, 0.004);
  ASSERT_FALSE(HasFailure());
  const BimanualOutput& o = ma_.output();
  EXPECT_NEAR(ma_.closing(), 0.004, 1e-15);
  EXPECT_NEAR((o.arm[1].x_adapted.p - o.arm[0].x_adapted.p).norm(), apart - 0.004, 1e-4);
  EXPECT_LT((o.object_pose.p - start.p).norm(), 1e-4);  // the object stayed between them
  EXPECT_LT(o.closure_error.head<3>().norm(), 1e-4);    // against the closed grasp
  // Opened again: exactly the grasp taken.
  run(start, 1, 0.0);
  EXPECT_NEAR(ma_.grasp().p.norm(), apart, 1e-15);
}

TEST_F(BimanualTest, AFragileObjectIsNeverSqueezedPastItsLimit) {
  params_.contact.squeeze_force = 3.0;  // the operator asks for more than the object takes
  params_.contact.max_normal_force = 2.0;
  ASSERT_TRUE(engage(0.002).ok());
  run(ma_.output().object_pose, 800);
  for (int h = 0; h < 2; ++h) {
    const BimanualArmOutput& a = ma_.output().arm[h];
    EXPECT_NEAR((a.x_adapted.q * Vec3::UnitZ()).dot(a.wrench.head<3>()), 2.0, 1e-6);
  }
}

TEST_F(BimanualTest, AHeavyObjectRaisesTheSqueezeTheFrictionNeeds) {
  // 1 kg between two hands with μ = 0.4 needs f_z ≥ m·g / (2μ) = 12.3 N per hand, more than the
  // 1 N asked for: the cones, not the cost, set the squeeze.
  ASSERT_TRUE(engage(1.0).ok());
  run(ma_.output().object_pose, 1500);
  ASSERT_FALSE(HasFailure());
  squeezed_ = true;
  run(ma_.output().object_pose, 100);
  for (int h = 0; h < 2; ++h) {
    const BimanualArmOutput& a = ma_.output().arm[h];
    // (The grasp poses are reached to 1 mrad, so the normals are horizontal to that much and
    // the split of the weight even to 0.1 %.)
    EXPECT_GE((a.x_adapted.q * Vec3::UnitZ()).dot(a.wrench.head<3>()),
              0.999 * 1.0 * 9.81 / (2 * params_.contact.friction));
  }
}

TEST_F(BimanualTest, EachTicksStepIsTheQpsOptimum) {
  ASSERT_TRUE(engage(0.2).ok());
  math::Pose target = ma_.output().object_pose;
  target.p.z() += 0.03;
  Eigen::VectorXd scratch(BimanualMotionAdaptation::kVars);
  for (int k = 0; k < 400; ++k) {
    ma_.update(arms_, target);
    ASSERT_EQ(ma_.output().qp_status, qp::SolveStatus::optimal);
    if (k % 37 != 0) continue;
    // The solver's primal-dual pair, re-checked from scratch against the problem it was given.
    Eigen::VectorXd x(BimanualMotionAdaptation::kVars);
    qp::SolveReport report;
    qp::DenseQpSolver check;
    ASSERT_TRUE(check
                    .configure(BimanualMotionAdaptation::kVars, BimanualMotionAdaptation::kEq,
                               BimanualMotionAdaptation::kRows)
                    .ok());
    ASSERT_EQ(check.solve(ma_.problem(), x, report), qp::SolveStatus::optimal);
    const qp::KktResiduals r = qp::computeKktResiduals(
        ma_.problem(), x, check.dualEq(), check.dualIneq(), check.dualBounds(), scratch);
    EXPECT_LT(r.stationarity, 1e-8) << k;
    EXPECT_LT(r.primal_feasibility, 1e-9) << k;
    EXPECT_LT(r.dual_feasibility, 1e-9) << k;
    EXPECT_LT(r.complementarity, 1e-8) << k;
    // The MA solves the QP with its equalities eliminated: the same minimiser.
    EXPECT_LT((ma_.step() - x).cwiseAbs().maxCoeff(), 1e-9) << k;
  }
}

TEST_F(BimanualTest, BothClosureBasesTakeTheSameStepsWhileTheBoundsBind) {
  // The closed-form basis hands the left arm's bounds to the solver as variable bounds and keeps
  // the right arm's as rows; the orthonormal one has them all as rows. Same QP, same optimum.
  ASSERT_TRUE(engage(0.2).ok());
  BimanualParams orthonormal = params_;
  orthonormal.closed_form_basis = false;
  std::array<robot::ArmData, 2> own{model_[0]->makeData(), model_[1]->makeData()};
  const ArmPair other_arms{{model_[0].get(), model_[1].get()}, {&own[0], &own[1]}};
  BimanualMotionAdaptation other;
  ASSERT_TRUE(other.configure(orthonormal, other_arms).ok());
  ASSERT_TRUE(other.engage(other_arms, q_grasp_[0], q_grasp_[1], {0.2, Vec3(0.5, 0.0, 0.4)}).ok());
  math::Pose target = ma_.output().object_pose;
  target.p += Vec3(0.0, 0.2, 0.3);  // far: the joint speed bounds bind on both arms
  target.q = Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ())) * target.q;
  int binding_left = 0, binding_right = 0;
  for (int k = 0; k < 300; ++k) {
    ma_.update(arms_, target);
    other.update(other_arms, target);
    ASSERT_EQ(ma_.output().qp_status, qp::SolveStatus::optimal) << k;
    ASSERT_EQ(other.output().qp_status, qp::SolveStatus::optimal) << k;
    ASSERT_TRUE(ma_.closedFormBasis()) << k;
    ASSERT_FALSE(other.closedFormBasis()) << k;
    EXPECT_EQ(ma_.reducedProblem().numIneq(), BimanualMotionAdaptation::kClosedFormRows);
    EXPECT_EQ(other.reducedProblem().numIneq(), BimanualMotionAdaptation::kReducedRows);
    const double scale = 1.0 + other.step().cwiseAbs().maxCoeff();
    ASSERT_LT((ma_.step() - other.step()).cwiseAbs().maxCoeff(), 1e-8 * scale) << k;
    for (int h = 0; h < 2; ++h) {
      const MotionAdaptationActiveSet& a = ma_.output().arm[h].active;
      const MotionAdaptationActiveSet& b = other.output().arm[h].active;
      // A bound met to rounding may be active in one and not the other; the steps agree anyway.
      if (a.velocity == b.velocity && a.joint_limit == b.joint_limit) {
        ((h == 0) ? binding_left : binding_right) += (a.velocity | a.joint_limit) != 0;
      }
    }
  }
  // The property was checked where it matters: with bounds active on each arm.
  EXPECT_GT(binding_left, 20);
  EXPECT_GT(binding_right, 20);
}

TEST_F(BimanualTest, ABadTargetIsRejectedAndTheLastOneKept) {
  ASSERT_TRUE(engage(0.01).ok());
  const math::Pose start = ma_.output().object_pose;
  math::Pose bad = start;
  bad.p.x() = std::nan("");
  run(start, 50);
  const BimanualOutput& out = ma_.update(arms_, bad);
  EXPECT_TRUE(out.target_rejected);
  EXPECT_EQ(out.status, MotionAdaptationStatus::ok);
  EXPECT_LT((out.object_pose.p - start.p).norm(), 1e-4);
}

TEST_F(BimanualTest, ConfigureAndEngageNameWhatIsWrong) {
  BimanualParams bad = params_;
  bad.contact.friction = 0.0;
  Status s = ma_.configure(bad, arms_);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("bimanual.contact.friction"), std::string::npos) << s.message();
  bad = params_;
  bad.wrench_rate_force = std::nan("");
  s = ma_.configure(bad, arms_);
  EXPECT_NE(s.message().find("bimanual.wrench_rate_force"), std::string::npos) << s.message();
  bad = params_;
  bad.arm.control_site = "nowhere";
  s = ma_.configure(bad, arms_);
  EXPECT_NE(s.message().find("nowhere"), std::string::npos) << s.message();

  EXPECT_FALSE(ma_.engage(arms_, q_grasp_[0], q_grasp_[1], {0.1, Vec3::Zero()}).ok());
  ASSERT_TRUE(ma_.configure(params_, arms_).ok());
  JointVec nan_q = q_grasp_[0];
  nan_q[2] = std::nan("");
  EXPECT_FALSE(ma_.engage(arms_, nan_q, q_grasp_[1], {0.1, Vec3::Zero()}).ok());
  s = ma_.engage(arms_, q_grasp_[0], q_grasp_[1], {-1.0, Vec3::Zero()});
  EXPECT_NE(s.message().find("bimanual.object.mass"), std::string::npos) << s.message();
  EXPECT_FALSE(ma_.engaged());
  EXPECT_EQ(ma_.update(arms_, math::Pose{}).status, MotionAdaptationStatus::not_reset);
}

TEST(WrenchTorqueJacobian, MatchesFiniteDifferencesAndThePointForcePart) {
  robot::MujocoArmModel model(kTwoPandas, "left_");
  robot::ArmData data = model.makeData();
  const int site = model.siteId("ee");
  ASSERT_GE(site, 0);
  const JointVec q = robot::panda::kHome + 0.3 * JointVec::Ones();
  const Vec3 m(0.7, -1.3, 2.1);
  const Vec3 f(3.0, 1.0, -2.0);
  Jacobian jac;
  model.compute(q, JointVec::Zero(), data);
  data.siteJacobian(site, jac);
  Vec6 w;
  w << f, m;
  const JointMat analytic = wrenchTorqueJacobian(jac, w);
  Vec6 force_only;
  force_only << f, Vec3::Zero();
  EXPECT_LT((wrenchTorqueJacobian(jac, force_only) - pointForceTorqueJacobian(jac, f)).norm(),
            1e-12 * (1.0 + analytic.norm()));
  const double h = 1e-6;
  for (int j = 0; j < kArmDof; ++j) {
    JointVec qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    Jacobian jp, jm;
    model.compute(qp, JointVec::Zero(), data);
    data.siteJacobian(site, jp);
    model.compute(qm, JointVec::Zero(), data);
    data.siteJacobian(site, jm);
    const JointVec numeric = (jp.transpose() * w - jm.transpose() * w) / (2 * h);
    for (int k = 0; k < kArmDof; ++k) EXPECT_NEAR(analytic(k, j), numeric[k], 1e-6) << k << j;
  }
}

}  // namespace
}  // namespace fictel::replica
