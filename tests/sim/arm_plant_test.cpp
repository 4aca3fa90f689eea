// The simulated Panda in torque mode: holding under gravity compensation, command refusal and
// brakes, reflexes, friction, the F/T reading, energy, multi-arm scenes and real-time behaviour.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/sim/arm_plant.h>

#include "alloc_counter.h"
#include "plant_test_util.h"

namespace fictel::sim {
namespace {

using robot::panda::kHome;
using testing::HoldController;

ArmPlantConfig defaultConfig() {
  return ArmPlantConfig{};
}

TEST(ArmPlant, HoldsItsPoseUnderGravityCompensation) {
  // The home pose and random poses clear of the floor (no contact to push the arm).
  std::mt19937 rng(41);
  double worst = 0.0;
  int held = 0;
  for (int attempt = 0; held < 5 && attempt < 50; ++attempt) {
    ArmPlantConfig cfg = defaultConfig();
    if (attempt > 0) {
      for (int i = 0; i < kArmDof; ++i) {
        std::uniform_real_distribution<double> u(robot::panda::kQMin[i] + 0.2,
                                                 robot::panda::kQMax[i] - 0.2);
        cfg.arms[0].initial_q[i] = u(rng);
      }
    }
    ArmPlant plant(cfg);
    if (plant.data().ncon > 0) continue;
    ++held;
    const JointVec q0 = plant.state().q;
    for (int k = 0; k < 2000; ++k) {
      ASSERT_TRUE(plant.step(JointVec::Zero()))
          << "pose " << held << ": " << plant.fault().message();
    }
    EXPECT_NEAR(plant.time(), 2.0, 1e-9);
    const double drift = (plant.state().q - q0).cwiseAbs().maxCoeff();
    worst = std::max(worst, drift);
    EXPECT_LT(drift, 1e-6) << "pose " << held;
  }
  EXPECT_EQ(held, 5);
  std::printf(
      "[measured] zero command, gravity compensation on, 2 s, %d poses: max drift %.3g rad\n", held,
      worst);
}

TEST(ArmPlant, FallsWithoutGravityCompensation) {
  ArmPlantConfig cfg = defaultConfig();
  cfg.gravity_compensation = false;
  ArmPlant plant(cfg);
  const int link1 = mj_name2id(&plant.model(), mjOBJ_BODY, "link1");
  const double z0 = plant.data().subtree_com[3 * link1 + 2];
  for (int k = 0; k < 200; ++k) plant.step(JointVec::Zero());
  EXPECT_GT((plant.state().q - kHome).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_LT(plant.data().subtree_com[3 * link1 + 2], z0 - 1e-3);  // the arm's COM went down
}

TEST(ArmPlant, MeasuredTorqueAtRestIsTheModelsGravity) {
  ArmPlant plant(defaultConfig());
  robot::MujocoArmModel model(testing::pandaModelPath());
  robot::ArmData data = model.makeData();
  plant.step(JointVec::Zero());
  model.compute(kHome, JointVec::Zero(), data);
  EXPECT_LE((plant.state().tau_measured - data.gravity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(plant.appliedTorques().friction, JointVec::Zero());  // friction is zero at rest
}

struct RefusalCase {
  const char* what;
  int joint;     // 0-based
  double value;  // commanded torque on that joint, from zero
  FaultKind kind;
  const char* reason;
};

class ArmPlantRefusal : public ::testing::TestWithParam<RefusalCase> {};

TEST_P(ArmPlantRefusal, RefusesLatchesAndBrakes) {
  const RefusalCase c = GetParam();
  // Let the arm move first (no compensation: it falls) so the brakes have something to stop.
  ArmPlantConfig cfg = defaultConfig();
  cfg.gravity_compensation = false;
  ArmPlant plant(cfg);
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(plant.step(JointVec::Zero()));
  ASSERT_GT(plant.state().qd.cwiseAbs().maxCoeff(), 0.05);

  JointVec bad = JointVec::Zero();
  bad[c.joint] = c.value;
  const JointVec q_at_fault = plant.state().q;
  EXPECT_FALSE(plant.step(bad));
  ASSERT_TRUE(plant.faulted());
  EXPECT_EQ(plant.fault().kind, c.kind);
  EXPECT_EQ(plant.fault().joint, c.joint + 1);
  EXPECT_EQ(plant.fault().message(), c.reason);
  EXPECT_EQ(plant.state().tau_commanded, JointVec::Zero());  // the bad command was not taken

  // Every later command is refused, valid or not, and the arm stays where it was.
  double max_dev = 0.0;
  for (int k = 0; k < 1000; ++k) {
    EXPECT_FALSE(plant.step(JointVec::Constant(0.0005 * (k + 1))));
    max_dev = std::max(max_dev, (plant.state().q - q_at_fault).cwiseAbs().maxCoeff());
    if (k >= 100) {
      EXPECT_LT((plant.state().q - q_at_fault).cwiseAbs().maxCoeff(), 1e-5) << k;
      EXPECT_LT(plant.state().qd.cwiseAbs().maxCoeff(), 1e-6) << k;
    }
  }
  EXPECT_EQ(plant.state().tau_commanded, JointVec::Zero());
  EXPECT_EQ(plant.appliedTorques().motor, JointVec::Zero());
  EXPECT_LT(max_dev, 1e-4);
  EXPECT_EQ(plant.fault().message(), c.reason);  // the first reason stays
  std::printf("[measured] %s: braked arm, max deviation %.3g rad over 1 s\n", c.what, max_dev);
}

INSTANTIATE_TEST_SUITE_P(
    Commands, ArmPlantRefusal,
    ::testing::Values(RefusalCase{"nan", 1, std::numeric_limits<double>::quiet_NaN(),
                                  FaultKind::kNonFiniteTorque, "joint 2 torque nan is not finite"},
                      RefusalCase{"inf", 6, -std::numeric_limits<double>::infinity(),
                                  FaultKind::kNonFiniteTorque, "joint 7 torque -inf is not finite"},
                      RefusalCase{"over_limit", 4, 12.5, FaultKind::kTorqueLimit,
                                  "joint 5 torque 12.5 Nm exceeds 12 Nm"},
                      RefusalCase{"over_rate", 2, 1.52, FaultKind::kTorqueRateLimit,
                                  "joint 3 torque rate 1520 Nm/s exceeds 1000 Nm/s"}),
    [](const ::testing::TestParamInfo<RefusalCase>& p) { return std::string(p.param.what); });

TEST(ArmPlant, TorqueRampsUpToTheRateLimitAreAccepted) {
  // A triangle wave on every joint whose slope is the rate (±5 Nm: small enough that the wrist
  // does not reach its velocity limit).
  for (const double rate : {999.0, 1000.0}) {
    ArmPlant plant(defaultConfig());
    const double dt = plant.timestep();
    JointVec tau = JointVec::Zero();
    double peak = 0.0;
    for (int k = 0; k < 100; ++k) {
      const double dir = ((k + 5) / 10) % 2 == 0 ? 1.0 : -1.0;
      tau += JointVec::Constant(dir * rate * dt);
      ASSERT_TRUE(plant.step(tau))
          << rate << " Nm/s, step " << k << ": " << plant.fault().message();
      peak = std::max(peak, plant.appliedTorques().motor.cwiseAbs().minCoeff());
    }
    EXPECT_EQ(plant.state().tau_commanded, tau);
    EXPECT_GT(peak, 4.9);  // every joint swung through ±5 Nm
  }
  ArmPlant plant(defaultConfig());
  EXPECT_TRUE(plant.step(JointVec::Constant(0.5)));
  JointVec over = JointVec::Constant(0.5);
  over[3] += 1.001;  // 1001 Nm/s
  EXPECT_FALSE(plant.step(over));
  EXPECT_EQ(plant.fault().kind, FaultKind::kTorqueRateLimit);
  EXPECT_EQ(plant.fault().joint, 4);
}

TEST(ArmPlant, VelocityReflexTrips) {
  ArmPlant plant(defaultConfig());
  JointVec tau = JointVec::Zero();
  bool ok = true;
  for (int k = 0; k < 5000 && ok; ++k) {
    tau[0] = std::min(40.0, tau[0] + 0.9);
    ok = plant.step(tau);
  }
  ASSERT_FALSE(ok);
  EXPECT_EQ(plant.fault().kind, FaultKind::kVelocityLimit) << plant.fault().message();
  EXPECT_EQ(plant.fault().joint, 1);
  EXPECT_GT(std::abs(plant.fault().value), robot::panda::kQdMax[0]);
  EXPECT_EQ(std::string(plant.fault().message()).rfind("joint 1 velocity ", 0), 0u);
}

TEST(ArmPlant, PositionReflexTrips) {
  ArmPlantConfig cfg = defaultConfig();
  cfg.arms[0].initial_q[3] = robot::panda::kQMax[3] - 0.02;
  ArmPlant plant(cfg);
  JointVec tau = JointVec::Zero();
  bool ok = true;
  for (int k = 0; k < 2000 && ok; ++k) {
    tau[3] = std::min(3.0, tau[3] + 0.5);
    ok = plant.step(tau);
  }
  ASSERT_FALSE(ok);
  EXPECT_EQ(plant.fault().kind, FaultKind::kPositionLimit) << plant.fault().message();
  EXPECT_EQ(plant.fault().joint, 4);
  EXPECT_GT(plant.fault().value, robot::panda::kQMax[3]);
  EXPECT_NE(plant.fault().message().find("outside [-3.0718, -0.0698] rad"), std::string::npos)
      << plant.fault().message();
}

TEST(ArmPlant, FrictionOpposesMotionAndDissipates) {
  ArmPlantConfig cfg = defaultConfig();
  cfg.arms[0].initial_qd << 0.4, -0.3, 0.5, 0.3, -0.6, 0.5, 0.8;
  robot::MujocoArmModel model(testing::pandaModelPath());
  robot::ArmData data = model.makeData();
  ArmPlant plant(cfg);
  double energy = testing::kineticEnergy(model, data, plant.state());
  const double e0 = energy;
  for (int k = 0; k < 2000; ++k) {
    const JointVec qd = plant.state().qd;
    ASSERT_TRUE(plant.step(JointVec::Zero())) << plant.fault().message();
    const JointVec& f = plant.appliedTorques().friction;  // applied as −f
    for (int i = 0; i < kArmDof; ++i) {
      EXPECT_GE(f[i] * qd[i], 0.0) << "joint " << i + 1 << " step " << k;
    }
    const double e = testing::kineticEnergy(model, data, plant.state());
    // Gravity is compensated exactly: only friction (and integration error) changes the energy.
    EXPECT_LE(e, energy + 1e-4 * e0) << k;
    energy = e;
  }
  EXPECT_LT(energy, 0.5 * e0);
}

TEST(ArmPlant, TotalEnergyIsConservedWithoutFrictionInZeroGravity) {
  ArmPlantConfig cfg = defaultConfig();
  cfg.friction = false;
  cfg.gravity_compensation = false;
  cfg.arms[0].initial_q << 0.0, 0.0, 0.0, -1.57, 0.0, 1.87, 0.0;
  cfg.arms[0].initial_qd << 0.3, -0.2, 0.3, 0.25, -0.3, 0.3, 0.4;
  robot::MjModelPtr m = robot::loadMjModel(testing::pandaModelPath());
  mju_zero(m->opt.gravity, 3);
  ArmPlant plant(*m, cfg);
  robot::MujocoArmModel model(*m);
  robot::ArmData data = model.makeData();
  const double e0 = testing::kineticEnergy(model, data, plant.state());
  double max_rel = 0.0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(plant.step(JointVec::Zero())) << plant.fault().message();
    max_rel =
        std::max(max_rel, std::abs(testing::kineticEnergy(model, data, plant.state()) - e0) / e0);
  }
  std::printf("[measured] zero gravity, no friction, 2 s: max |E - E0|/E0 = %.3g (E0 = %.4g J)\n",
              max_rel, e0);
  EXPECT_LT(max_rel, 5e-3);  // semi-implicit Euler at 1 ms: bounded O(dt) energy error
}

TEST(ArmPlant, ForceTorqueSensorReadsThePushOnTheTool) {
  ArmPlant plant(defaultConfig());
  const int ee = plant.siteId("ee"), ft = plant.siteId("ft_sensor");
  ASSERT_GE(ee, 0);
  HoldController hold(kHome);
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(plant.step(hold(plant.state())));
  const Vec6 at_rest = plant.state().wrench_flange;
  std::printf("[measured] no contact, at rest: |wrench| = %.3g\n", at_rest.norm());
  EXPECT_LT(at_rest.norm(), 1e-9);

  const Vec3 push(10.0, 0.0, 0.0);
  ASSERT_TRUE(plant.setExternalWrench(ee, (Vec6() << push, Vec3::Zero()).finished()));
  for (int k = 0; k < 4000; ++k) ASSERT_TRUE(plant.step(hold(plant.state())));
  const Vec6 w = plant.state().wrench_flange;
  const Vec3 lever = Eigen::Map<const Vec3>(plant.data().site_xpos + 3 * ee) -
                     Eigen::Map<const Vec3>(plant.data().site_xpos + 3 * ft);
  const double f_rel = (w.head<3>() - push).norm() / push.norm();
  const double m_rel = (w.tail<3>() - lever.cross(push)).norm() / (lever.norm() * push.norm());
  std::printf(
      "[measured] 10 N push at ee, settled: force rel. error %.3g, moment rel. error %.3g\n", f_rel,
      m_rel);
  EXPECT_LT(f_rel, 1e-6);
  EXPECT_LT(m_rel, 1e-6);

  // A push on link 7 (the flange site is on link 7, not on the tool) does not load the sensor.
  plant.clearExternalWrenches();
  ASSERT_TRUE(
      plant.setExternalWrench(plant.siteId("flange"), (Vec6() << push, Vec3::Zero()).finished()));
  for (int k = 0; k < 4000; ++k) ASSERT_TRUE(plant.step(hold(plant.state())));
  EXPECT_LT(plant.state().wrench_flange.norm(), 1e-5);
}

TEST(ArmPlant, TheFirstSensorReadingIsThatOfAHeldArm) {
  // Before any step the arm is held by the firmware's gravity compensation, so the F/T sensor
  // reads no contact (not the tool's weight, as an arm in free fall would).
  const ArmPlant plant(defaultConfig());
  EXPECT_LT(plant.state().wrench_flange.norm(), 1e-9);
}

TEST(ArmPlant, RawSensorIsTheForceLink7ExertsOnTheTool) {
  // The documented sign: holding still, link 7 carries the tool's weight: R·F_s = −m_tool g⃗.
  ArmPlant plant(defaultConfig());
  for (int k = 0; k < 10; ++k) plant.step(JointVec::Zero());
  const mjModel& m = plant.model();
  const int ft = plant.siteId("ft_sensor");
  const int adr = m.sensor_adr[mj_name2id(&m, mjOBJ_SENSOR, "ft_force")];
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(plant.data().site_xmat +
                                                                         9 * ft);
  const Vec3 f_world = R * Eigen::Map<const Vec3>(plant.data().sensordata + adr);
  const double m_tool = m.body_subtreemass[mj_name2id(&m, mjOBJ_BODY, "tool")];
  EXPECT_NEAR((f_world - Vec3(0, 0, m_tool * 9.81)).norm(), 0.0, 1e-9);
}

TEST(ArmPlant, BadConfigurationThrowsNamingTheField) {
  auto message = [](const ArmPlantConfig& cfg) -> std::string {
    try {
      ArmPlant plant(cfg);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no exception";
  };
  ArmPlantConfig cfg = defaultConfig();
  cfg.model_path = "/no/such/model.xml";
  EXPECT_NE(message(cfg).find("/no/such/model.xml"), std::string::npos) << message(cfg);
  cfg = defaultConfig();
  cfg.arms[0].initial_q[3] = 0.1;
  EXPECT_NE(message(cfg).find("arms[0].initial_q[3]"), std::string::npos) << message(cfg);
  cfg = defaultConfig();
  cfg.arms[0].prefix = "left_";
  EXPECT_NE(message(cfg).find("left_joint1"), std::string::npos) << message(cfg);
  cfg = defaultConfig();
  cfg.arms.push_back(cfg.arms[0]);
  EXPECT_NE(message(cfg).find("repeats a prefix"), std::string::npos) << message(cfg);
  cfg = defaultConfig();
  cfg.friction_model.phi2[5] = -1.0;
  EXPECT_NE(message(cfg).find("friction_model.phi2[5]"), std::string::npos) << message(cfg);
  cfg = defaultConfig();
  cfg.arms.clear();
  EXPECT_NE(message(cfg).find("arms"), std::string::npos) << message(cfg);
}

TEST(ArmPlant, TwoArmsInOneWorldFaultIndependently) {
  ArmPlantConfig cfg = defaultConfig();
  cfg.model_path = testing::bimanualModelPath();
  cfg.arms = {ArmSetup{"left_", kHome, JointVec::Zero()},
              ArmSetup{"right_", kHome, JointVec::Zero()}};
  ArmPlant plant(cfg);
  ASSERT_EQ(plant.numArms(), 2);
  std::array<JointVec, 2> tau{JointVec::Zero(), JointVec::Zero()};
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(plant.step(tau));
  EXPECT_LT((plant.state(0).q - kHome).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((plant.state(1).q - kHome).cwiseAbs().maxCoeff(), 1e-6);

  tau[1][2] = 5.0;  // right arm: 5000 Nm/s
  EXPECT_FALSE(plant.step(tau));
  EXPECT_FALSE(plant.faulted(0));
  EXPECT_TRUE(plant.faulted(1));
  EXPECT_EQ(plant.fault(1).message(),
            "arm 'right_': joint 3 torque rate 5000 Nm/s exceeds 1000 Nm/s");

  // The left arm still obeys commands; the right one is braked.
  HoldController hold(kHome);
  for (int k = 0; k < 200; ++k) {
    tau[0] = JointVec::Zero();
    tau[0][0] = std::min(2.0, 0.01 * k);
    plant.step(tau);
  }
  EXPECT_GT(std::abs(plant.state(0).q[0] - kHome[0]), 1e-3);
  EXPECT_FALSE(plant.faulted(0));
  EXPECT_LT((plant.state(1).q - kHome).cwiseAbs().maxCoeff(), 1e-5);

  // A wrong number of commands faults both.
  EXPECT_FALSE(plant.step(JointVec::Zero()));
  EXPECT_EQ(plant.fault(0).kind, FaultKind::kCommandCount);
}

TEST(ArmPlant, StepsAreDeterministicAndDoNotAllocate) {
  ArmPlantConfig cfg = defaultConfig();
  cfg.arms[0].initial_qd << 0.1, 0.2, -0.1, 0.1, 0.3, -0.2, 0.1;
  ArmPlant a(cfg), b(cfg);
  const int ee = a.siteId("ee");
  JointVec tau = JointVec::Zero();
  fictel::testing::AllocationGuard guard;
  for (int k = 0; k < 500; ++k) {
    tau[1] = 2.0 * std::sin(0.01 * k);
    a.setExternalWrench(ee, (Vec6() << 0.0, 0.0, -1.0, 0.0, 0.0, 0.0).finished());
    b.setExternalWrench(ee, (Vec6() << 0.0, 0.0, -1.0, 0.0, 0.0, 0.0).finished());
    ASSERT_TRUE(a.step(tau));
    ASSERT_TRUE(b.step(tau));
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_EQ(a.state().q, b.state().q);
  EXPECT_EQ(a.state().qd, b.state().qd);
  EXPECT_EQ(a.state().wrench_flange, b.state().wrench_flange);
  EXPECT_EQ(a.state().tau_measured, b.state().tau_measured);
}

}  // namespace
}  // namespace fictel::sim
