// Motion adaptation on the MuJoCo Panda: parameter validation, the static-torque model, and the
// properties the MA promises: every step meets every hard constraint, unreachable targets end at
// the closest reachable pose and stay there, singular paths give bounded, continuous motion, a
// heavy payload stops the arm short of over-torque poses, and QP failures keep the last state.
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <fictel/replica/motion_adaptation.h>

#include "motion_adaptation_test_support.h"

namespace fictel::replica {
namespace {

using test::exactStaticTorque;
using test::pandaPath;
using test::payloadOf;
using test::randomNearbyPose;
using test::randomQ;

struct Rig {
  robot::MujocoArmModel model{pandaPath()};  // the MA's own model (at q_a)
  robot::ArmData data = model.makeData();
  robot::MujocoArmModel check{pandaPath()};  // independent evaluations for the assertions
  robot::ArmData check_data = check.makeData();
  MotionAdaptation ma;
  explicit Rig(const MotionAdaptationParams& p = {}) {
    EXPECT_TRUE(ma.configure(p, model.limits(), model));
  }
  const robot::JointLimits& lim() const { return model.limits(); }
};

std::string configureError(const MotionAdaptationParams& p,
                           const robot::JointLimits* limits = nullptr) {
  robot::MujocoArmModel model(pandaPath());
  MotionAdaptation ma;
  return ma.configure(p, limits ? *limits : model.limits(), model).message();
}

TEST(MotionAdaptationParams, DefaultsAreValid) {
  EXPECT_EQ(MotionAdaptationParams{}.validate(), "");
  EXPECT_EQ(configureError(MotionAdaptationParams{}), "");
}

TEST(MotionAdaptationParams, EveryBadFieldIsNamed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::string, std::function<void(MotionAdaptationParams&)>>> cases = {
      {"motion_adaptation.dt", [](MotionAdaptationParams& p) { p.dt = 0.0; }},
      {"motion_adaptation.control_site", [](MotionAdaptationParams& p) { p.control_site.clear(); }},
      {"motion_adaptation.flange_site", [](MotionAdaptationParams& p) { p.flange_site.clear(); }},
      {"motion_adaptation.position_weight",
       [](MotionAdaptationParams& p) { p.position_weight = -1.0; }},
      {"motion_adaptation.rotation_weight",
       [&](MotionAdaptationParams& p) { p.rotation_weight = nan; }},
      {"motion_adaptation.position_clamp",
       [](MotionAdaptationParams& p) { p.position_clamp = 0.0; }},
      {"motion_adaptation.rotation_clamp",
       [](MotionAdaptationParams& p) { p.rotation_clamp = -0.1; }},
      {"motion_adaptation.posture_weight",
       [](MotionAdaptationParams& p) { p.posture_weight = -2.5; }},
      {"motion_adaptation.posture_clamp", [](MotionAdaptationParams& p) { p.posture_clamp = 0.0; }},
      {"motion_adaptation.step_weight", [](MotionAdaptationParams& p) { p.step_weight = 0.0; }},
      {"motion_adaptation.torque_weight",
       [&](MotionAdaptationParams& p) { p.torque_weight = nan; }},
      {"motion_adaptation.null_space_damping",
       [](MotionAdaptationParams& p) { p.null_space_damping = -1.0; }},
      {"motion_adaptation.reference_radius_position",
       [](MotionAdaptationParams& p) { p.reference_radius_position = 0.0; }},
      {"motion_adaptation.reference_radius_rotation",
       [](MotionAdaptationParams& p) { p.reference_radius_rotation = -1.0; }},
      {"motion_adaptation.joint_limit_fraction",
       [](MotionAdaptationParams& p) { p.joint_limit_fraction = 1.5; }},
      {"motion_adaptation.joint_limit_margin",
       [](MotionAdaptationParams& p) { p.joint_limit_margin = -0.01; }},
      {"motion_adaptation.velocity_factor",
       [](MotionAdaptationParams& p) { p.velocity_factor = 0.0; }},
      {"motion_adaptation.torque_factor", [](MotionAdaptationParams& p) { p.torque_factor = 1.1; }},
      {"motion_adaptation.q_posture",
       [&](MotionAdaptationParams& p) {
         p.posture_from_reset = false;
         p.q_posture[2] = nan;
       }},
      {"motion_adaptation.control_site: the model has no site 'nowhere'",
       [](MotionAdaptationParams& p) { p.control_site = "nowhere"; }},
      {"motion_adaptation.flange_site: the model has no site 'nowhere'",
       [](MotionAdaptationParams& p) { p.flange_site = "nowhere"; }},
      // A margin that leaves no room inside joint 4's range [−3.07, −0.07] rad.
      {"limits.q_max[3]", [](MotionAdaptationParams& p) { p.joint_limit_margin = 1.6; }},
  };
  for (const auto& [field, mutate] : cases) {
    MotionAdaptationParams p;
    mutate(p);
    const std::string err = configureError(p);
    EXPECT_NE(err.find(field), std::string::npos)
        << "expected '" << field << "', got '" << err << "'";
  }
}

TEST(MotionAdaptationParams, BadLimitsAreNamed) {
  const robot::MujocoArmModel model(pandaPath());
  const std::vector<std::pair<std::string, std::function<void(robot::JointLimits&)>>> cases = {
      {"limits.q_min[0]", [](robot::JointLimits& l) { l.q_min[0] = -INFINITY; }},
      {"limits.q_max[5]", [](robot::JointLimits& l) { l.q_max[5] = l.q_min[5]; }},
      {"limits.qd_max[2]", [](robot::JointLimits& l) { l.qd_max[2] = 0.0; }},
      {"limits.tau_max[6]", [](robot::JointLimits& l) { l.tau_max[6] = -12.0; }},
  };
  for (const auto& [field, mutate] : cases) {
    robot::JointLimits lim = model.limits();
    mutate(lim);
    const std::string err = configureError(MotionAdaptationParams{}, &lim);
    EXPECT_NE(err.find(field), std::string::npos)
        << "expected '" << field << "', got '" << err << "'";
  }
}

TEST(MotionAdaptation, NeedsAFiniteResetBeforeItMoves) {
  Rig rig;
  const math::Pose target;
  EXPECT_EQ(rig.ma.update(rig.model, rig.data, target).status, MotionAdaptationStatus::not_reset);
  JointVec bad = robot::panda::kHome;
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(rig.ma.reset(rig.model, rig.data, bad));
  EXPECT_EQ(rig.ma.update(rig.model, rig.data, target).status, MotionAdaptationStatus::not_reset);
  ASSERT_TRUE(rig.ma.reset(rig.model, rig.data, robot::panda::kHome));
  const MotionAdaptationOutput& out = rig.ma.output();
  EXPECT_EQ(out.q_adapted, robot::panda::kHome);
  rig.check.compute(robot::panda::kHome, JointVec::Zero(), rig.check_data);
  EXPECT_LT((out.x_adapted.p - rig.check_data.sitePose(rig.check.siteId("ee")).p).norm(), 1e-15);
}

// Holding the pose it starts at, the MA only settles a few mrad in the null space (the ‖τ‖² term
// against the posture term) without moving the pose, then stays still; NaN targets are ignored.
TEST(MotionAdaptation, HoldsItsOwnPoseAndRejectsNonFiniteTargets) {
  Rig rig;
  ASSERT_TRUE(rig.ma.reset(rig.model, rig.data, robot::panda::kHome));
  const math::Pose x0 = rig.ma.output().x_adapted;
  double max_dev = 0.0, late_speed = 0.0;
  for (int k = 0; k < 600; ++k) {
    math::Pose target = x0;
    if (k % 2) target.p.x() = std::numeric_limits<double>::quiet_NaN();
    const MotionAdaptationOutput& out = rig.ma.update(rig.model, rig.data, target);
    ASSERT_EQ(out.status, MotionAdaptationStatus::ok);
    EXPECT_EQ(out.target_rejected, k % 2 == 1);
    const Vec6 dev = math::poseError(x0, out.x_adapted);
    max_dev = std::max(max_dev, std::max(dev.head<3>().norm(), dev.tail<3>().norm()));
    if (k >= 400) late_speed = std::max(late_speed, out.qd_adapted.cwiseAbs().maxCoeff());
  }
  const double drift = (rig.ma.output().q_adapted - robot::panda::kHome).cwiseAbs().maxCoeff();
  std::printf(
      "[ figures  ] holding: pose deviation %.2e (m or rad), null-space settling %.2e rad, "
      "late max |qd| %.2e rad/s\n",
      max_dev, drift, late_speed);
  EXPECT_LT(max_dev, 1e-5);
  EXPECT_LT(drift, 0.01);
  EXPECT_LT(late_speed, 1e-6);
}

// Reachable targets (FK of random configurations up to 0.4 rad per joint from the start) are
// reached: the posture and torque terms act in the task's null space and do not bias the pose.
// The same runs with SEIKO's plain weighted sum (null_space_damping = 0) show the bias avoided.
TEST(MotionAdaptation, ReachableTargetsAreReachedWithoutPostureBias) {
  double worst[2] = {0.0, 0.0}, worst_rot[2] = {0.0, 0.0};
  for (int projected = 0; projected < 2; ++projected) {
    MotionAdaptationParams params;
    if (!projected) params.null_space_damping = 0.0;
    Rig rig(params);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-0.4, 0.4);
    const int ee = rig.check.siteId("ee");
    for (int trial = 0; trial < 40; ++trial) {
      JointVec q_goal = robot::panda::kHome;
      for (int i = 0; i < kArmDof; ++i) {
        q_goal[i] =
            std::clamp(q_goal[i] + u(rng), rig.lim().q_min[i] + 0.1, rig.lim().q_max[i] - 0.1);
      }
      rig.check.compute(q_goal, JointVec::Zero(), rig.check_data);
      const math::Pose target = rig.check_data.sitePose(ee);
      ASSERT_TRUE(rig.ma.reset(rig.model, rig.data, robot::panda::kHome));
      for (int k = 0; k < 1500; ++k) rig.ma.update(rig.model, rig.data, target);
      const Vec6 e = math::poseError(target, rig.ma.output().x_adapted);
      worst[projected] = std::max(worst[projected], e.head<3>().norm());
      worst_rot[projected] = std::max(worst_rot[projected], e.tail<3>().norm());
    }
  }
  std::printf(
      "[ figures  ] reachable targets, worst residual after 1.5 s: %.1e m / %.1e rad with the "
      "null-space projection, %.1e m / %.1e rad with the plain weighted sum\n",
      worst[1], worst_rot[1], worst[0], worst_rot[0]);
  EXPECT_LT(worst[1], 2e-4);
  EXPECT_LT(worst_rot[1], 1e-3);
  EXPECT_GT(worst[0] + worst_rot[0], 10.0 * (worst[1] + worst_rot[1]));
}

// The MA's static torque against loadCompensationTorque, and its derivative against central
// differences of that independent torque.
TEST(MotionAdaptationStaticTorque, MatchesLoadCompensationAndFiniteDifferences) {
  robot::MujocoArmModel model(pandaPath()), fd(pandaPath());
  robot::ArmData data = model.makeData(), fd_data = fd.makeData();
  std::mt19937 rng(3);
  const int flange = model.siteId("flange");
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVec q = randomQ(rng, model.limits(), 0.05);
    const LoadParams payload = payloadOf(std::uniform_real_distribution<double>(0.5, 10.0)(rng),
                                         0.1 * test::randomUnit(rng));
    model.compute(q, JointVec::Zero(), data);
    StaticTorque st;
    Jacobian scratch;
    computeStaticTorque(data, flange, &payload, scratch, st);
    EXPECT_LE((st.tau - exactStaticTorque(fd, fd_data, q, &payload)).cwiseAbs().maxCoeff(), 1e-10);
    JointMat numeric;
    constexpr double h = 1e-6;
    for (int j = 0; j < kArmDof; ++j) {
      JointVec qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      numeric.col(j) = (exactStaticTorque(fd, fd_data, qp, &payload) -
                        exactStaticTorque(fd, fd_data, qm, &payload)) /
                       (2 * h);
    }
    const double rel = (st.dtau - numeric).cwiseAbs().maxCoeff() / numeric.cwiseAbs().maxCoeff();
    worst = std::max(worst, rel);
    ASSERT_LE(rel, 1e-6) << "trial " << trial;
  }
  std::printf("[ figures  ] static torque Jacobian vs finite differences: worst rel %.2e\n", worst);
}

// Thousands of random states (anywhere in the joint range, margin band included), targets and
// payloads: every accepted step keeps the joints inside their limits, moves no joint faster than
// dt·q̇_max·factor, and ends at a static torque within the limit (exactly evaluated).
TEST(MotionAdaptation, EveryStepMeetsEveryHardConstraint) {
  MotionAdaptationParams params;
  Rig rig(params);
  const auto& lim = rig.lim();
  const JointVec step_max = params.dt * params.velocity_factor * lim.qd_max;
  const JointVec tau_lim = params.torque_factor * lim.tau_max;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst_speed = 0.0, worst_torque = 0.0, worst_inside = -1.0, worst_tau_growth = -1e9;
  int steps = 0, limit_hits = 0, speed_hits = 0, torque_hits = 0;
  for (int episode = 0; episode < 400; ++episode) {
    const JointVec q0 = randomQ(rng, lim, 0.0);
    const double mass = u(rng) < 0.3 ? 0.0 : 6.0 * u(rng);
    const LoadParams payload = payloadOf(mass, 0.1 * test::randomUnit(rng));
    ASSERT_TRUE(rig.ma.reset(rig.model, rig.data, q0));
    // Far (1.5 m), ordinary (0.3 m) and fine (5 mm, speed bound rarely active) targets.
    const double reach = std::array<double, 3>{1.5, 0.3, 0.005}[episode % 3];
    const math::Pose target =
        randomNearbyPose(rng, rig.ma.output().x_adapted, reach, reach > 0.01 ? 2.0 : 0.01);
    for (int k = 0; k < 12; ++k, ++steps) {
      const JointVec q_before = rig.ma.output().q_adapted;
      const JointVec tau_before = exactStaticTorque(rig.check, rig.check_data, q_before, &payload);
      const MotionAdaptationOutput& out = rig.ma.update(rig.model, rig.data, target, &payload);
      ASSERT_EQ(out.status, MotionAdaptationStatus::ok) << "episode " << episode << " tick " << k;
      const JointVec dq = out.q_adapted - q_before;
      const JointVec tau = exactStaticTorque(rig.check, rig.check_data, out.q_adapted, &payload);
      for (int i = 0; i < kArmDof; ++i) {
        const double lo = lim.q_min[i] + params.joint_limit_margin;
        const double hi = lim.q_max[i] - params.joint_limit_margin;
        ASSERT_GE(out.q_adapted[i], lim.q_min[i]);
        ASSERT_LE(out.q_adapted[i], lim.q_max[i]);
        // Inside the margin-reduced range it stays inside; in the band it never goes deeper.
        if (q_before[i] >= lo) {
          ASSERT_GE(out.q_adapted[i], lo) << "joint " << i;
        } else {
          ASSERT_GE(dq[i], 0.0) << "joint " << i;
        }
        if (q_before[i] <= hi) {
          ASSERT_LE(out.q_adapted[i], hi) << "joint " << i;
        } else {
          ASSERT_LE(dq[i], 0.0) << "joint " << i;
        }
        worst_inside =
            std::max(worst_inside, std::max(lo - out.q_adapted[i], out.q_adapted[i] - hi) *
                                       (q_before[i] >= lo && q_before[i] <= hi));
        ASSERT_LE(std::abs(dq[i]), step_max[i] * (1.0 + 1e-12));
        worst_speed = std::max(worst_speed, std::abs(dq[i]) / step_max[i]);
        // A joint within τ_lim stays within it up to the linearisation error; one already beyond
        // it (a random start with a heavy payload) does not get worse by more than that.
        const double allowed = std::max(tau_lim[i], std::abs(tau_before[i]));
        worst_tau_growth = std::max(worst_tau_growth, std::abs(tau[i]) - allowed);
        ASSERT_LE(std::abs(tau[i]), allowed + 1e-3) << "episode " << episode << " joint " << i;
        if (std::abs(tau_before[i]) <= tau_lim[i]) {
          worst_torque = std::max(worst_torque, std::abs(tau[i]) / tau_lim[i]);
        }
      }
      limit_hits += out.active.joint_limit != 0;
      speed_hits += out.active.velocity != 0;
      torque_hits += out.active.torque != 0;
    }
  }
  std::printf(
      "[ figures  ] %d steps: max |dq|/(dt qd_max f) %.6f, max |tau|/tau_lim %.6f (from holdable "
      "states), worst "
      "overstep of the margin-reduced range %.2e rad, worst |tau| above its allowance %.2e Nm; "
      "active: joint limit %d, speed %d, torque %d steps\n",
      steps, worst_speed, worst_torque, std::max(worst_inside, 0.0), worst_tau_growth, limit_hits,
      speed_hits, torque_hits);
  // The sample must exercise every constraint, or the test proves nothing.
  EXPECT_GT(limit_hits, 50);
  EXPECT_GT(speed_hits, 500);
  EXPECT_GT(torque_hits, 20);
}

// The closest position to `target` the arm can reach inside the margin-reduced joint range, by
// random sampling and a shrinking random search: an estimate independent of the MA (upper bound
// of the true minimum distance).
double closestReachableDistance(const robot::MujocoArmModel& model, robot::ArmData& data,
                                const Vec3& target, double margin, std::mt19937& rng) {
  const auto& lim = model.limits();
  const int ee = model.siteId("ee");
  auto dist = [&](const JointVec& q) {
    model.compute(q, JointVec::Zero(), data);
    return (data.sitePose(ee).p - target).norm();
  };
  JointVec best = randomQ(rng, lim, margin);
  double best_d = dist(best);
  for (int i = 0; i < 3000; ++i) {
    const JointVec q = randomQ(rng, lim, margin);
    if (const double d = dist(q); d < best_d) best_d = d, best = q;
  }
  std::normal_distribution<double> n(0.0, 1.0);
  double sigma = 0.3;
  for (int i = 0; i < 6000; ++i) {
    JointVec q = best;
    for (int j = 0; j < kArmDof; ++j) {
      q[j] = std::clamp(q[j] + sigma * n(rng), lim.q_min[j] + margin, lim.q_max[j] - margin);
    }
    if (const double d = dist(q); d < best_d) best_d = d, best = q;
    if (i % 500 == 499) sigma *= 0.5;
  }
  return best_d;
}

double minSingularValue(const robot::ArmData& data, int site) {
  Jacobian j;
  data.siteJacobian(site, j);
  return Eigen::JacobiSVD<Jacobian>(j).singularValues()[5];
}

// Targets 2 m away in six directions: the distance to the target never grows, the adapted state
// comes to rest inside the joint range, at a pose close to the closest reachable position found
// by an independent search (which ignores orientation, posture and torque, so it bounds the
// distance from below up to its own search error), and away from the stretch singularity: once
// the elbow is nearly straight the position gradient through q4 vanishes and the posture term
// (with the torque term) holds the elbow bent, a few centimetres short of full reach.
TEST(MotionAdaptation, UnreachableTargetsEndAtTheClosestReachablePoseAndStayThere) {
  MotionAdaptationParams params;
  Rig rig(params);
  const auto& lim = rig.lim();
  std::mt19937 rng(5);
  const Vec3 directions[] = {{1, 0.1, 0},  {-1, 0.3, 0}, {0.1, 1, 0},
                             {0, -1, 0.2}, {0.1, 0, 1},  {1, 1, -1}};
  double worst_gap = 0.0;
  for (const Vec3& dir : directions) {
    ASSERT_TRUE(rig.ma.reset(rig.model, rig.data, robot::panda::kHome));
    math::Pose target = rig.ma.output().x_adapted;
    target.p += 2.0 * dir.normalized();
    double last_d = (rig.ma.output().x_adapted.p - target.p).norm();
    double max_rise = 0.0, late_speed = 0.0;
    const int n = 4000;
    JointVec q_late = JointVec::Zero();
    for (int k = 0; k < n; ++k) {
      const MotionAdaptationOutput& out = rig.ma.update(rig.model, rig.data, target);
      ASSERT_EQ(out.status, MotionAdaptationStatus::ok);
      ASSERT_TRUE(out.q_adapted.allFinite() && math::isFinite(out.x_adapted));
      for (int i = 0; i < kArmDof; ++i) {
        ASSERT_GE(out.q_adapted[i], lim.q_min[i] + params.joint_limit_margin - 1e-12);
        ASSERT_LE(out.q_adapted[i], lim.q_max[i] - params.joint_limit_margin + 1e-12);
      }
      const double d = (out.x_adapted.p - target.p).norm();
      max_rise = std::max(max_rise, d - last_d);
      last_d = d;
      if (k == n - 1000) q_late = out.q_adapted;
      if (k >= n - 1000) late_speed = std::max(late_speed, out.qd_adapted.cwiseAbs().maxCoeff());
    }
    const double late_motion = (rig.ma.output().q_adapted - q_late).cwiseAbs().maxCoeff();
    const double sigma = minSingularValue(rig.data, rig.ma.controlSite());
    const double reference = closestReachableDistance(rig.check, rig.check_data, target.p,
                                                      params.joint_limit_margin, rng);
    worst_gap = std::max(worst_gap, last_d - reference);
    std::printf(
        "[ figures  ] target 2 m along (%+.2f %+.2f %+.2f): final distance %.4f m (independent "
        "search %.4f m), q4 %.3f rad, sigma_min %.3f, largest rise %.1e m, last-second max |qd| "
        "%.1e rad/s, drift %.1e rad\n",
        dir.x(), dir.y(), dir.z(), last_d, reference, rig.ma.output().q_adapted[3], sigma, max_rise,
        late_speed, late_motion);
    EXPECT_LE(max_rise, 1e-4) << "the distance to the target must not grow";
    EXPECT_LE(last_d, reference + 0.05) << "far from the closest reachable position";
    EXPECT_LT(late_speed, 1e-3) << "the adapted state must come to rest";
    EXPECT_LT(late_motion, 1e-3);
    EXPECT_LT(rig.ma.output().q_adapted[3], -0.3) << "stopped at the stretch singularity q4 = 0";
  }
  std::printf("[ figures  ] unreachable targets: at most %.3f m short of the independent search\n",
              worst_gap);
}

struct PathFigures {
  double max_speed_ratio = 0.0;  // max |qd_i|/q̇_max,i
  double max_qd_change = 0.0;    // max |Δqd_i| over one tick [rad/s]
  double max_pose_step = 0.0;    // max |Δx_adapted| over one tick [m]
  double min_sigma = 1e9;        // smallest σ_min(J) along the adapted path
  double max_lag = 0.0;          // max |target − x_adapted| [m]
  double final_lag = 0.0;        // |target − x_adapted| at the end [m]
};

// Follows targets FK(q_path(t)) for `seconds`, recording continuity and limits every tick.
PathFigures followJointPath(Rig& rig, const std::function<JointVec(double)>& q_path,
                            double seconds) {
  PathFigures f;
  const auto& lim = rig.lim();
  const int ee = rig.check.siteId("ee");
  EXPECT_TRUE(rig.ma.reset(rig.model, rig.data, q_path(0.0)));
  JointVec last_qd = JointVec::Zero();
  math::Pose last_x = rig.ma.output().x_adapted;
  const double dt = rig.ma.params().dt;
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int k = 1; k <= n; ++k) {
    rig.check.compute(q_path(k * dt), JointVec::Zero(), rig.check_data);
    const math::Pose target = rig.check_data.sitePose(ee);
    const MotionAdaptationOutput& out = rig.ma.update(rig.model, rig.data, target);
    EXPECT_EQ(out.status, MotionAdaptationStatus::ok);
    for (int i = 0; i < kArmDof; ++i) {
      f.max_speed_ratio = std::max(f.max_speed_ratio, std::abs(out.qd_adapted[i]) / lim.qd_max[i]);
      f.max_qd_change = std::max(f.max_qd_change, std::abs(out.qd_adapted[i] - last_qd[i]));
    }
    f.max_pose_step = std::max(f.max_pose_step, (out.x_adapted.p - last_x.p).norm());
    f.min_sigma = std::min(f.min_sigma, minSingularValue(rig.data, ee));
    f.final_lag = (target.p - out.x_adapted.p).norm();
    f.max_lag = std::max(f.max_lag, f.final_lag);
    last_qd = out.qd_adapted;
    last_x = out.x_adapted;
  }
  return f;
}

// The Panda's singular configurations, measured on the model: the elbow-stretch singularity
// q4 = 0 (σ_min(J) → 0) and the wrist alignment q6 = 0 (joint 5 and 7 axes parallel, σ_min
// drops by more than half; the redundant joints keep the 6×7 Jacobian full rank there).
TEST(MotionAdaptation, SingularConfigurationsOfThePandaModel) {
  robot::MujocoArmModel model(pandaPath());
  robot::ArmData data = model.makeData();
  const int ee = model.siteId("ee");
  model.compute(robot::panda::kHome, JointVec::Zero(), data);
  const double sigma_home = minSingularValue(data, ee);
  JointVec q = robot::panda::kHome;
  q[3] = 0.0;
  model.compute(q, JointVec::Zero(), data);
  const double sigma_elbow = minSingularValue(data, ee);
  q = robot::panda::kHome;
  q[5] = 0.0;
  model.compute(q, JointVec::Zero(), data);
  const double sigma_wrist = minSingularValue(data, ee);
  std::printf("[ figures  ] sigma_min(J_ee): home %.4f, q4 = 0 %.2e, q6 = 0 %.4f\n", sigma_home,
              sigma_elbow, sigma_wrist);
  EXPECT_LT(sigma_elbow, 1e-6);
  EXPECT_LT(sigma_wrist, 0.5 * sigma_home);
}

// Joint-space paths whose FK crosses the wrist alignment (q6 through 0 while joints 5 and 7
// counter-rotate) and the elbow stretch (q4 through 0, beyond its limit), twice each: the adapted
// state stays within the speed bound, its pose moves continuously (never faster than the Panda's
// 1.7 m/s Cartesian limit), it stays clear of the singular configuration, and it is back on the
// target when the path returns to its start.
TEST(MotionAdaptation, SingularPathsGiveBoundedContinuousMotion) {
  MotionAdaptationParams params;
  Rig rig(params);
  const double w = 2.0 * M_PI / 4.0;  // one 4 s cycle
  const auto wrist = [&](double t) {
    JointVec q = robot::panda::kHome;
    q[5] = 0.8 * std::cos(w * t) - 0.1;  // 0.7 → −0.9 → 0.7: through 0 twice, beyond the limit
    q[4] = 0.6 * std::sin(w * t);
    q[6] = robot::panda::kHome[6] - 0.6 * std::sin(w * t);
    return q;
  };
  const auto elbow = [&](double t) {
    JointVec q = robot::panda::kHome;
    q[3] = -1.6 * (0.5 + 0.5 * std::cos(w * t)) + 0.3;  // −1.3 → +0.3 → −1.3
    q[1] = 0.4 * (0.5 - 0.5 * std::cos(w * t));         // lean forward while stretching
    return q;
  };
  for (const auto& [name, path] :
       {std::pair<const char*, std::function<JointVec(double)>>{"wrist", wrist},
        std::pair<const char*, std::function<JointVec(double)>>{"elbow", elbow}}) {
    const PathFigures f = followJointPath(rig, path, 8.0);
    std::printf(
        "[ figures  ] %s path: max |qd|/qd_max %.3f, max |qd| change in one tick %.3f rad/s, max "
        "pose step %.2e m (%.2f m/s), min sigma_min %.4f, max lag %.4f m, final lag %.1e m\n",
        name, f.max_speed_ratio, f.max_qd_change, f.max_pose_step, f.max_pose_step / params.dt,
        f.min_sigma, f.max_lag, f.final_lag);
    EXPECT_LE(f.max_speed_ratio, params.velocity_factor * (1.0 + 1e-12));
    EXPECT_LE(f.max_pose_step, robot::panda::kCartesianSpeedMax * params.dt) << "x_adapted jumped";
    EXPECT_GT(f.min_sigma, 0.01) << "the MA walked into the singularity";
    EXPECT_LT(f.final_lag, 1e-3) << "did not come back onto the target";
  }
}

// A 10 kg payload declared at the flange: reaching far out, the MA stops where the static torque
// reaches its limit, short of where it goes without the payload; the motors' static torque stays
// within τ_max·factor (plus the linearisation error) all the way.
TEST(MotionAdaptation, HeavyPayloadStopsShortOfOverTorquePoses) {
  MotionAdaptationParams params;
  Rig rig(params);
  const auto& lim = rig.lim();
  const LoadParams heavy = payloadOf(10.0, Vec3(0.0, 0.0, 0.05));
  // Start where the payload is holdable: the wrist tilted so that the payload hangs nearly under
  // joint 6 (at the home pose its 0.088 m lever alone needs 8.7 of joint 6's 12 Nm).
  JointVec q0 = robot::panda::kHome;
  double best = 1e9;
  for (double q6 = 0.6; q6 < 2.6; q6 += 0.01) {
    JointVec q = robot::panda::kHome;
    q[5] = q6;
    const JointVec tau = exactStaticTorque(rig.check, rig.check_data, q, &heavy);
    const double worst = (tau.cwiseAbs().array() / lim.tau_max.array()).maxCoeff();
    if (worst < best) best = worst, q0 = q;
  }
  ASSERT_LT(best, params.torque_factor);
  double reach[2] = {0.0, 0.0}, worst_ratio = 0.0, worst_excess = -1e9;
  int torque_active = 0;
  for (int loaded = 0; loaded < 2; ++loaded) {
    const LoadParams* payload = loaded ? &heavy : nullptr;
    ASSERT_TRUE(rig.ma.reset(rig.model, rig.data, q0));
    const math::Pose start = rig.ma.output().x_adapted;
    math::Pose target = start;
    target.p += Vec3(1.5, 0.0, 0.0);  // far out in front, at the same height
    for (int k = 0; k < 4000; ++k) {
      const MotionAdaptationOutput& out = rig.ma.update(rig.model, rig.data, target, payload);
      ASSERT_EQ(out.status, MotionAdaptationStatus::ok);
      if (loaded) {
        const JointVec tau = exactStaticTorque(rig.check, rig.check_data, out.q_adapted, payload);
        for (int i = 0; i < kArmDof; ++i) {
          worst_ratio = std::max(worst_ratio, std::abs(tau[i]) / lim.tau_max[i]);
          worst_excess =
              std::max(worst_excess, std::abs(tau[i]) - params.torque_factor * lim.tau_max[i]);
          ASSERT_LE(std::abs(tau[i]), params.torque_factor * lim.tau_max[i] + 1e-3)
              << "tick " << k << " joint " << i;
        }
        torque_active += out.active.torque != 0;
      }
    }
    reach[loaded] = rig.ma.output().x_adapted.p.x() - start.p.x();
  }
  std::printf(
      "[ figures  ] forward reach: %.3f m unloaded, %.3f m with 10 kg; max |tau|/tau_max %.6f "
      "(limit %.2f, largest excess %.1e Nm); torque constraint active in %d ticks\n",
      reach[0], reach[1], worst_ratio, params.torque_factor, worst_excess, torque_active);
  EXPECT_LT(reach[1], reach[0] - 0.05) << "the payload should stop the arm short";
  EXPECT_GT(reach[1], 0.05) << "it should still move towards the target";
  EXPECT_GT(torque_active, 100);
}

// A 10 kg payload declared while the arm is reached out (static torque then beyond τ_lim): the MA
// does not freeze; it never lets the static torque grow beyond what it was at the declaration,
// keeps moving where the torque allows (bringing the load in lowers the overload, and the lower
// allowance then holds), and reports at most one failed tick.
TEST(MotionAdaptation, APayloadDeclaredAtAHeavyPoseNeverFreezesTheMa) {
  MotionAdaptationParams params;
  Rig rig(params);
  const auto& lim = rig.lim();
  ASSERT_TRUE(rig.ma.reset(rig.model, rig.data, robot::panda::kHome));
  math::Pose far = rig.ma.output().x_adapted;
  far.p += Vec3(0.45, 0.0, -0.1);
  for (int k = 0; k < 1500; ++k) rig.ma.update(rig.model, rig.data, far);
  const LoadParams heavy = payloadOf(10.0);
  const JointVec tau_declared =
      exactStaticTorque(rig.check, rig.check_data, rig.ma.output().q_adapted, &heavy);
  const double overload =
      (tau_declared.cwiseAbs().array() / (params.torque_factor * lim.tau_max.array())).maxCoeff();
  ASSERT_GT(overload, 1.0) << "the declaration must overload the pose for this test";
  const JointVec allowed = tau_declared.cwiseAbs().cwiseMax(params.torque_factor * lim.tau_max);
  math::Pose back = rig.ma.output().x_adapted;
  back.p += Vec3(-0.3, 0.0, 0.1);  // then the operator brings the load back in
  long failures = 0;
  double moved = 0.0;
  const JointVec q_declared = rig.ma.output().q_adapted;
  for (int k = 0; k < 3000; ++k) {
    const MotionAdaptationOutput& out =
        rig.ma.update(rig.model, rig.data, k < 1000 ? far : back, &heavy);
    failures = out.failures;
    const JointVec tau = exactStaticTorque(rig.check, rig.check_data, out.q_adapted, &heavy);
    for (int i = 0; i < kArmDof; ++i) ASSERT_LE(std::abs(tau[i]), allowed[i] + 1e-3) << i;
    moved = std::max(moved, (out.q_adapted - q_declared).cwiseAbs().maxCoeff());
  }
  const JointVec tau_end =
      exactStaticTorque(rig.check, rig.check_data, rig.ma.output().q_adapted, &heavy);
  const double end_ratio =
      (tau_end.cwiseAbs().array() / (params.torque_factor * lim.tau_max.array())).maxCoeff();
  std::printf(
      "[ figures  ] payload declared at a heavy pose: |tau|/tau_lim %.3f at the declaration, "
      "%.3f after bringing it in; %ld failed tick(s), joints moved up to %.3f rad\n",
      overload, end_ratio, failures, moved);
  EXPECT_LE(failures, 1);
  EXPECT_EQ(rig.ma.output().status, MotionAdaptationStatus::ok);
  EXPECT_GT(moved, 0.05);
  // The hand-down orientation of the target keeps the wrist loaded (at the home pose alone 10 kg
  // needs 11 of joint 6's 10.8 Nm allowance), so the overload shrinks but need not vanish.
  EXPECT_LT(end_ratio, 0.9 * overload) << "bringing the load in should work the overload off";
}

// QP failures: (1) a state outside the joint range makes the bounds inconsistent; (2) a model
// that returns NaN makes the QP data invalid. Either way q_a stays, the failure is counted, and a
// later tick from a good state succeeds again.
TEST(MotionAdaptation, QpFailureKeepsTheLastFeasibleStateAndCountsIt) {
  Rig rig;
  JointVec bad = robot::panda::kHome;
  bad[0] = rig.lim().q_max[0] + 0.1;
  ASSERT_TRUE(rig.ma.reset(rig.model, rig.data, bad));
  const math::Pose x0 = rig.ma.output().x_adapted;
  math::Pose target = x0;
  target.p.z() -= 0.1;
  for (long k = 1; k <= 3; ++k) {
    const MotionAdaptationOutput& out = rig.ma.update(rig.model, rig.data, target);
    EXPECT_EQ(out.status, MotionAdaptationStatus::qp_failed);
    EXPECT_NE(out.qp_status, qp::SolveStatus::optimal);
    EXPECT_EQ(out.failures, k);
    EXPECT_EQ(out.q_adapted, bad);
    EXPECT_EQ(out.qd_adapted, JointVec::Zero());
    EXPECT_EQ(out.x_adapted.p, x0.p);
  }

  test::CorruptibleModel model(pandaPath());
  robot::ArmData data = model.makeData();
  MotionAdaptation ma;
  EXPECT_TRUE(ma.configure(MotionAdaptationParams{}, model.limits(), model));
  ASSERT_TRUE(ma.reset(model, data, robot::panda::kHome));
  for (int k = 0; k < 20; ++k) ma.update(model, data, target);  // a feasible motion first
  ASSERT_EQ(ma.output().status, MotionAdaptationStatus::ok);
  const JointVec q_good = ma.output().q_adapted;
  const math::Pose x_good = ma.output().x_adapted;
  model.corrupt = true;
  const MotionAdaptationOutput& out = ma.update(model, data, target);
  EXPECT_EQ(out.status, MotionAdaptationStatus::qp_failed);
  EXPECT_EQ(out.qp_status, qp::SolveStatus::invalid_input);
  EXPECT_EQ(out.failures, 1);
  EXPECT_EQ(out.q_adapted, q_good);
  EXPECT_EQ(out.x_adapted.p, x_good.p);
  model.corrupt = false;
  EXPECT_EQ(ma.update(model, data, target).status, MotionAdaptationStatus::ok);
  EXPECT_EQ(ma.output().failures, 1);
}

// The MA's data must sit at q_a between ticks; when someone computes it elsewhere, the MA
// evaluates it at q_a again, and the ticks are bit for bit those of an untouched data.
TEST(MotionAdaptation, DataComputedElsewhereBetweenTicksChangesNothing) {
  Rig a, b;
  std::mt19937 rng(10);
  ASSERT_TRUE(a.ma.reset(a.model, a.data, robot::panda::kHome));
  ASSERT_TRUE(b.ma.reset(b.model, b.data, robot::panda::kHome));
  const LoadParams payload = payloadOf(2.0);
  for (int k = 0; k < 200; ++k) {
    const math::Pose target = randomNearbyPose(rng, a.ma.output().x_adapted, 0.05, 0.2);
    b.model.compute(randomQ(rng, b.lim(), 0.0), JointVec::Constant(0.3), b.data);
    const MotionAdaptationOutput& oa = a.ma.update(a.model, a.data, target, &payload);
    const MotionAdaptationOutput& ob = b.ma.update(b.model, b.data, target, &payload);
    ASSERT_EQ(oa.q_adapted, ob.q_adapted) << "tick " << k;
    ASSERT_EQ(oa.tau_static, ob.tau_static) << "tick " << k;
    ASSERT_EQ(b.data.q(), ob.q_adapted);
  }
}

TEST(MotionAdaptation, IsDeterministic) {
  Rig a, b;
  std::mt19937 rng(9);
  ASSERT_TRUE(a.ma.reset(a.model, a.data, robot::panda::kHome));
  ASSERT_TRUE(b.ma.reset(b.model, b.data, robot::panda::kHome));
  const LoadParams payload = payloadOf(2.0);
  for (int k = 0; k < 500; ++k) {
    const math::Pose target = randomNearbyPose(rng, a.ma.output().x_adapted, 0.05, 0.2);
    const MotionAdaptationOutput& oa = a.ma.update(a.model, a.data, target, &payload);
    const MotionAdaptationOutput& ob = b.ma.update(b.model, b.data, target, &payload);
    ASSERT_EQ(oa.q_adapted, ob.q_adapted);
    ASSERT_EQ(oa.qd_adapted, ob.qd_adapted);
  }
}

}  // namespace
}  // namespace fictel::replica
