// The 1 kHz paths of the MA and of the ArmController touch no heap (tests/support/alloc_counter.h
// counts operator new and Eigen's malloc calls), on every code path (ok, speed/limit/torque active,
// rejected target, QP failure, not reset, MA on and off).
#include <random>

#include <gtest/gtest.h>

#include <fictel/config/gains.h>
#include <fictel/replica/arm_controller.h>

#include "alloc_counter.h"
#include "motion_adaptation_test_support.h"

namespace {
using HeapGuard = fictel::testing::AllocationGuard;
}  // namespace

namespace fictel::replica {
namespace {

// The counter is live: an Eigen dynamic vector and a std::vector are both seen.
TEST(MotionAdaptationAllocation, TheCounterSeesEigenAndOperatorNew) {
  HeapGuard guard;
  Eigen::VectorXd v(100);
  v.setZero();
  std::vector<int> w(10);
  EXPECT_GE(static_cast<long>(guard.count()), 2) << v.sum() << w.size();
}

TEST(MotionAdaptationAllocation, MotionAdaptationUpdateDoesNotAllocate) {
  test::CorruptibleModel model(test::pandaPath());
  robot::ArmData data = model.makeData();
  MotionAdaptation ma;
  EXPECT_TRUE(ma.configure(MotionAdaptationParams{}, model.limits(), model));
  std::mt19937 rng(1);
  const LoadParams heavy = test::payloadOf(8.0);
  long calls = 0;
  int limit = 0, speed = 0, torque = 0, failed = 0;
  {
    HeapGuard guard;
    ma.update(model, data, math::Pose{});  // not reset yet
    ASSERT_TRUE(ma.reset(model, data, robot::panda::kHome));
    JointVec near_limit = robot::panda::kHome;
    near_limit[0] = 2.8;
    for (int k = 0; k < 3000; ++k) {
      math::Pose target =
          test::randomNearbyPose(rng, ma.output().x_adapted, k % 300 < 150 ? 0.02 : 1.5, 0.5);
      if (k >= 2000) {  // joint 1 near its limit, target further round: the limit binds
        if (k == 2000) {
          ASSERT_TRUE(ma.reset(model, data, near_limit));
        }
        target = ma.output().x_adapted;
        target.p = Eigen::AngleAxisd(0.5, Vec3::UnitZ()) * target.p;
      }
      if (k % 97 == 0) target.p.x() = std::numeric_limits<double>::quiet_NaN();
      model.corrupt = k % 500 == 250;
      const MotionAdaptationOutput& out = ma.update(model, data, target, k % 2 ? &heavy : nullptr);
      limit += out.active.joint_limit != 0;
      speed += out.active.velocity != 0;
      torque += out.active.torque != 0;
      failed += out.status == MotionAdaptationStatus::qp_failed;
    }
    calls = static_cast<long>(guard.count());
  }
  EXPECT_EQ(calls, 0);
  // Every path was taken.
  EXPECT_GT(limit, 0);
  EXPECT_GT(speed, 0);
  EXPECT_GT(torque, 0);
  EXPECT_GT(failed, 0);
}

TEST(MotionAdaptationAllocation, ArmControllerUpdateDoesNotAllocate) {
  const auto cfg = config::readInteraction(
      config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"), 1e-3);
  for (bool ma_on : {true, false}) {
    const robot::MujocoArmModel model(test::pandaPath());
    ArmController c(model);
    ArmControllerParams p;
    p.ic = cfg.params;
    p.ic.load.payload_mass = 2.0;
    p.ma_enabled = ma_on;
    EXPECT_TRUE(c.configure(p));
    robot::ArmState s;
    s.q = robot::panda::kHome;
    ArmCommand cmd;
    ArmControllerOutput out;
    long calls = 0;
    {
      HeapGuard guard;
      ASSERT_TRUE(c.reset(s, cfg.initial_switches));
      cmd.x_d = c.startPose();
      cmd.x_d.p.z() -= 0.1;
      cmd.switches = cfg.initial_switches;
      for (int k = 0; k < 1000; ++k) {
        s.q[0] = 0.05 * std::sin(0.002 * k);
        s.qd[0] = 0.1 * std::cos(0.002 * k);
        cmd.switches.postural = (k / 200) % 2 == 0;
        c.update(s, cmd, out);
      }
      calls = static_cast<long>(guard.count());
    }
    EXPECT_EQ(calls, 0) << "MA " << (ma_on ? "on" : "off");
  }
}

}  // namespace
}  // namespace fictel::replica
