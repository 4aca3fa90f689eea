// The squeeze of a coordinated grasp closed on the hands' own force sensors (the FC's job for an
// object held by two hands): on a compliant object the planned wrenches alone do not set the
// squeeze — the hands' position control holds them where the grasp was taken, and a harder
// squeeze needs them closer. So an admittance closes or opens the grasp (replica/grasp_closing.h)
// until the measured squeeze f̂ is the desired f_d:
//   D·ḋ = clamp(f_d, 0, max_force) − f̂,   |ḋ| ≤ max_rate,   |d| ≤ max_closing
// With contact stiffness k_c (the object and the hands' compliance in series, per unit of closing)
// the loop's pole is k_c/D: on two soft domes (k_c ≈ 300 N/m) with D = 100 N·s/m, 3 rad/s, well
// under a tactile sensor's rate. Off (or on a non-finite f̂) the closing returns to zero with
// time constant release_time, at most at max_rate: the grasp as it was taken. No allocation, no
// throw in update().
#pragma once

#include <string>
#include <string_view>

#include <fictel/math/param_table.h>
#include <fictel/math/status.h>

namespace fictel::replica {

struct SqueezeControlParams {
  double damping_ns_m = 100.0;  ///< D [N·s/m] > 0
  double max_force_n = 10.0;    ///< f_d is clipped to [0, this] [N]
  double max_rate_m_s = 0.005;  ///< |ḋ| [m/s]
  double max_closing_m = 0.01;  ///< |d| [m]: how far the loop may move the hands
  double release_time_s = 0.5;  ///< [s] off: d returns to zero
};

template <class P, class V>
requires params::Describes<P, SqueezeControlParams>
void describeParams(P& p, V& v) {
  using params::kPositive;
  v(p.damping_ns_m,
    {"damping_ns_m", "Ns/m", kPositive, "D: D·ḋ = f_d − f̂, the grasp's admittance"});
  v(p.max_force_n, {"max_force_n", "N", kPositive, "the desired squeeze is clipped to this"});
  v(p.max_rate_m_s, {"max_rate_m_s", "m/s", kPositive, "the closing's rate bound"});
  v(p.max_closing_m, {"max_closing_m", "m", kPositive, "how far it may move the hands"});
  v(p.release_time_s, {"release_time_s", "s", kPositive, "off, the closing returns over this"});
}

struct SqueezeControlOutput {
  double closing = 0.0;  ///< d [m]: BimanualCommand::grasp_closing
  double rate = 0.0;     ///< ḋ [m/s]
  double error = 0.0;    ///< f_d − f̂ [N] while active, else 0
  bool active = false;
  bool saturated = false;  ///< a bound (rate, closing) is in effect
};

class SqueezeControl {
 public:
  /// Messages name "<prefix>.<field>".
  Status configure(const SqueezeControlParams& params, double dt,
                   std::string_view prefix = "squeeze_control");
  void reset();
  /// One tick: `enabled` the loop on, f_d and f̂ [N]. No allocation, no throw.
  const SqueezeControlOutput& update(bool enabled, double desired_n, double measured_n) noexcept;
  const SqueezeControlOutput& output() const { return out_; }
  const SqueezeControlParams& params() const { return params_; }

 private:
  SqueezeControlParams params_;
  double dt_ = 1e-3;
  bool configured_ = false;
  SqueezeControlOutput out_;
};

}  // namespace fictel::replica
