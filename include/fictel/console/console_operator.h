// The operator at the console: what the page's keyboard, mouse or gamepad asks of the hand that
// holds the (simulated) haptic device. A drive is a velocity of the intended handle pose,
// integrated every 1 ms cycle and kept inside the device's workspace; "engage" performs the
// gesture the operator state machine wants (close the grasp, then press the engage button, then
// return to the operator's grasp); "clutch" is held like the pedal. The hand (sim/operator_hand.h)
// then pulls the handle toward the intent and feels what the device renders.
// Everything here is fixed-size: apply() and intent() never allocate and never throw.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <fictel/console/console_input.h>
#include <fictel/math/se3.h>
#include <fictel/sim/operator_hand.h>

namespace fictel::console {

struct ConsoleOperatorParams {
  double speed_linear_m_s = 0.04;    ///< full-scale drive speed of the handle [m/s] > 0
  double speed_angular_rad_s = 0.5;  ///< full-scale drive rate [rad/s] > 0
  double workspace_radius_m = 0.07;  ///< the intent stays in this sphere about the centre [m] > 0
  double engage_close_s = 0.25;      ///< the gesture: grasp closed this long [s] > 0 ...
  double engage_press_s = 0.05;      ///< ... then the engage button this long [s] > 0
  double initial_grasp = 0.5;        ///< the operator's grasp until the page sets one, [0, 1]

  /// Empty when valid, else a message naming "<prefix>.<field>".
  std::string validate(const std::string& prefix = "console.operator") const;
};

class ConsoleOperator {
 public:
  /// Throws std::invalid_argument naming the bad field.
  explicit ConsoleOperator(const ConsoleOperatorParams& params);

  /// One input of the page at now_s [s]. Inputs that are not the hand's (switches, the force
  /// target, stop and reset) are ignored here.
  void apply(const ConsoleInput& in, double now_s);
  /// The intent for the cycle at now_s, advancing the drive by dt [s].
  sim::OperatorIntent intent(double now_s, double dt);

  const math::Pose& intendedPose() const { return pose_; }
  double grasp() const { return grasp_; }
  bool clutchHeld() const;
  bool engaging(double now_s) const { return now_s < engage_end_s_; }
  const ConsoleOperatorParams& params() const { return params_; }

 private:
  ConsoleOperatorParams params_;
  math::Pose pose_;  // intended handle pose in D
  // The drive and clutch of each input source (the page, a space mouse): the drive is their sum,
  // each component clamped to [-1, 1]; the clutch is held while any source holds it.
  std::array<Vec3, kInputSources> v_{Vec3::Zero(), Vec3::Zero()}, w_{Vec3::Zero(), Vec3::Zero()};
  double grasp_ = 0.5;
  std::array<bool, kInputSources> clutch_{};
  double engage_start_s_ = -1.0, engage_end_s_ = -1.0;
};

}  // namespace fictel::console
