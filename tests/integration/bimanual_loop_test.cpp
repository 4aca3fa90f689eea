// Two Pandas in one MuJoCo world (models/two_pandas.xml) under the BimanualController, gains of
// configs/gains.yaml, each arm's controller model 5 % off the plant's masses. The hands face each
// other across a (virtual, massless) object at (0.5, 0, 0.4). Every cycle is checked against the
// robots' limits (the plant faults on any torque, torque-rate, joint or speed violation), and the
// property users care about: coordination and the relative controller switched at random instants
// keep the grasp and the object where it is asked to be, with no jump in the commands.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include <fictel/config/gains.h>
#include <fictel/replica/bimanual_controller.h>
#include <fictel/replica/motion_adaptation_ik.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/mujoco_arm_mount.h>
#include <fictel/robot/mujoco_model_mismatch.h>
#include <fictel/robot/panda_limits.h>
#include <fictel/sim/arm_plant.h>

#include "alloc_counter.h"

namespace fictel::replica {
namespace {

constexpr const char* kTwoPandas = FICTEL_SOURCE_DIR "/models/two_pandas.xml";
constexpr const char* kPrefix[2] = {"left_", "right_"};

// The grasp configuration of both arms: hands 10 cm apart facing each other along y.
std::array<JointVec, 2> graspConfiguration(const MotionAdaptationParams& ma) {
  std::array<JointVec, 2> q;
  for (int h = 0; h < 2; ++h) {
    const robot::MujocoArmModel model(kTwoPandas, kPrefix[h]);
    robot::ArmData d = model.makeData();
    model.compute(robot::panda::kHome, JointVec::Zero(), d);
    const math::Pose home = d.sitePose(model.siteId("ee"));
    const double side = h == 0 ? 1.0 : -1.0;
    const math::Pose target{
        Vec3(0.5, side * 0.05, 0.4),
        (Quat(Eigen::AngleAxisd(-side * M_PI / 2, Vec3::UnitX())) * home.q).normalized()};
    EXPECT_TRUE(solvePoseByAdaptation(ma, model, robot::panda::kHome, target, q[h]).ok());
  }
  return q;
}

class TwoArmLoop {
 public:
  TwoArmLoop() {
    const config::ArmControllerConfig ac = config::readArmController(
        config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"), 1e-3);
    params_.arm = ac.params;
    params_.coordination.squeeze_force = 0.0;  // nothing between the hands: no wrench to plan
    switches_ = ac.initial_switches;
    const std::array<JointVec, 2> q = graspConfiguration(params_.arm.ma);
    sim::ArmPlantConfig pc;
    pc.model_path = kTwoPandas;
    pc.arms = {sim::ArmSetup{"left_", q[0], JointVec::Zero()},
               sim::ArmSetup{"right_", q[1], JointVec::Zero()}};
    plant_ = std::make_unique<sim::ArmPlant>(pc);
    for (int h = 0; h < 2; ++h) {
      // Each arm's own model (robot/mujoco_arm_mount.h), 5 % off in masses and CoMs.
      robot::MjModelPtr identified = robot::armModelAsMounted(FICTEL_SOURCE_DIR "/models/panda.xml",
                                                              plant_->model(), kPrefix[h]);
      const int root =
          identified
              ->body_rootid[identified->jnt_bodyid[robot::MujocoArmJoints::resolve(*identified, "")
                                                       .joint_id[0]]];
      robot::perturbArmInertia(*identified, root, {0.05, 0.05, static_cast<std::uint64_t>(h + 1)});
      model_[h] = std::make_unique<robot::MujocoArmModel>(*identified);
    }
    controller_ = std::make_unique<BimanualController>(*model_[0], *model_[1]);
    EXPECT_TRUE(controller_->configure(params_).ok());
    EXPECT_TRUE(controller_->reset(states(), switches_).ok());
    for (int h = 0; h < 2; ++h) {
      command_.arm[h].x_d = controller_->arm(h).startPose();
      command_.arm[h].switches = switches_;
    }
  }

  std::array<robot::ArmState, 2> states() const { return {plant_->state(0), plant_->state(1)}; }

  // One cycle; false once the plant faulted. Records the largest torque step.
  bool step() {
    controller_->update(states(), command_, out_);
    const std::array<JointVec, 2> tau{out_.arm[0].tau, out_.arm[1].tau};
    for (int h = 0; h < 2; ++h) {
      max_torque_step = std::max(max_torque_step, (tau[h] - last_tau_[h]).cwiseAbs().maxCoeff());
    }
    last_tau_ = tau;
    return plant_->step(tau);
  }

  // The measured hands' relative pose against the grasp they had at the start [m].
  double graspDrift() const {
    const math::Pose now = measuredTcp(0).inverse() * measuredTcp(1);
    return (now.p - start_grasp_.p).norm();
  }
  math::Pose measuredTcp(int h) const {
    robot::ArmData d = model_[h]->makeData();
    model_[h]->compute(plant_->state(h).q, JointVec::Zero(), d);
    return d.sitePose(model_[h]->siteId("ee"));
  }
  math::Pose midpoint() const {
    const math::Pose l = measuredTcp(0), r = measuredTcp(1);
    return {0.5 * (l.p + r.p), l.q};
  }
  void recordStartGrasp() { start_grasp_ = measuredTcp(0).inverse() * measuredTcp(1); }

  BimanualControllerParams params_;
  InteractionSwitches switches_;
  std::unique_ptr<sim::ArmPlant> plant_;
  std::array<std::unique_ptr<robot::MujocoArmModel>, 2> model_;
  std::unique_ptr<BimanualController> controller_;
  BimanualCommand command_;
  BimanualControllerOutput out_;
  double max_torque_step = 0.0;

 private:
  std::array<JointVec, 2> last_tau_{JointVec::Zero(), JointVec::Zero()};
  math::Pose start_grasp_;
};

TEST(BimanualLoop, CoordinatedCarryKeepsTheGraspAndEveryLimit) {
  TwoArmLoop loop;
  loop.command_.relative_cartesian = true;  // on (and ramped in) before the object moves
  for (int k = 0; k < 800; ++k) ASSERT_TRUE(loop.step());
  loop.recordStartGrasp();
  const Vec3 c = loop.midpoint().p;
  loop.command_.object = {0.0, c};
  loop.command_.object_d = {c, Quat::Identity()};
  loop.command_.coordination = true;
  double drift = 0.0;
  for (int k = 0; k < 4000; ++k) {  // 4 s: 6 cm over, up and a 0.3 rad turn, 1 s each way
    const double t = 1e-3 * k, s = std::min(1.0, t);
    loop.command_.object_d.p = c + s * Vec3(0.03, 0.03, 0.03);
    loop.command_.object_d.q = Quat(Eigen::AngleAxisd(0.3 * s, Vec3::UnitZ()));
    ASSERT_TRUE(loop.step()) << "plant fault at t = " << t << ": "
                             << loop.plant_->fault(0).message() << loop.plant_->fault(1).message();
    ASSERT_TRUE(loop.out_.coordinated);
    ASSERT_EQ(loop.out_.coordination.status, MotionAdaptationStatus::ok);
    drift = std::max(drift, loop.graspDrift());
  }
  std::printf("coordinated carry: grasp drift %.2f mm at most, object %.2f mm off at the end\n",
              1e3 * drift, 1e3 * (loop.midpoint().p - loop.command_.object_d.p).norm());
  // The object (the hands' midpoint) got there and the hands held their grasp on the way.
  EXPECT_LT((loop.midpoint().p - loop.command_.object_d.p).norm(), 5e-3);
  EXPECT_LT(drift, 3e-3);
  EXPECT_LT(loop.out_.coordination.closure_error.head<3>().norm(), 1e-4);
}

// The object's target moves on a 3 cm circle at 0.2 Hz turning ±0.2 rad; independent, each arm is
// sent its hand's place on that same target, so a switch changes who adapts, not where to go.
struct SwitchingRun {
  double drift = 0.0, object_error = 0.0, max_torque_step = 0.0;
  int switches = 0;
  std::size_t allocations = 0;
};

enum class Coupling { kBoth, kNone, kSwitching };

SwitchingRun runWithSwitches(Coupling coupling) {
  const bool switching = coupling == Coupling::kSwitching;
  TwoArmLoop loop;
  SwitchingRun run;
  for (int k = 0; k < 300; ++k) EXPECT_TRUE(loop.step());
  loop.recordStartGrasp();
  const Vec3 c = loop.midpoint().p;
  const math::Pose object0{c, Quat::Identity()};
  std::array<math::Pose, 2> hand_in_object;
  for (int h = 0; h < 2; ++h) hand_in_object[h] = object0.inverse() * loop.measuredTcp(h);
  loop.command_.object = {0.0, c};
  loop.command_.coordination = coupling == Coupling::kBoth;
  loop.command_.relative_cartesian = coupling == Coupling::kBoth;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> gap(50, 700);  // 50–700 ms between switches
  int next = gap(rng);
  loop.max_torque_step = 0.0;
  for (int k = 0; k < 8000; ++k) {
    const double t = 1e-3 * k, w = 2.0 * M_PI * 0.2;
    const math::Pose target{c + 0.03 * Vec3(std::cos(w * t) - 1.0, std::sin(w * t), 0.0),
                            Quat(Eigen::AngleAxisd(0.2 * std::sin(w * t), Vec3::UnitZ()))};
    loop.command_.object_d = target;
    for (int h = 0; h < 2; ++h) loop.command_.arm[h].x_d = target * hand_in_object[h];
    if (switching && --next == 0) {
      next = gap(rng);
      ++run.switches;
      bool& which = rng() % 2 ? loop.command_.coordination : loop.command_.relative_cartesian;
      which = !which;
    }
    {
      fictel::testing::AllocationGuard guard;
      EXPECT_TRUE(loop.step()) << "plant fault at tick " << k;
      run.allocations += guard.count();
    }
    if (k % 50 == 0) {
      run.drift = std::max(run.drift, loop.graspDrift());
      run.object_error = std::max(run.object_error, (loop.midpoint().p - target.p).norm());
    }
  }
  run.max_torque_step = loop.max_torque_step;
  return run;
}

TEST(BimanualLoop, SwitchingAtRandomInstantsKeepsLimitsGraspAndObject) {
  const SwitchingRun both = runWithSwitches(Coupling::kBoth);  // coordinated + relative throughout
  const SwitchingRun none = runWithSwitches(Coupling::kNone);  // two independent arms throughout
  const SwitchingRun run = runWithSwitches(Coupling::kSwitching);
  ASSERT_FALSE(HasFailure());
  std::printf(
      "random switching while carrying: %d switches; grasp drift %.2f mm (coupled "
      "throughout %.2f, uncoupled %.2f), object %.2f mm off (%.2f, %.2f), largest torque "
      "step %.3f Nm (%.3f, %.3f)\n",
      run.switches, 1e3 * run.drift, 1e3 * both.drift, 1e3 * none.drift, 1e3 * run.object_error,
      1e3 * both.object_error, 1e3 * none.object_error, run.max_torque_step, both.max_torque_step,
      none.max_torque_step);
  EXPECT_EQ(run.allocations, 0u) << "the two-arm cycle allocated";
  EXPECT_GE(run.switches, 15);
  // Switching makes nothing worse than either mode held throughout: the object follows its
  // target as well, the grasp drifts no more than with no coupling at all, and no cycle's torque
  // changes more (no jump).
  const double worst_object = std::max(both.object_error, none.object_error);
  EXPECT_LT(run.object_error, worst_object + 1e-3);
  EXPECT_LT(run.drift, std::max(both.drift, none.drift) + 1e-3);
  EXPECT_LT(run.max_torque_step, std::max(both.max_torque_step, none.max_torque_step) + 0.05);
  // And coupled, the hands hold the grasp far better than uncoupled.
  EXPECT_LT(both.drift, 0.5 * none.drift);
}

TEST(BimanualLoop, TheRelativeControllerPullsTheHandsBackToTheirGrasp) {
  TwoArmLoop loop;
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(loop.step());
  loop.recordStartGrasp();
  loop.command_.relative_cartesian = true;
  for (int k = 0; k < 600; ++k) ASSERT_TRUE(loop.step());  // ramped in, grasp re-referenced
  // Someone pushes the right hand 10 N along +y (apart) for a second.
  const int site = loop.plant_->siteId("right_ee");
  loop.plant_->setExternalWrench(site, (Vec6() << 0.0, 10.0, 0.0, 0.0, 0.0, 0.0).finished());
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(loop.step());
  const double pushed_with = loop.graspDrift();
  loop.plant_->clearExternalWrenches();
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(loop.step());
  // The relative term resisted (its wrenches oppose the push on both hands) and let go after.
  TwoArmLoop without;
  for (int k = 0; k < 900; ++k) ASSERT_TRUE(without.step());
  without.recordStartGrasp();
  without.plant_->setExternalWrench(without.plant_->siteId("right_ee"),
                                    (Vec6() << 0.0, 10.0, 0.0, 0.0, 0.0, 0.0).finished());
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(without.step());
  std::printf(
      "10 N push apart: hands moved %.2f mm with the relative term, %.2f mm without; "
      "%.3f mm after release\n",
      1e3 * pushed_with, 1e3 * without.graspDrift(), 1e3 * loop.graspDrift());
  EXPECT_LT(pushed_with, 0.9 * without.graspDrift());
  EXPECT_LT(loop.graspDrift(), 1e-3);
}

}  // namespace
}  // namespace fictel::replica
