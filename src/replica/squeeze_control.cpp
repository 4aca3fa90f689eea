#include <algorithm>
#include <cmath>

#include <fictel/replica/squeeze_control.h>

namespace fictel::replica {

Status SqueezeControl::configure(const SqueezeControlParams& params, double dt,
                                 std::string_view prefix) {
  if (auto e = params::checkDeclared(params, prefix); !e.empty()) return Status::invalid(e);
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    return Status::invalid(std::string(prefix) + ": the period must be > 0");
  }
  params_ = params;
  dt_ = dt;
  configured_ = true;
  reset();
  return {};
}

void SqueezeControl::reset() {
  out_ = SqueezeControlOutput{};
}

const SqueezeControlOutput& SqueezeControl::update(bool enabled, double desired_n,
                                                   double measured_n) noexcept {
  const SqueezeControlParams& p = params_;
  const bool active =
      configured_ && enabled && std::isfinite(desired_n) && std::isfinite(measured_n);
  double rate = 0.0;
  out_.error = 0.0;
  if (active) {
    out_.error = std::clamp(desired_n, 0.0, p.max_force_n) - measured_n;
    rate = out_.error / p.damping_ns_m;
  } else {
    rate = -out_.closing / p.release_time_s;  // back to the grasp as it was taken
  }
  const double bounded = std::clamp(rate, -p.max_rate_m_s, p.max_rate_m_s);
  double closing = out_.closing + dt_ * bounded;
  // Released: exactly zero once crossed or within a micrometre.
  if (!active && (out_.closing * closing <= 0.0 || std::abs(closing) < 1e-6)) closing = 0.0;
  const double clamped = std::clamp(closing, -p.max_closing_m, p.max_closing_m);
  out_.saturated = active && (bounded != rate || clamped != closing);
  out_.rate = (clamped - out_.closing) / dt_;
  out_.closing = clamped;
  out_.active = active;
  return out_;
}

}  // namespace fictel::replica
