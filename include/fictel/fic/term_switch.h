// Online on/off switch of one superimposed controller term. A passive term switched in or out at
// once would still be stable, but its torque would jump; ramping its weight over a short time keeps
// the command smooth (and inside the robot's torque-rate limit) whatever the operator does.
#pragma once

#include <algorithm>

namespace fictel::fic {

class TermSwitch {
 public:
  /// ramp_s: time [s] to go fully on or off (0 switches at once); dt: control period [s].
  void configure(double ramp_s, double dt) { step_ = ramp_s > 0.0 ? dt / ramp_s : 1.0; }
  void reset(bool on) {
    on_ = on;
    weight_ = on ? 1.0 : 0.0;
  }
  void request(bool on) { on_ = on; }
  /// Advances one cycle; returns the weight in [0, 1] to apply to the term.
  double update() {
    weight_ = on_ ? std::min(1.0, weight_ + step_) : std::max(0.0, weight_ - step_);
    return weight_;
  }
  bool requested() const { return on_; }
  double weight() const { return weight_; }

 private:
  double step_ = 1.0;
  double weight_ = 0.0;
  bool on_ = false;
};

}  // namespace fictel::fic
