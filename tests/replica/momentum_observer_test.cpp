// The momentum observer and the tool wrench estimator on a simulated Panda whose model is exact
// (the mismatch, the sensor offsets and the tolerances of the issue are tested in
// tests/integration/wrench_sensing_test.cpp): contract (configure / reset / update), the
// first-order response, friction never entering (τ_J is link side), the tare, no allocation.
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include <fictel/replica/tool_wrench_estimator.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/sim/arm_plant.h>

#include "alloc_counter.h"

namespace fictel::replica {
namespace {

constexpr const char* kModel = FICTEL_SOURCE_DIR "/models/panda.xml";
constexpr double kDt = 1e-3;
constexpr double kDamping = 3.0;  // [Nm·s/rad]

struct FreeArm {
  sim::ArmPlant plant{sim::ArmPlantConfig{}};
  robot::MujocoArmModel model{plant.model()};  // the plant's own model: exact
  robot::ArmData data = model.makeData();
  ToolWrenchEstimator est;

  explicit FreeArm(const ToolWrenchParams& params = {}) {
    model.compute(plant.state().q, plant.state().qd, data);
    EXPECT_TRUE(est.configure(params, model, kDt).ok());
    EXPECT_TRUE(est.reset(data, plant.state()).ok());
  }
  // One step with a joint damper as command (the firmware holds gravity; the damper keeps a
  // pushed arm below its speed reflex), then the estimator on the new state.
  const Vec6& step() {
    EXPECT_TRUE(plant.step(JointVec(-kDamping * plant.state().qd))) << plant.fault().message();
    model.compute(plant.state().q, plant.state().qd, data);
    return est.update(data, plant.state());
  }
};

TEST(MomentumObserver, ConfigureRefusesBadValuesByName) {
  MomentumObserver o;
  MomentumObserverParams p;
  p.gain = 0.0;
  Status s = o.configure(p, kDt);
  EXPECT_NE(s.message().find("wrench_observer.gain"), std::string::npos) << s.message();
  p.gain = 1500.0;  // K_O·dt ≥ 1: the discrete residual would ring
  s = o.configure(p, kDt);
  EXPECT_NE(s.message().find("wrench_observer.gain"), std::string::npos) << s.message();
  p = {};
  p.tare_window_s = std::nan("");
  EXPECT_NE(o.configure(p, kDt).message().find("tare_window_s"), std::string::npos);
  EXPECT_FALSE(
      o.reset(robot::MujocoArmModel(kModel).makeData(), robot::ArmState{}).ok());  // unconfigured

  robot::MujocoArmModel model(kModel);
  ToolWrenchEstimator e;
  ToolWrenchParams w;
  w.site = "no_such_site";
  EXPECT_NE(e.configure(w, model, kDt).message().find("wrench_observer.site"), std::string::npos);
  w = {};
  w.jacobian_damping = -1.0;
  EXPECT_NE(e.configure(w, model, kDt).message().find("jacobian_damping"), std::string::npos);
}

TEST(MomentumObserver, BeforeResetItReportsZeroAndANonFiniteStateIsSkipped) {
  robot::MujocoArmModel model(kModel);
  robot::ArmData data = model.makeData();
  model.compute(JointVec::Zero(), JointVec::Zero(), data);
  MomentumObserver o;
  ASSERT_TRUE(o.configure({}, kDt).ok());
  robot::ArmState s;
  s.tau_measured.setConstant(3.0);
  EXPECT_EQ(o.update(data, s), JointVec::Zero());
  s.q[2] = std::nan("");
  EXPECT_FALSE(o.reset(data, s).ok());
  s.q[2] = 0.0;
  ASSERT_TRUE(o.reset(data, s).ok());
  const JointVec before = o.externalTorque();
  s.qd[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(o.update(data, s), before);
  EXPECT_EQ(o.rejectedUpdates(), 1);
}

TEST(MomentumObserver, AStepPushIsSeenAsAFirstOrderResponseWithFrictionOn) {
  // The arm is free (a joint damper as command, gravity held by the firmware, Gaz friction on):
  // a 10 N push moves it, the estimate follows the push as 1 − (1 − K_O·dt)^k although the arm
  // accelerates and the joints' friction acts (τ_J is measured after it).
  ToolWrenchParams first_order;
  first_order.observer.filter_gain = 0.0;  // the observer alone
  FreeArm s(first_order);
  for (int k = 0; k < 50; ++k) s.step();
  EXPECT_LT(s.est.wrench().norm(), 1e-6) << s.est.wrench().transpose();
  const Vec6 push = (Vec6() << 6.0, -4.0, 6.93, 0.0, 0.0, 0.0).finished();  // |f| = 10 N
  ASSERT_TRUE(s.plant.setExternalWrench(s.plant.siteId("ee"), push));
  const double k_o = s.est.params().observer.gain;
  double worst = 0.0;
  for (int k = 1; k <= 150; ++k) {
    const Vec6& h = s.step();
    const double expected = 1.0 - std::pow(1.0 - k_o * kDt, k);  // the discrete first order
    worst = std::max(worst, (h.head<3>() - expected * push.head<3>()).norm());
  }
  std::printf(
      "[measured] exact model, free arm pushed 10 N: worst deviation from the first-order "
      "response %.3f N over 150 ms (arm speed %.2f rad/s)\n",
      worst, s.plant.state().qd.norm());
  EXPECT_LT(worst, 0.1);
  EXPECT_LT(s.est.wrench().tail<3>().norm(), 0.1);  // a force through the site: no moment
}

TEST(MomentumObserver, TheTareZeroesAConstantOffsetAndKeepsThePush) {
  sim::ArmPlantConfig cfg;
  cfg.sensor_noise.tau_offset << 0.3, -0.5, 0.2, 0.4, -0.15, 0.1, -0.08;
  sim::ArmPlant plant(cfg);
  robot::MujocoArmModel model(plant.model());
  robot::ArmData data = model.makeData();
  model.compute(plant.state().q, plant.state().qd, data);
  ToolWrenchEstimator est;
  ASSERT_TRUE(est.configure({}, model, kDt).ok());
  ASSERT_TRUE(est.reset(data, plant.state()).ok());
  // Untared, the offsets read as a wrench of a few N.
  EXPECT_GT(est.wrench().head<3>().norm(), 0.5);
  est.startTare();
  EXPECT_TRUE(est.taring());
  EXPECT_EQ(est.wrench(), Vec6::Zero());
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(plant.step(JointVec::Zero()));
    model.compute(plant.state().q, plant.state().qd, data);
    est.update(data, plant.state());
  }
  EXPECT_FALSE(est.taring());
  // A sensor that reads δ too much is, to the dynamics, an external torque of −δ.
  EXPECT_LE((est.observer().tareOffset() + cfg.sensor_noise.tau_offset).cwiseAbs().maxCoeff(),
            1e-6);
  EXPECT_LT(est.wrench().norm(), 1e-5);
}

TEST(MomentumObserver, UpdateDoesNotAllocate) {
  FreeArm s;
  ASSERT_TRUE(s.plant.setExternalWrench(s.plant.siteId("ee"), Vec6::Constant(2.0)));
  for (int k = 0; k < 10; ++k) s.step();
  std::size_t allocations = 0;
  for (int k = 0; k < 200; ++k) {
    s.plant.step(JointVec(-kDamping * s.plant.state().qd));
    s.model.compute(s.plant.state().q, s.plant.state().qd, s.data);
    fictel::testing::AllocationGuard guard;
    s.est.update(s.data, s.plant.state());
    if (k == 100) s.est.startTare();
    allocations += guard.count();
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace fictel::replica
