// The one-arm replica the cycle benchmarks time (replica_cycle_1arm, replica_cycle_dds): the
// Panda model, the gains of configs/gains.yaml with a declared 1 kg tool, and a target that
// circles 5 cm around the start with a slow far reach (unreachable in part, so the MA's bounds
// bind part of the time: the QP sees both inactive and active constraint sets).
#pragma once

#include <cmath>

#include <fictel/config/gains.h>
#include <fictel/replica/arm_controller.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

#include "must_succeed.h"

namespace fictel::bench {

inline math::Pose movingTarget(const math::Pose& start, double t) {
  math::Pose x = start;
  const double w = 2.0 * M_PI * 0.5;
  x.p += 0.05 * Vec3(std::cos(w * t) - 1.0, std::sin(w * t), 0.0);
  const double reach = std::fmod(t, 4.0) < 1.0 ? 0.6 : 0.0;
  x.p.x() += reach;
  x.q =
      (Quat(Eigen::AngleAxisd(0.3 * std::sin(0.5 * w * t), Vec3::UnitZ())) * start.q).normalized();
  return x;
}

class OneArmReplica {
 public:
  OneArmReplica() : model_(FICTEL_SOURCE_DIR "/models/panda.xml"), controller_(model_) {
    const auto cfg = config::readInteraction(
        config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"), 1e-3);
    replica::ArmControllerParams params;
    params.ic = cfg.params;
    params.ic.load.payload_mass = 1.0;  // a declared tool: the payload terms are evaluated too
    mustSucceed(controller_.configure(params));
    s_.q = robot::panda::kHome;
    mustSucceed(controller_.reset(s_, cfg.initial_switches));
    cmd_.switches = cfg.initial_switches;
    start_ = controller_.startPose();
  }

  /// Advances the target by 1 ms and makes the "measured" arm trail the adapted state (the IC
  /// model sees a new q every tick); then `timed` is called around the controller's update.
  template <class Timed>
  void tick(Timed&& timed) {
    t_ += 1e-3;
    cmd_.x_d = movingTarget(start_, t_);
    s_.q = 0.9 * s_.q + 0.1 * out_.ma.q_adapted;
    s_.qd = out_.ma.qd_adapted;
    if (t_ < 2e-3) s_.q = robot::panda::kHome;
    timed([&] { controller_.update(s_, cmd_, out_); });
  }
  const replica::ArmControllerOutput& output() const { return out_; }

 private:
  robot::MujocoArmModel model_;
  replica::ArmController controller_;
  robot::ArmState s_;
  replica::ArmCommand cmd_;
  replica::ArmControllerOutput out_;
  math::Pose start_;
  double t_ = 0.0;
};

}  // namespace fictel::bench
