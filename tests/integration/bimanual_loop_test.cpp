// Two Pandas in one MuJoCo world (models/two_pandas.xml) under the BimanualController, gains of
// configs/gains.yaml, each arm's controller model 5 % off the plant's masses. The hands face each
// other across a (virtual, massless) object at (0.5, 0, 0.4). Every cycle is checked against the
// robots' limits (the plant faults on any torque, torque-rate, joint or speed violation), and the
// property users care about: coordination and the relative controller switched at random instants
// keep the grasp and the object where it is asked to be, with no jump in the commands.
#include <cmath>
#include <limits>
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
  const robot::MujocoArmModel left(kTwoPandas, kPrefix[0]), right(kTwoPandas, kPrefix[1]);
  std::array<JointVec, 2> q;
  const Status s =
      solveFacingHands(ma, {&left, &right}, robot::panda::kHome, Vec3(0.5, 0.0, 0.4), 0.05, q);
  EXPECT_TRUE(s.ok()) << s.message();
  return q;
}

class TwoArmLoop {
 public:
  /// `scene`: the two-arm world (with or without an object); `squeeze` [N]: what each hand aims
  /// to press an object with (0: nothing between the hands, no wrench to plan).
  explicit TwoArmLoop(const char* scene = kTwoPandas, double squeeze = 0.0) {
    const config::ArmControllerConfig ac = config::readArmController(
        config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"), 1e-3);
    params_.arm = ac.params;
    params_.coordination.contact.squeeze_force = squeeze;
    switches_ = ac.initial_switches;
    const std::array<JointVec, 2> q = graspConfiguration(params_.arm.ma);
    sim::ArmPlantConfig pc;
    pc.model_path = scene;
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

TEST(BimanualLoop, BadCommandsNeverMoveTheArmsUnsafely) {
  TwoArmLoop loop;
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(loop.step());
  const std::array<math::Pose, 2> start{loop.measuredTcp(0), loop.measuredTcp(1)};
  // A coordination request with a non-finite object is refused: the arms stay independent.
  loop.command_.object = {std::nan(""), loop.midpoint().p};
  loop.command_.object_d = {loop.midpoint().p, Quat::Identity()};
  loop.command_.coordination = true;
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(loop.step());
  EXPECT_FALSE(loop.out_.coordinated);
  EXPECT_GE(loop.out_.engage_failures, 1);
  // Coordinated, a NaN object target is rejected and the last one kept; NaN arm targets and
  // wrenches are rejected by each IC.
  loop.command_.object = {0.0, loop.midpoint().p};
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(loop.step());
  ASSERT_TRUE(loop.out_.coordinated);
  loop.command_.object_d.p.x() = std::numeric_limits<double>::infinity();
  loop.command_.arm[1].wrench_extra[2] = std::nan("");
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(loop.step()) << "fault at tick " << k;
  EXPECT_TRUE(loop.out_.coordination.target_rejected);
  for (int h = 0; h < 2; ++h) {
    EXPECT_LT((loop.measuredTcp(h).p - start[h].p).norm(), 2e-3) << h;
    EXPECT_TRUE(loop.out_.arm[h].tau.allFinite()) << h;
  }
}

struct Lift {
  double rise = 0.0, slip = 0.0, tilt = 0.0, squeeze = 0.0, up = 0.0;
};

// models/scenes/bimanual_box.xml: a 0.2 kg box, friction 1, between the hands (0.4 mm gaps) on a
// pedestal. Coordinated with the relative term on, the hands squeeze it (`squeeze` N planned per
// hand, for a declared mass of `mass` kg), lift the object's target 5 cm in 1 s and hold it 2 s.
Lift liftBox(double squeeze, double mass) {
  TwoArmLoop loop(FICTEL_SOURCE_DIR "/models/scenes/bimanual_box.xml", squeeze);
  const mjModel& m = loop.plant_->model();
  const int box = mj_name2id(&m, mjOBJ_BODY, "box");
  EXPECT_GE(box, 0);
  auto boxPose = [&] {
    const mjData& d = loop.plant_->data();
    return math::Pose{
        Eigen::Map<const Vec3>(d.xpos + 3 * box),
        Quat(d.xquat[4 * box], d.xquat[4 * box + 1], d.xquat[4 * box + 2], d.xquat[4 * box + 3])};
  };
  Lift lift;
  for (int k = 0; k < 300; ++k) EXPECT_TRUE(loop.step());
  const math::Pose box0 = boxPose();
  loop.command_.object = {mass, box0.p};
  loop.command_.object_d = {box0.p, Quat::Identity()};
  loop.command_.coordination = true;
  loop.command_.relative_cartesian = true;
  for (int k = 0; k < 1000; ++k) EXPECT_TRUE(loop.step());  // the squeeze fades in over 0.5 s
  const math::Pose in_hand0 = loop.measuredTcp(0).inverse() * boxPose();
  for (int k = 0; k < 3000; ++k) {
    loop.command_.object_d.p = box0.p + Vec3(0.0, 0.0, 0.05 * std::min(1.0, 1e-3 * k));
    EXPECT_TRUE(loop.step()) << "fault at tick " << k << ": " << loop.plant_->fault(0).message()
                             << loop.plant_->fault(1).message();
    const math::Pose in_hand = loop.measuredTcp(0).inverse() * boxPose();
    lift.slip = std::max(lift.slip, (in_hand.p - in_hand0.p).norm());
  }
  const math::Pose box1 = boxPose();
  const BimanualArmOutput& left = loop.out_.coordination.arm[0];
  lift.rise = box1.p.z() - box0.p.z();
  lift.tilt = box1.q.angularDistance(box0.q);
  lift.squeeze = (left.x_adapted.q * Vec3::UnitZ()).dot(left.wrench.head<3>());
  lift.up = left.wrench[2];
  return lift;
}

TEST(BimanualLoop, LiftsABoxOffItsPedestalWithoutLettingItSlip) {
  const Lift lift = liftBox(3.0, 0.2);
  const Lift cones = liftBox(0.0, 0.2);  // no squeeze asked: the friction cones set it
  const Lift none = liftBox(0.0, 0.0);   // nothing declared: no wrench planned
  ASSERT_FALSE(HasFailure());
  std::printf(
      "box lift: rose %.1f mm of 50, slipped %.2f mm in the hand, tilted %.3f rad, "
      "planned squeeze %.2f N and %.2f N up per hand; with no squeeze asked %.2f N planned, "
      "rose %.1f mm; with nothing declared rose %.1f mm\n",
      1e3 * lift.rise, 1e3 * lift.slip, lift.tilt, lift.squeeze, lift.up, cones.squeeze,
      1e3 * cones.rise, 1e3 * none.rise);
  EXPECT_GT(lift.rise, 0.045);
  EXPECT_LT(lift.slip, 3e-3);
  EXPECT_LT(lift.tilt, 0.05);
  EXPECT_NEAR(lift.squeeze, 3.0, 0.01);
  EXPECT_NEAR(lift.up, 0.5 * 0.2 * 9.81, 0.05);  // each hand carries half the weight
  // Asked for no squeeze, the MA plans what its friction model (μ = 0.4) needs, and that holds.
  EXPECT_NEAR(cones.squeeze, 0.2 * 9.81 / (2 * 0.4), 0.05);
  EXPECT_GT(cones.rise, 0.045);
  // The planned wrenches are what holds it: with none the hands lift off without it.
  EXPECT_LT(none.rise, 0.01);
}

}  // namespace
}  // namespace fictel::replica
