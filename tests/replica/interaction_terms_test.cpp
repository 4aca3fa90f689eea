// Unit properties of the IC's building blocks: the torque shaper, term switches, the postural
// null-space projection, load compensation and the joint-speed guard.
#include <limits>
#include <random>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <fictel/fic/term_switch.h>
#include <fictel/replica/joint_limit_guard.h>
#include <fictel/replica/joint_speed_guard.h>
#include <fictel/replica/load_compensation.h>
#include <fictel/replica/postural_pd.h>
#include <fictel/replica/torque_shaper.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::replica {
namespace {

TorqueShaper makeShaper() {
  TorqueShaperParams p;
  p.tau_max = robot::panda::kTauMax;
  p.tau_rate_max = 950.0;
  TorqueShaper s;
  EXPECT_TRUE(s.configure(p).ok());
  s.reset();
  return s;
}

TEST(TorqueShaper, NeverExceedsLimitsOrRateWhateverTheInput) {
  TorqueShaper s = makeShaper();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-300.0, 300.0);
  JointVec last = JointVec::Zero();
  TorqueShaperStatus st;
  for (int k = 0; k < 20000; ++k) {
    JointVec want;
    for (int i = 0; i < kArmDof; ++i) want[i] = u(rng);
    if (k % 97 == 0) want[k % 7] = std::numeric_limits<double>::quiet_NaN();
    const JointVec tau = s.update(want, st);
    ASSERT_TRUE(tau.allFinite());
    for (int i = 0; i < kArmDof; ++i) {
      ASSERT_LE(std::abs(tau[i]), robot::panda::kTauMax[i]);
      ASSERT_LE(std::abs(tau[i] - last[i]), 0.95 + 1e-12);
    }
    if (k % 97 == 0) {
      EXPECT_TRUE(st.non_finite);
      EXPECT_EQ(tau, last) << "a NaN command keeps the previous torque";
    }
    last = tau;
  }
}

TEST(TorqueShaper, PassesFeasibleCommandsUnchangedAndStartsFromZero) {
  TorqueShaper s = makeShaper();
  TorqueShaperStatus st;
  const JointVec small = JointVec::Constant(0.5);
  EXPECT_EQ(s.update(small, st), small);
  EXPECT_FALSE(st.rate_limited || st.saturated);
  TorqueShaper fresh = makeShaper();
  EXPECT_NEAR(fresh.update(JointVec::Constant(10.0), st)[0], 0.95, 1e-12);
  EXPECT_TRUE(st.rate_limited);
}

TEST(TorqueShaper, RejectsBadParametersByName) {
  TorqueShaperParams p;
  p.tau_rate_max = -1.0;
  EXPECT_NE(p.validate("torque").find("torque.rate_max"), std::string::npos);
  p = {};
  p.tau_max[3] = std::numeric_limits<double>::infinity();
  EXPECT_NE(p.validate("torque").find("torque.max[3]"), std::string::npos);
}

TEST(TermSwitch, RampsMonotonicallyWithinTheRampTime) {
  fic::TermSwitch sw;
  sw.configure(0.5, 1e-3);
  sw.reset(false);
  sw.request(true);
  double last = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double w = sw.update();
    ASSERT_GE(w, last);
    ASSERT_LE(w - last, 1e-3 / 0.5 + 1e-15);
    last = w;
  }
  EXPECT_DOUBLE_EQ(last, 1.0);
  sw.request(false);
  for (int k = 0; k < 500; ++k) sw.update();
  EXPECT_DOUBLE_EQ(sw.weight(), 0.0);
}

// A random 6×7 Jacobian and SPD mass matrix stand in for the arm.
void randomArm(std::mt19937& rng, Jacobian& j, JointMat& m) {
  std::normal_distribution<double> n(0.0, 1.0);
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 7; ++c) j(r, c) = n(rng);
  }
  JointMat a;
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 7; ++c) a(r, c) = n(rng);
  }
  m = a * a.transpose() + 0.5 * JointMat::Identity();
}

TEST(PosturalPd, DoesNotAccelerateTheTaskSpace) {
  // Dynamically consistent: J M⁻¹ τ_post = 0, i.e. no end-effector acceleration from posture
  // (exactly without the singularity regularisation, which leaks a fraction λ/σ_min).
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  PosturalParams p;
  p.singular_damping = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    Jacobian j;
    JointMat m;
    randomArm(rng, j, m);
    JointVec q, qd, qref;
    for (int i = 0; i < 7; ++i) {
      q[i] = n(rng);
      qd[i] = n(rng);
      qref[i] = n(rng);
    }
    const JointVec tau = posturalTorque(p, q, qd, qref, j, m);
    const Vec6 task_acc = j * m.llt().solve(tau);
    EXPECT_LT(task_acc.norm(), 1e-9 * (1.0 + tau.norm())) << trial;
    EXPECT_GT(tau.norm(), 0.0);
  }
}

TEST(PosturalPd, DampingDissipatesInTheNullSpace) {
  // With zero stiffness, q̇ᵀτ ≤ 0 for null-space motion (the projected damper takes energy out).
  std::mt19937 rng(9);
  PosturalParams p;
  p.stiffness.setZero();
  for (int trial = 0; trial < 200; ++trial) {
    Jacobian j;
    JointMat m;
    randomArm(rng, j, m);
    // A joint velocity in the null space of J.
    Eigen::FullPivLU<Jacobian> lu(j);
    const JointVec qd = lu.kernel().col(0);
    const JointVec tau = posturalTorque(p, JointVec::Zero(), qd, JointVec::Zero(), j, m);
    EXPECT_LE(qd.dot(tau), 1e-9) << trial;
  }
}

TEST(JointSpeedGuard, IsZeroAtNormalSpeedAndOnlyDissipates) {
  JointSpeedGuardParams p;
  p.qd_max = robot::panda::kQdMax;
  p.tau_max = robot::panda::kTauMax;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 5000; ++k) {
    JointVec qd;
    for (int i = 0; i < 7; ++i) qd[i] = u(rng);
    const JointVec tau = jointSpeedGuardTorque(p, qd);
    for (int i = 0; i < 7; ++i) {
      ASSERT_LE(tau[i] * qd[i], 0.0);
      ASSERT_LE(std::abs(tau[i]), p.tau_max[i]);
      if (std::abs(qd[i]) <= p.onset_ratio * p.qd_max[i]) {
        ASSERT_EQ(tau[i], 0.0);
      }
      if (std::abs(qd[i]) >= p.full_ratio * p.qd_max[i]) {
        ASSERT_DOUBLE_EQ(std::abs(tau[i]), p.tau_max[i]);
      }
    }
  }
  p.onset_ratio = 0.9;
  EXPECT_NE(p.validate("g").find("g.onset_ratio"), std::string::npos);
}

TEST(LoadCompensation, PointJacobianMatchesRigidMotion) {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  Jacobian j;
  JointMat m;
  randomArm(rng, j, m);
  const Vec3 r(0.1, -0.2, 0.05);
  const Jacobian jp = pointJacobian(j, r);
  JointVec qd;
  for (int i = 0; i < 7; ++i) qd[i] = n(rng);
  const Vec6 site = j * qd;
  const Vec3 v_point = site.head<3>() + site.tail<3>().cross(r);
  EXPECT_NEAR((jp.topRows<3>() * qd - v_point).norm(), 0.0, 1e-12);
  EXPECT_EQ(jp.bottomRows<3>(), j.bottomRows<3>());
}

TEST(LoadCompensation, RejectsNegativeMass) {
  LoadParams p;
  p.payload_mass = -1.0;
  EXPECT_NE(p.validate("load").find("load.payload_mass"), std::string::npos);
}

}  // namespace
}  // namespace fictel::replica

namespace fictel::replica {
namespace {

TEST(JointLimitGuard, PushesAwayOnlyInsideTheZoneAndItsDamperOnlyDissipates) {
  JointLimitGuardParams p;
  p.q_min = robot::panda::kQMin;
  p.q_max = robot::panda::kQMax;
  p.tau_max = robot::panda::kTauMax;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0), v(-2.0, 2.0);
  for (int k = 0; k < 5000; ++k) {
    JointVec q, qd;
    for (int i = 0; i < 7; ++i) {
      // Half of the samples within 0.1 rad of a limit.
      const double f = u(rng);
      q[i] = f < 0.25  ? p.q_min[i] + 0.1 * u(rng)
             : f < 0.5 ? p.q_max[i] - 0.1 * u(rng)
                       : p.q_min[i] + (p.q_max[i] - p.q_min[i]) * u(rng);
      qd[i] = v(rng);
    }
    const JointVec tau = jointLimitGuardTorque(p, q, qd);
    const JointVec spring = jointLimitGuardTorque(p, q, JointVec::Zero());
    for (int i = 0; i < 7; ++i) {
      const double d = std::min(q[i] - p.q_min[i], p.q_max[i] - q[i]);
      if (d >= p.zone) {
        ASSERT_EQ(tau[i], 0.0);
        continue;
      }
      const double away = (q[i] - p.q_min[i] < p.q_max[i] - q[i]) ? 1.0 : -1.0;
      ASSERT_GE(spring[i] * away, 0.0) << "the spring pushes away from the limit";
      ASSERT_LE(std::abs(spring[i]), p.tau_max[i]);
      ASSERT_LE((tau[i] - spring[i]) * qd[i], 1e-12) << "the damper only dissipates";
    }
  }
}

TEST(JointLimitGuard, RejectsBadParameters) {
  JointLimitGuardParams p;
  p.zone = 0.0;
  EXPECT_NE(p.validate("g").find("g.zone"), std::string::npos);
  p = {};
  p.damping[2] = -1.0;
  EXPECT_NE(p.validate("g").find("g.damping[2]"), std::string::npos);
}

}  // namespace
}  // namespace fictel::replica
