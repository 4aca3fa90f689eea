#include <algorithm>
#include <cmath>

#include <fictel/math/param_check.h>
#include <fictel/replica/force_control.h>

namespace fictel::replica {

Status ForceControl::configure(const ForceControlParams& p, double dt, std::string_view prefix) {
  if (auto e = params::checkFields(prefix, {{"mass_kg", p.mass_kg, true},
                                            {"damping_ns_m", p.damping_ns_m, true},
                                            {"max_force_n", p.max_force_n, true},
                                            {"max_speed_m_s", p.max_speed_m_s, true},
                                            {"max_offset_m", p.max_offset_m, true},
                                            {"release_time_s", p.release_time_s, true}});
      !e.empty()) {
    return Status::fromMessage(e);
  }
  if (auto e = params::checkNonNegative(prefix, "dt", dt, true); !e.empty()) {
    return Status::fromMessage(e);
  }
  params_ = p;
  dt_ = dt;
  configured_ = true;
  return reset();
}

Status ForceControl::reset() {
  x_.setZero();
  v_.setZero();
  out_ = {};
  out_.status = configured_ ? ForceControlStatus::kOff : ForceControlStatus::kNotConfigured;
  if (!configured_) return Status::invalid("force_control: reset before configure");
  return {};
}

const ForceControlOutput& ForceControl::update(const ForceControlInput& in) noexcept {
  if (!configured_) {
    out_ = {};
    return out_;
  }
  const ForceControlParams& p = params_;
  const bool finite = in.h_d_W.allFinite() && in.h_e_W.allFinite();
  const std::uint8_t axes = in.enabled && finite ? in.axes : std::uint8_t{0};
  bool saturated = false, tracking = false;
  out_.force_error_W.setZero();
  for (int i = 0; i < 3; ++i) {
    if (axes & (1u << i)) {
      tracking = true;
      const double h_d = std::clamp(in.h_d_W[i], -p.max_force_n, p.max_force_n);
      saturated = saturated || h_d != in.h_d_W[i];
      const double e = h_d + in.h_e_W[i];  // h_d − f, f = −h_e
      out_.force_error_W[i] = e;
      // Semi-implicit: v⁺ = (v + dt·e/M)/(1 + dt·D/M), stable for any step.
      double v = (v_[i] + dt_ * e / p.mass_kg) / (1.0 + dt_ * p.damping_ns_m / p.mass_kg);
      if (std::abs(v) > p.max_speed_m_s) {
        v = std::copysign(p.max_speed_m_s, v);
        saturated = true;
      }
      double x = x_[i] + dt_ * v;
      if (std::abs(x) > p.max_offset_m) {  // anti-windup: no velocity into the bound
        x = std::copysign(p.max_offset_m, x);
        v = 0.0;
        saturated = true;
      }
      x_[i] = x;
      v_[i] = v;
    } else {
      // Back to the operator's pose: first order, at most at max_speed (continuous).
      const double step = std::clamp(-x_[i] * dt_ / p.release_time_s, -p.max_speed_m_s * dt_,
                                     p.max_speed_m_s * dt_);
      x_[i] += step;
      v_[i] = step / dt_;
    }
  }
  out_.offset_W = x_;
  out_.velocity_W = v_;
  out_.torque_axes_ignored = in.enabled && (in.axes & 0x38u) != 0;
  out_.status = !finite     ? ForceControlStatus::kInvalidInput
                : !tracking ? ForceControlStatus::kOff
                : saturated ? ForceControlStatus::kSaturated
                            : ForceControlStatus::kActive;
  return out_;
}

}  // namespace fictel::replica
