// An operator who regulates what they feel, as a therapist leaning on a patient's arm or a
// sonographer holding a probe on tissue does: on top of a scripted path (KeyframeScript) the hand's
// intended position is moved along a chosen direction n until the handle pushes back with a chosen
// force. With human limits (Jagacinski & Flach; Burdet et al. 2001 for arm stiffness):
//
//   push(t) = −n·f_felt(t − T_r)                what the hand felt T_r ago (reaction time)
//   e_f'    = 2π f_b · ((F* − push) − e_f)      voluntary force control is slow (bandwidth f_b)
//   o'      = k_f · e_f · n                     lean in while the push is short of F*, ease off
//                                               beyond it, |k_f·e_f| ≤ max_lean_speed (a hand
//                                               nearing tissue goes slowly); |o| ≤ max_offset
//
// Without a force goal the lean o returns to zero over release_s. Grip: when the handle moves on
// its own (|v_handle − v_intended| above grip_onset_speed, as felt T_r ago) the arm co-contracts:
// the hand's stiffness scale rises toward max_grip within grip_rise_s and relaxes to 1 over
// grip_relax_s once the handle is still (OperatorIntent::grip). The passive OperatorHand alone
// stays the worst case for stability tests; this is the operator of the clinical scenarios.
// update() never allocates and never throws.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <fictel/master/haptic_device.h>
#include <fictel/math/status.h>
#include <fictel/math/types.h>
#include <fictel/sim/operator_hand.h>

namespace fictel::sim {

/// What the operator wants to feel at one instant.
struct ForceGoal {
  bool active = false;
  Vec3 direction_D = Vec3::UnitZ();  ///< n: the way the hand leans (device frame), unit
  double felt_force_N = 0.0;         ///< F* ≥ 0: how hard the handle should push back along −n
};

struct ReactiveOperatorParams {
  double reaction_time_s = 0.2;  ///< T_r [s] in [0, 1]: humans 0.15–0.25 s
  double bandwidth_hz = 1.5;     ///< f_b [Hz] > 0: voluntary force control ≈ 1–2 Hz
  double force_gain = 0.01;      ///< k_f [m/(N·s)] > 0: how fast the hand leans per newton short
  double max_offset_m = 0.1;     ///< [m] > 0: the lean's reach from the scripted path
  double max_lean_speed_m_s = 0.05;  ///< [m/s] > 0: how fast the hand leans at most
  double release_s = 0.5;            ///< [s] > 0: the lean returns over this once the goal is off
  double max_grip = 4.0;           ///< ≥ 1: co-contracted stiffness / relaxed (300 → 1200 N/m)
  double grip_onset_speed = 0.05;  ///< [m/s] > 0: the handle moving on its own this fast
  double grip_rise_s = 0.1;        ///< [s] > 0: co-contraction time constant
  double grip_relax_s = 1.0;       ///< [s] > 0: relaxation time constant

  /// Empty when valid, else a message naming "<prefix>.<field>".
  std::string validate(const std::string& prefix = "operator") const;
};

class ReactiveOperator {
 public:
  ReactiveOperator() = default;
  /// Validates and sizes the reaction-time buffer (the only allocation); "" or the message.
  Status configure(const ReactiveOperatorParams& params, double dt);
  /// Forgets what was felt; no lean, relaxed grip.
  void reset();

  /// One tick: the scripted intent, the goal, the force the hand feels now (OperatorHand::
  /// feltWrench, force part) and the device's state. Returns the intent with the lean added and
  /// the grip set. A non-finite input is ignored for this tick (the last lean and grip are kept)
  /// and counted.
  OperatorIntent update(const OperatorIntent& scripted, const ForceGoal& goal,
                        const Vec3& felt_force_D, const master::HapticDeviceState& device);

  const Vec3& lean() const { return offset_; }  ///< o [m], device frame
  double grip() const { return grip_; }
  /// The push along −n the operator acts on now (felt reaction_time_s ago) [N].
  double perceivedPush() const { return perceived_push_; }
  std::size_t faults() const { return faults_; }
  const ReactiveOperatorParams& params() const { return params_; }

 private:
  struct Felt {
    Vec3 force = Vec3::Zero();
    double self_motion = 0.0;  // |v_handle − v_intended| [m/s]
  };
  ReactiveOperatorParams params_{};
  double dt_ = 1e-3;
  std::vector<Felt> history_;  // ring buffer, reaction_time_s long
  std::size_t head_ = 0;
  Vec3 offset_ = Vec3::Zero();
  double error_filtered_ = 0.0;
  double grip_ = 1.0;
  double perceived_push_ = 0.0;
  std::size_t faults_ = 0;
};

}  // namespace fictel::sim
