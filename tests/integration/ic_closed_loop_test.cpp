// Closed loop in simulation: the interaction controller on the MuJoCo Panda, with the one gain set
// of configs/gains.yaml. Each test states the property it checks.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <fictel/scenarios/replica_rig.h>
#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

// These tests are about the interaction controller: the motion adaptation is off.
config::Config rigConfig() {
  return loadScenarioConfig("reach", {"motion_adaptation.enabled=false"});
}

// Runs until `t_end` with a fixed target, calling `each(rig)` after every step.
template <typename Fn>
void runFor(ReplicaRig& rig, replica::ArmCommand& in, double seconds, Fn&& each) {
  const auto n = static_cast<int>(std::lround(seconds / rig.dt()));
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(rig.step(in)) << rig.plant().fault().message();
    each(rig);
  }
}

replica::ArmCommand holdInput(const ReplicaRig& rig) {
  return rig.holdCommand();
}

TEST(IcClosedLoop, HoldsHomePoseUnderGravityWithinOneMillimetre) {
  ReplicaRig rig(rigConfig());
  auto in = holdInput(rig);
  double max_err = 0.0;
  runFor(rig, in, 5.0, [&](ReplicaRig& r) {
    max_err = std::max(max_err, r.output().ic.pose_error.head<3>().norm());
  });
  EXPECT_LT(max_err, 1e-3);
}

TEST(IcClosedLoop, TenCentimetreThirtyDegreeStepConvergesWithoutOvershoot) {
  ReplicaRig rig(rigConfig());
  auto in = holdInput(rig);
  const Vec3 step_dir = Vec3(1.0, 0.0, 0.0);
  const double step = 0.10;
  const double angle = 30.0 * M_PI / 180.0;
  in.x_d.p += step * step_dir;
  in.x_d.q = (Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ())) * in.x_d.q).normalized();
  const math::Pose start = rig.startPose();
  double max_progress = 0.0, max_angle = 0.0;
  runFor(rig, in, 6.0, [&](ReplicaRig& r) {
    const math::Pose& x = r.output().ic.x;
    max_progress = std::max(max_progress, (x.p - start.p).dot(step_dir));
    max_angle = std::max(max_angle, math::quatLog(x.q * start.q.conjugate()).z());
  });
  const replica::InteractionOutput& o = rig.output().ic;
  EXPECT_LE(max_progress, 1.05 * step) << "position overshoot";
  EXPECT_LE(max_angle, 1.05 * angle) << "orientation overshoot";
  EXPECT_LT(o.pose_error.head<3>().norm(), 2e-3) << "did not converge in position";
  EXPECT_LT(o.pose_error.tail<3>().norm(), 1.0 * M_PI / 180.0) << "did not converge in rotation";
}

TEST(IcClosedLoop, ThirtyNewtonPushGivesBoundedDisplacementAndTheArmReturns) {
  ReplicaRig rig(rigConfig());
  auto in = holdInput(rig);
  const int site = rig.plant().siteId("ee");
  ASSERT_GE(site, 0);
  Vec6 push = Vec6::Zero();
  push[1] = 30.0;
  double max_disp = 0.0;
  rig.plant().setExternalWrench(site, push);
  runFor(rig, in, 1.0, [&](ReplicaRig& r) {
    max_disp = std::max(max_disp, r.output().ic.pose_error.head<3>().norm());
  });
  rig.plant().clearExternalWrenches();
  runFor(rig, in, 3.0, [&](ReplicaRig& r) {
    max_disp = std::max(max_disp, r.output().ic.pose_error.head<3>().norm());
  });
  EXPECT_GT(max_disp, 0.005) << "the push should visibly move a compliant arm";
  EXPECT_LT(max_disp, 0.08) << "displacement under a 30 N push must stay bounded";
  EXPECT_LT(rig.output().ic.pose_error.head<3>().norm(), 2e-3) << "the arm must return";
}

// An undeclared-to-the-plant payload: its weight acts at the ee site through an external force
// (the plant's firmware compensation knows only the mounted tool), and is declared to the IC.
constexpr double kPayloadKg = 1.0;
config::Config payloadConfig() {
  return loadScenarioConfig(
      "reach", {"motion_adaptation.enabled=false", "interaction.load_compensation.payload_mass=1.0",
                "interaction.load_compensation.payload_com=[0, 0, 0.1034]"});
}
void hangPayload(ReplicaRig& rig) {
  Vec6 weight = Vec6::Zero();
  weight[2] = -9.81 * kPayloadKg;
  ASSERT_TRUE(rig.plant().setExternalWrench(rig.plant().siteId("ee"), weight));
}

TEST(IcClosedLoop, LoadCompensationHoldsADeclaredPayload) {
  double sag_on = 0.0, sag_off = 0.0;
  for (bool on : {true, false}) {
    ReplicaRig rig(payloadConfig());
    hangPayload(rig);
    auto in = holdInput(rig);
    in.switches.load_compensation = on;
    runFor(rig, in, 4.0, [](ReplicaRig&) {});
    (on ? sag_on : sag_off) = rig.output().ic.pose_error.head<3>().norm();
  }
  EXPECT_LT(sag_on, 1e-3);
  EXPECT_GT(sag_off, 5.0 * sag_on + 5e-3) << "without compensation the FIC spring carries the load";
}

TEST(IcClosedLoop, SwitchingTermsAtRandomInstantsKeepsLimitsAndBoundedError) {
  for (unsigned seed : {1u, 2u, 3u}) {
    ReplicaRig rig(payloadConfig());
    hangPayload(rig);
    auto in = holdInput(rig);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const math::Pose start = rig.startPose();
    const auto& lim = rig.plant().limits();
    double max_err = 0.0, max_speed_ratio = 0.0, max_rate = 0.0;
    JointVec last_tau = JointVec::Zero();
    const int n = 12000;
    for (int k = 0; k < n; ++k) {
      const double t = k * rig.dt();
      // A moving target: a 6 cm circle in the horizontal plane with a slow wrist roll.
      const double w = 2.0 * M_PI / 4.0;
      in.x_d.p = start.p + 0.06 * Vec3(std::cos(w * t) - 1.0, std::sin(w * t), 0.0);
      in.twist_d.head<3>() = 0.06 * w * Vec3(-std::sin(w * t), std::cos(w * t), 0.0);
      in.x_d.q = (Quat(Eigen::AngleAxisd(0.3 * std::sin(0.5 * w * t), Vec3::UnitZ())) * start.q)
                     .normalized();
      in.twist_d.tail<3>() = Vec3(0, 0, 0.15 * w * std::cos(0.5 * w * t));
      if (u(rng) < 0.002) in.switches.load_compensation = !in.switches.load_compensation;
      if (u(rng) < 0.002) in.switches.postural = !in.switches.postural;
      if (u(rng) < 0.002) in.switches.dynamics_compensation = !in.switches.dynamics_compensation;
      ASSERT_TRUE(rig.step(in)) << "seed " << seed << ": " << rig.plant().fault().message();
      const auto& s = rig.state();
      const JointVec& tau = rig.output().tau;
      for (int i = 0; i < kArmDof; ++i) {
        max_speed_ratio = std::max(max_speed_ratio, std::abs(s.qd[i]) / lim.qd_max[i]);
        max_rate = std::max(max_rate, std::abs(tau[i] - last_tau[i]) / rig.dt());
        ASSERT_LE(std::abs(tau[i]), lim.tau_max[i]);
        ASSERT_GE(s.q[i], lim.q_min[i]);
        ASSERT_LE(s.q[i], lim.q_max[i]);
      }
      last_tau = tau;
      if (t > 1.0) max_err = std::max(max_err, rig.output().ic.pose_error.head<3>().norm());
    }
    EXPECT_LT(max_speed_ratio, 1.0) << "seed " << seed;
    EXPECT_LE(max_rate, lim.tau_rate_max) << "seed " << seed;
    EXPECT_LT(max_err, 0.03) << "seed " << seed;
  }
}

}  // namespace
}  // namespace fictel::scenarios
