#include <algorithm>
#include <cmath>
#include <numbers>

#include <fictel/scenarios/phase_metrics.h>

namespace fictel::scenarios {

std::vector<PhaseSpan> readPhases(const config::Config& c) {
  std::vector<PhaseSpan> out;
  if (!c.has("teleop.phases")) return out;
  const std::vector<std::string> names = c.texts("teleop.phases.names");
  const auto spans = c.rows("teleop.phases.spans", 2);
  if (names.size() != spans.size()) {
    throw config::ConfigError("config field 'teleop.phases.spans' must have one row per name (" +
                              std::to_string(names.size()) + ")");
  }
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const std::string row = "config field 'teleop.phases.spans[" + std::to_string(i) + "]";
    if (!(spans[i][0] >= 0.0 && spans[i][1] > spans[i][0])) {
      throw config::ConfigError(row + "' must be [start, end] with 0 <= start < end");
    }
    if (i > 0 && spans[i][0] < spans[i - 1][1]) {
      throw config::ConfigError(row + "[0]' (start) must not be before the previous phase's end");
    }
    out.push_back({names[i], spans[i][0], spans[i][1]});
  }
  return out;
}

PhaseMetrics::PhaseMetrics(std::vector<PhaseSpan> phases, double dt)
    : phases_(std::move(phases)), sums_(phases_.size()) {
  // Butterworth (Q = 1/√2) high-pass, prewarped bilinear transform.
  const double k = std::tan(std::numbers::pi * kChatterCutoff_hz * dt);
  const double q = std::numbers::sqrt2 / 2.0;
  const double norm = 1.0 / (1.0 + k / q + k * k);
  b0_ = norm;
  b1_ = -2.0 * norm;
  b2_ = norm;
  a1_ = 2.0 * (k * k - 1.0) * norm;
  a2_ = (1.0 - k / q + k * k) * norm;
}

void PhaseMetrics::add(double t, double force_n, double h_e_n) {
  if (!started_) x1_ = x2_ = force_n;  // start at rest on the first value: no step
  started_ = true;
  const double chatter = b0_ * force_n + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_;
  x1_ = force_n;
  y2_ = y1_;
  y1_ = chatter;
  for (std::size_t i = 0; i < phases_.size(); ++i) {
    if (t < phases_[i].start_s || t >= phases_[i].end_s) continue;
    Sums& s = sums_[i];
    s.peak = std::max(s.peak, force_n);
    s.peak_h_e = std::max(s.peak_h_e, h_e_n);
    s.sum2 += force_n * force_n;
    s.chatter2 += chatter * chatter;
    ++s.n;
  }
}

std::vector<PhaseReport> PhaseMetrics::reports() const {
  std::vector<PhaseReport> out;
  for (std::size_t i = 0; i < phases_.size(); ++i) {
    const Sums& s = sums_[i];
    const double n = static_cast<double>(std::max<long>(s.n, 1));
    out.push_back(
        {phases_[i], s.peak, std::sqrt(s.sum2 / n), s.peak_h_e, std::sqrt(s.chatter2 / n), s.n});
  }
  return out;
}

std::vector<std::string> PhaseMetrics::reasons() const {
  std::vector<std::string> r;
  for (const PhaseReport& p : reports()) {
    if (p.chatter_rms_n > std::max(kMaxChatter_n, kMaxChatterShare * p.rms_force_n)) {
      r.push_back("force oscillation during " + p.span.name);
    }
  }
  return r;
}

void PhaseMetrics::writeTo(nlohmann::json& s) const {
  nlohmann::json list = nlohmann::json::array();
  for (const PhaseReport& p : reports()) {
    list.push_back({{"name", p.span.name},
                    {"start_s", p.span.start_s},
                    {"end_s", p.span.end_s},
                    {"peak_force_n", p.peak_force_n},
                    {"rms_force_n", p.rms_force_n},
                    {"peak_h_e_n", p.peak_h_e_n},
                    {"chatter_rms_n", p.chatter_rms_n},
                    {"samples", p.samples}});
  }
  s["phases"] = list;
}

}  // namespace fictel::scenarios
