// Closed loop in simulation with motion adaptation: ArmController (MA → IC, gains of
// configs/gains.yaml) on the MuJoCo Panda plant. Every cycle is checked against the robot's own
// limits: no plant fault, joints inside [q_min, q_max], |q̇| ≤ q̇_max, |τ| ≤ τ_max,
// |dτ/dt| ≤ 1000 Nm/s.
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

#include <gtest/gtest.h>

#include <fictel/config/gains.h>
#include <fictel/replica/arm_controller.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>
#include <fictel/sim/arm_plant.h>

namespace fictel::replica {
namespace {

// Plant, the controller's model (a copy of the plant's), and the controller.
class Loop {
 public:
  explicit Loop(bool ma_enabled = true, bool feed_forward_twist = true)
      : plant_(sim::ArmPlantConfig{}), model_(plant_.model()), controller_(model_) {
    const config::InteractionConfig ic = config::readInteraction(
        config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"), plant_.timestep());
    ArmControllerParams params;
    params.ic = ic.params;
    params.ma.dt = plant_.timestep();
    params.ma_enabled = ma_enabled;
    params.feed_forward_twist = feed_forward_twist;
    EXPECT_TRUE(controller_.configure(params));
    switches_ = ic.initial_switches;
    EXPECT_TRUE(controller_.reset(plant_.state(), switches_));
  }

  ArmCommand hold() const {
    ArmCommand cmd;
    cmd.x_d = controller_.startPose();
    cmd.switches = switches_;
    return cmd;
  }

  /// One cycle; records the worst ratios to the limits. False once the plant has faulted.
  bool step(const ArmCommand& cmd) {
    const robot::ArmState& s = plant_.state();
    controller_.update(s, cmd, out_);
    const bool ok = plant_.step(out_.tau);
    const auto& lim = plant_.limits();
    for (int i = 0; i < kArmDof; ++i) {
      const double q = plant_.state().q[i];
      q_margin = std::min(q_margin, std::min(q - lim.q_min[i], lim.q_max[i] - q));
      speed_ratio = std::max(speed_ratio, std::abs(plant_.state().qd[i]) / lim.qd_max[i]);
      torque_ratio = std::max(torque_ratio, std::abs(out_.tau[i]) / lim.tau_max[i]);
      torque_rate = std::max(torque_rate, std::abs(out_.tau[i] - last_tau_[i]) / plant_.timestep());
    }
    last_tau_ = out_.tau;
    return ok;
  }

  void expectWithinLimits(const char* what) const {
    const auto& lim = plant_.limits();
    EXPECT_GT(q_margin, 0.0) << what;
    EXPECT_LE(speed_ratio, 1.0) << what;
    EXPECT_LE(torque_ratio, 1.0) << what;
    EXPECT_LE(torque_rate, lim.tau_rate_max) << what;
  }

  sim::ArmPlant& plant() { return plant_; }
  const ArmControllerOutput& out() const { return out_; }
  const ArmController& controller() const { return controller_; }
  double dt() const { return plant_.timestep(); }

  double q_margin = 1e9;      // smallest distance of any joint to its limit [rad]
  double speed_ratio = 0.0;   // max |q̇_i|/q̇_max,i
  double torque_ratio = 0.0;  // max |τ_i|/τ_max,i
  double torque_rate = 0.0;   // max |Δτ_i|/dt [Nm/s]

 private:
  sim::ArmPlant plant_;
  robot::MujocoArmModel model_;
  ArmController controller_;
  InteractionSwitches switches_;
  ArmControllerOutput out_;
  JointVec last_tau_ = JointVec::Zero();
};

// Targets 2 m away (all above the floor, which the MA does not know about): the plant never
// faults, every limit holds every cycle, and the arm's pose comes to rest on the MA's closest
// reachable pose. Near full reach the arm's elbow settles slowly through the near-singular
// direction (the IC's postural term is weak there), so "at rest" is judged on the hand.
TEST(MaClosedLoop, UnreachableTargetsStopTheArmAtTheClosestReachablePose) {
  const Vec3 directions[] = {{1, 0.1, 0}, {0.1, 1, 0}, {0, -1, 0.2}, {0.1, 0, 1}, {-0.5, -1, 0.3}};
  for (const Vec3& dir : directions) {
    Loop loop;
    robot::MujocoArmModel probe(loop.plant().model());
    robot::ArmData probe_data = probe.makeData();
    const int ee = probe.siteId("ee");
    ArmCommand cmd = loop.hold();
    cmd.x_d.p += 2.0 * dir.normalized();
    const int n = static_cast<int>(10.0 / loop.dt());
    double hand_speed = 0.0, joint_speed = 0.0;
    for (int k = 0; k < n; ++k) {
      ASSERT_TRUE(loop.step(cmd)) << loop.plant().fault().message();
      if (k > n - 500) {
        const robot::ArmState& s = loop.plant().state();
        probe.compute(s.q, s.qd, probe_data);
        Jacobian jac;
        probe_data.siteJacobian(ee, jac);
        hand_speed = std::max(hand_speed, (jac * s.qd).head<3>().norm());
        joint_speed = std::max(joint_speed, s.qd.cwiseAbs().maxCoeff());
      }
    }
    const ArmControllerOutput& o = loop.out();
    const double gap_to_adapted = (o.ic.x.p - o.ma.x_adapted.p).norm();
    const double distance = (o.ic.x.p - cmd.x_d.p).norm();
    std::printf(
        "[ figures  ] 2 m along (%+.1f %+.1f %+.1f): arm %.4f m from the target, %.1e m from "
        "x_adapted; last 0.5 s: hand speed %.1e m/s, max |qd| %.1e rad/s; worst: joint margin "
        "%.3f rad, |qd|/qd_max %.3f, |tau|/tau_max %.3f, |dtau/dt| %.0f Nm/s\n",
        dir.x(), dir.y(), dir.z(), distance, gap_to_adapted, hand_speed, joint_speed, loop.q_margin,
        loop.speed_ratio, loop.torque_ratio, loop.torque_rate);
    loop.expectWithinLimits("far target");
    EXPECT_EQ(o.ma.status, MotionAdaptationStatus::ok);
    EXPECT_LT(gap_to_adapted, 5e-3) << "the arm did not settle on the adapted pose";
    EXPECT_LT(hand_speed, 5e-3) << "the hand did not come to rest";
    EXPECT_LT(joint_speed, 0.05);
    EXPECT_LT(distance, 2.0 - 0.3) << "the arm did not reach out towards the target";
  }
}

// Targets moving through the wrist alignment (q6 from 0.8 through 0 to −0.9, which makes the MA
// flip the wrist, turning joints 5 and 7 fast near their aligned axes) and the elbow stretch (q4
// through 0, beyond its limit), FK of joint paths with a 4 s period, then held: the torque rate
// stays under the robot's 1000 Nm/s, the joint speed bounded, no reflex trips, and the arm settles
// on the final target. The arm lags the flipping wrist by ~0.5 rad in q5/q7; without the IC's
// joint-limit guard its q6 then crossed the limit the MA itself respects and the reflex tripped.
TEST(MaClosedLoop, SingularPathsKeepTorqueRateAndSpeedBounded) {
  const double w = 2.0 * M_PI / 4.0;
  const std::function<JointVec(double)> wrist = [&](double t) {
    JointVec q = robot::panda::kHome;
    q[5] = -0.05 + 0.85 * std::cos(w * t);  // 0.8 → −0.9 (through the aligned axes) → 0.8
    q[4] = 0.6 * std::sin(w * t);
    q[6] = robot::panda::kHome[6] - 0.6 * std::sin(w * t);
    return q;
  };
  const std::function<JointVec(double)> elbow = [&](double t) {
    JointVec q = robot::panda::kHome;
    q[3] = -1.6 * (0.5 + 0.5 * std::cos(w * t)) + 0.3;  // −1.3 → +0.3 (beyond the limit)
    q[1] = 0.4 * (0.5 - 0.5 * std::cos(w * t));
    return q;
  };
  for (const auto& [name, path] : {std::pair{"wrist", wrist}, std::pair{"elbow", elbow}}) {
    Loop loop;
    robot::MujocoArmModel fk(loop.plant().model());
    robot::ArmData fk_data = fk.makeData();
    const int ee = fk.siteId("ee");
    ArmCommand cmd = loop.hold();
    const int n_path = static_cast<int>(8.0 / loop.dt());
    const int n_hold = static_cast<int>(3.0 / loop.dt());
    double max_err = 0.0;
    for (int k = 1; k <= n_path + n_hold; ++k) {
      fk.compute(path(std::min(k, n_path) * loop.dt()), JointVec::Zero(), fk_data);
      cmd.x_d = fk_data.sitePose(ee);
      ASSERT_TRUE(loop.step(cmd)) << name << ": " << loop.plant().fault().message();
      if (k <= n_path) max_err = std::max(max_err, (loop.out().ic.x.p - cmd.x_d.p).norm());
    }
    const Vec6 final_err = math::poseError(cmd.x_d, loop.out().ic.x);
    std::printf(
        "[ figures  ] %s path closed loop: max |dtau/dt| %.0f Nm/s, max |qd|/qd_max %.3f, "
        "|tau|/tau_max %.3f, joint margin %.3f rad, max lag behind the moving target %.3f m, "
        "after the hold %.1e m / %.1e rad\n",
        name, loop.torque_rate, loop.speed_ratio, loop.torque_ratio, loop.q_margin, max_err,
        final_err.head<3>().norm(), final_err.tail<3>().norm());
    loop.expectWithinLimits(name);
    EXPECT_LE(loop.torque_rate, 1000.0);
    EXPECT_LT(loop.speed_ratio, 0.9);
    // The elbow path leaves the arm's null-space posture 0.2–0.4 rad off q_a, which the IC's weak
    // postural term corrects over seconds against friction: the pose settles to mm, not µm.
    EXPECT_LT(final_err.head<3>().norm(), 5e-3) << "the arm did not settle on the target";
  }
}

// A 10 cm step of the command with the MA on, with and without the feed-forward twist: no fault,
// every limit holds, and the arm converges onto the command with a small overshoot.
TEST(MaClosedLoop, TenCentimetreStepConverges) {
  for (bool feed_forward : {true, false}) {
    Loop loop(true, feed_forward);
    ArmCommand cmd = loop.hold();
    cmd.x_d.p += Vec3(0.1, 0.0, 0.0);
    const math::Pose start = loop.controller().startPose();
    double max_progress = 0.0;
    for (int k = 0; k < static_cast<int>(5.0 / loop.dt()); ++k) {
      ASSERT_TRUE(loop.step(cmd)) << loop.plant().fault().message();
      max_progress = std::max(max_progress, loop.out().ic.x.p.x() - start.p.x());
    }
    const Vec6 err = math::poseError(cmd.x_d, loop.out().ic.x);
    std::printf(
        "[ figures  ] 10 cm step with MA (feed-forward twist %s): final error %.1e m / %.1e rad, "
        "overshoot %.1f %%, max |dtau/dt| %.0f Nm/s, max |qd|/qd_max %.3f\n",
        feed_forward ? "on" : "off", err.head<3>().norm(), err.tail<3>().norm(),
        100.0 * (max_progress / 0.1 - 1.0), loop.torque_rate, loop.speed_ratio);
    loop.expectWithinLimits("step");
    EXPECT_LT(err.head<3>().norm(), 2e-3);
    EXPECT_LT(err.tail<3>().norm(), 1.0 * M_PI / 180.0);
    EXPECT_LT(max_progress, 0.1 * 1.10) << "overshoot";
  }
}

}  // namespace
}  // namespace fictel::replica
