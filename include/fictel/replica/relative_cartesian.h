// The relative Cartesian controller of two arms (the IC's fifth term, on only in bimanual work):
// an NLPD (fic/nlpd.h) on the right hand's pose in the left hand's frame, so the hands keep
// their grasp of a shared object whatever each arm's own tracking does.
//
// With T_R* = T_L·T_LR (T_LR the grasp) and A = [I −[p_R* − p_L]×; 0 I] the map of the left
// hand's twist to the twist of a point rigidly carried by it,
//   x̃ = T_R* ⊖ T_R,   ν_rel = ν_R − A·ν_L,   h = NLPD(x̃, −ν_rel, ν_rel),
//   w_R = h,   w_L = −Aᵀh
// (wrenches at each control site, world). The pair's power is w_Rᵀν_R + w_Lᵀν_L = hᵀν_rel: the
// NLPD's own port, so the term is as passive as the NLPD (its stored energy + the arms' kinetic
// energy never grows from it), and it applies no net wrench to a held object — it squeezes or
// stretches, never carries. Switched online through a ramp over `switch_ramp_s`; switched on from
// off, it first takes the hands' present relative pose as the grasp, so the ramp scales a spring
// that starts relaxed (a ramp over a stretched spring would inject up to its energy).
#pragma once

#include <cmath>
#include <string>

#include <fictel/fic/nlpd.h>
#include <fictel/fic/term_switch.h>
#include <fictel/math/param_table.h>
#include <fictel/math/se3.h>
#include <fictel/math/status.h>

namespace fictel::replica {

struct RelativeCartesianParams {
  fic::NlpdParams nlpd = defaultNlpd();
  double switch_ramp_s = 0.5;  ///< [s] on/off ramp

  static fic::NlpdParams defaultNlpd();
  std::string validate(const std::string& prefix = "bimanual.relative") const;
};

template <class P, class V>
requires params::Describes<P, RelativeCartesianParams>
void describeParams(P& p, V& v) {
  describeParams(p.nlpd, v);
  v(p.switch_ramp_s, {"switch_ramp_s", "s", params::kNonNegative, "its on/off ramp"});
}

struct RelativeCartesianOutput {
  Vec6 wrench_left = Vec6::Zero();   ///< w_L [N, Nm] at the left control site, world
  Vec6 wrench_right = Vec6::Zero();  ///< w_R
  Vec6 pose_error = Vec6::Zero();    ///< x̃ [m, rad]
  double weight = 0.0;               ///< the ramp's weight in [0, 1]
};

class RelativeCartesianController {
 public:
  Status configure(const RelativeCartesianParams& params, double dt);
  /// Sets the grasp (the right hand's pose in the left's frame), clears the NLPD's state and
  /// sets the term fully on or off. Refuses a non-finite or degenerate pose, changing nothing.
  Status reset(const math::Pose& grasp_lr, bool on);
  /// One cycle from the measured control-site poses and twists (world). `on` requests the term;
  /// its weight ramps. Non-finite input: zero wrenches, state kept. No allocation, no throw.
  const RelativeCartesianOutput& update(const math::Pose& x_left, const Vec6& twist_left,
                                        const math::Pose& x_right, const Vec6& twist_right,
                                        bool on);

  /// Closes the grasp it holds by `closing` [m] (replica/grasp_closing.h), counted from the
  /// closing at its last reference (a switch-on re-references it relaxed). Non-finite: ignored.
  void setClosing(double closing) {
    if (std::isfinite(closing)) closing_ = closing;
  }
  /// The grasp it holds now: its reference closed by the closing since.
  math::Pose grasp() const;
  /// Energy held by the NLPD's springs [J].
  double storedEnergy() const { return nlpd_.storedEnergy(); }
  const RelativeCartesianOutput& output() const { return out_; }

 private:
  RelativeCartesianParams params_;
  fic::Nlpd nlpd_;
  fic::TermSwitch ramp_;
  math::Pose grasp_lr_;
  double closing_ = 0.0, closing_at_reference_ = 0.0;
  bool configured_ = false;
  RelativeCartesianOutput out_;
};

}  // namespace fictel::replica
