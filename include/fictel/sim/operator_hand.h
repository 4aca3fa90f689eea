// A simulated operator holding the haptic device: the hand is a spring-damper (translational and
// rotational) pulling the handle toward the pose the operator intends, plus a grasp force and
// button presses. What the operator intends is a scripted function of time supplied by the
// scenario (KeyframeScript below, or any function returning an OperatorIntent).
//
//   f_hand = g·K·(p_int − p) + √g·D·(v_int − v)            (capped at max_force_N)
//   τ_hand = g·K_r·log(R_int·Rᵀ) + √g·D_r·(ω_int − ω)      (capped at max_torque_Nm)
// g ≥ 1 is the intent's grip (co-contraction; 1 relaxed).
//   F_grasp = K_g·L·(s_int − s)                            (L: the device's finger travel; the
//                                                          device's gripper damping damps it)
//
// The hand feels the device: the wrench the handle exerts on the hand is −(f_hand, τ_hand)
// (feltWrench()). At rest it equals the wrench the device renders, which is what pushes the
// handle away from the intended pose. update() never allocates and never throws.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fictel/master/haptic_device.h>
#include <fictel/math/se3.h>
#include <fictel/math/status.h>
#include <fictel/sim/haptic_device_sim.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {

/// What the operator wants at one instant.
struct OperatorIntent {
  math::Pose pose_D;            ///< intended handle pose in the device frame D
  Vec6 twist_D = Vec6::Zero();  ///< its rate [m/s; rad/s] (the damper's reference)
  double grasp = 0.0;           ///< intended grasp, 0 open … 1 closed
  std::uint32_t buttons = 0;    ///< master::DeviceButton bits held down
  /// Co-contraction ≥ 1: the hand's stiffnesses × grip, its dampers × √grip (the damping ratio
  /// kept); 1 relaxed (reactive_operator.h sets it).
  double grip = 1.0;
};

struct OperatorHandParams {
  double stiffness_linear = 300.0;  ///< K [N/m] > 0
  double damping_linear = 10.0;     ///< D [N·s/m] ≥ 0
  double stiffness_angular = 1.0;   ///< K_r [N·m/rad] > 0
  double damping_angular = 0.02;    ///< D_r [N·m·s/rad] ≥ 0
  double grasp_stiffness = 300.0;   ///< K_g [N/m of finger travel] > 0
  double gripper_travel_m = 0.03;   ///< L [m] > 0, the device's finger travel
  double max_force_N = 40.0;        ///< what a hand can push [N] > 0
  double max_torque_Nm = 1.5;       ///< what a wrist can twist [N·m] > 0
  double max_grasp_force_N = 20.0;  ///< what fingers can squeeze [N] > 0

  /// Empty when valid, else a message naming "<prefix>.<field>".
  std::string validate(const std::string& prefix = "operator_hand") const;
};

class OperatorHand {
 public:
  OperatorHand() = default;
  /// Throws SimError naming the bad field.
  explicit OperatorHand(const OperatorHandParams& params);
  Status configure(const OperatorHandParams& params);

  /// One tick: the hand's action on the device given the intent and the device's current state.
  /// A non-finite intent or state, or a grip below 1, gives no action (zero wrench, buttons
  /// released) and a fault.
  HandAction update(const OperatorIntent& intent, const master::HapticDeviceState& device);

  /// Wrench the handle exerts on the hand [N; N·m] in D (= −the hand's action).
  Vec6 feltWrench() const { return -last_.wrench_D; }
  const HandAction& lastAction() const { return last_; }
  /// Energy held by the hand's springs at the last update [J] (translation, rotation, grasp).
  double springEnergy() const { return spring_energy_; }
  std::uint64_t faultCount() const { return faults_; }
  const OperatorHandParams& params() const { return params_; }

 private:
  OperatorHandParams params_{};
  HandAction last_{};
  double spring_energy_ = 0.0;
  std::uint64_t faults_ = 0;
};

/// One pose the operator passes through.
struct IntentKeyframe {
  double time_s = 0.0;
  math::Pose pose_D;
  double grasp = 0.0;
  std::uint32_t buttons = 0;  ///< held from this keyframe until the next one
};

/// Piecewise intent: position linear, orientation slerp, grasp linear between keyframes; buttons
/// step at each keyframe; held constant before the first and after the last. The intended twist is
/// the segment's constant rate. at() never allocates.
class KeyframeScript {
 public:
  KeyframeScript() = default;
  /// Throws SimError naming the bad keyframe (times strictly increasing, finite,
  /// unit quaternions, grasp in [0, 1], at least one keyframe).
  explicit KeyframeScript(std::vector<IntentKeyframe> keyframes);
  Status configure(std::vector<IntentKeyframe> keyframes);

  OperatorIntent at(double t) const;
  const std::vector<IntentKeyframe>& keyframes() const { return frames_; }

 private:
  std::vector<IntentKeyframe> frames_;
};

}  // namespace fictel::sim
