#include <algorithm>
#include <cmath>

#include <fictel/math/param_check.h>
#include <fictel/replica/force_control.h>

namespace fictel::replica {
namespace {

// Σλᵏ·Δtarget² [m²] below which the target has hardly moved and ρ̂ is held: a sustained
// 0.7 mm/s over a 0.2 s window.
constexpr double kMinExcitation_m2 = 1e-10;

}  // namespace

Status ForceControl::configure(const ForceControlParams& p, double dt, std::string_view prefix) {
  if (auto e = params::checkDeclared(p, prefix); !e.empty()) return Status::fromMessage(e);
  if (auto e = params::checkNonNegative(prefix, "max_offset_m", p.max_offset_m, true); !e.empty()) {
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
  rate_.setZero();
  yield_num_.setZero();
  yield_den_.setZero();
  yield_.setZero();
  damping_.setZero();
  target_step_.setZero();
  primed_ = false;
  tracked_axes_ = 0;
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
  const bool finite = in.h_d_W.allFinite() && in.h_e_W.allFinite() && in.stiffness_W.allFinite() &&
                      in.p_d_W.allFinite() && in.v_d_W.allFinite() && in.tool_W.allFinite();
  const std::uint8_t axes = in.enabled && finite ? in.axes : std::uint8_t{0};
  const double forget = std::exp(-dt_ / p.yield_window_s);
  bool saturated = false, tracking = false;
  out_.force_error_W.setZero();
  for (int i = 0; i < 3; ++i) {
    if (axes & (1u << i)) {
      tracking = true;
      // The target holds still against the operator's motion (an axis entering the FC starts
      // from where the target is), then the admittance moves it.
      const bool entering = (tracked_axes_ & (1u << i)) == 0;
      const double held = entering ? x_[i] : x_[i] - (in.p_d_W[i] - p_d_prev_[i]);
      // ρ̂: the tool's displacement regressed on the target's (the last tick's move, seen now).
      if (entering) {
        yield_num_[i] = yield_den_[i] = yield_[i] = 0.0;
      } else {
        const double d_target = target_step_[i];  // the last tick's, which the tool answered
        const double d_tool = in.tool_W[i] - tool_prev_[i];
        yield_num_[i] = forget * yield_num_[i] + d_tool * d_target;
        yield_den_[i] = forget * yield_den_[i] + d_target * d_target;
        if (yield_den_[i] > kMinExcitation_m2) {
          yield_[i] = std::clamp(yield_num_[i] / yield_den_[i], 0.0, p.max_yield);
        }
      }
      const double h_d = std::clamp(in.h_d_W[i], -p.max_force_n, p.max_force_n);
      saturated = saturated || h_d != in.h_d_W[i];
      const double e = h_d + in.h_e_W[i];  // h_d − f, f = −h_e
      out_.force_error_W[i] = e;
      // D_i = max(D, k̂_s/ω_c), M_i = M·D_i/D (the second pole D/M unchanged).
      const double k_series = std::max(0.0, in.stiffness_W[i]) * (1.0 - yield_[i]);
      const double damping = std::max(p.damping_ns_m, k_series / p.contact_bandwidth_rad_s);
      const double mass = p.mass_kg * damping / p.damping_ns_m;
      // A stiffer surface met (D rising) keeps the damper's force D·v, not the velocity: the
      // admittance must not carry the speed of a soft stretch into a stiff one.
      const double carried =
          entering || damping <= damping_[i] ? v_[i] : v_[i] * damping_[i] / damping;
      damping_[i] = damping;
      out_.damping_W[i] = damping;
      // Semi-implicit: v⁺ = (v + dt·e/M)/(1 + dt·D/M), stable for any step.
      double v = (carried + dt_ * e / mass) / (1.0 + dt_ * damping / mass);
      if (std::abs(v) > p.max_speed_m_s) {
        v = std::copysign(p.max_speed_m_s, v);
        saturated = true;
      }
      double x = held + dt_ * v;
      double rate = v - in.v_d_W[i];  // the target moves at v
      if (std::abs(x) > p.max_offset_m) {
        // The envelope: the operator's command drags the target along; no velocity into it.
        x = std::copysign(p.max_offset_m, x);
        v = 0.0;
        rate = 0.0;
        saturated = true;
      }
      x_[i] = x;
      v_[i] = v;
      rate_[i] = rate;
    } else {
      out_.damping_W[i] = 0.0;
      // Back to the operator's pose: first order, at most at release_speed (continuous).
      const double step = std::clamp(-x_[i] * dt_ / p.release_time_s, -p.release_speed_m_s * dt_,
                                     p.release_speed_m_s * dt_);
      x_[i] += step;
      v_[i] = 0.0;
      rate_[i] = step / dt_;
    }
  }
  if (finite) {  // the previous tick's command, target and tool: kept finite
    p_d_prev_ = in.p_d_W;
    const Vec3 target = in.p_d_W + x_;
    target_step_ = primed_ ? Vec3(target - target_prev_) : Vec3::Zero();
    target_prev_ = target;
    tool_prev_ = in.tool_W;
  }
  primed_ = finite;
  out_.yield_W = yield_;
  tracked_axes_ = axes;
  out_.offset_W = x_;
  out_.velocity_W = rate_;
  out_.torque_axes_ignored = in.enabled && (in.axes & 0x38u) != 0;
  out_.status = !finite     ? ForceControlStatus::kInvalidInput
                : !tracking ? ForceControlStatus::kOff
                : saturated ? ForceControlStatus::kSaturated
                            : ForceControlStatus::kActive;
  return out_;
}

}  // namespace fictel::replica
