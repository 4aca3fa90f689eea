#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <fictel/math/param_check.h>
#include <fictel/sim/exercise_motion.h>

namespace fictel::sim {

std::string ExerciseParams::validate(const std::string& prefix) const {
  if (!amplitude.allFinite()) return prefix + ".amplitude must be finite";
  if (auto err =
          params::checkFields(prefix, {{"period_s", period_s, true}, {"start_s", start_s, false}});
      !err.empty()) {
    return err;
  }
  for (std::size_t i = 0; i < effort.size(); ++i) {
    const std::string row = prefix + ".effort[" + std::to_string(i) + "]";
    if (!std::isfinite(effort[i].first)) return row + "[0] (time) must be finite";
    if (i > 0 && !(effort[i].first > effort[i - 1].first)) {
      return row + "[0] (time) must be after the previous row's";
    }
    if (!(effort[i].second >= 0.0 && std::isfinite(effort[i].second))) {
      return row + "[1] (effort) must be finite and >= 0";
    }
  }
  return {};
}

Status ExerciseMotion::configure(ExerciseParams params, const std::string& prefix) {
  if (std::string err = params.validate(prefix); !err.empty())
    return Status::invalid(std::move(err));
  params_ = std::move(params);
  return {};
}

double ExerciseMotion::effort(double t, double* rate) const {
  *rate = 0.0;
  const auto& e = params_.effort;
  if (e.empty()) return 1.0;
  if (!(t > e.front().first)) return e.front().second;
  if (t >= e.back().first) return e.back().second;
  const auto next = std::upper_bound(e.begin(), e.end(), t,
                                     [](double v, const auto& row) { return v < row.first; });
  const auto& [t1, s1] = *next;
  const auto& [t0, s0] = *(next - 1);
  *rate = (s1 - s0) / (t1 - t0);
  return s0 + (t - t0) * *rate;
}

ExerciseSample ExerciseMotion::at(double t) const {
  ExerciseSample out;
  const double tau = t - params_.start_s;
  if (!(tau > 0.0)) return out;  // also NaN: still at the start point
  const double w = 2.0 * std::numbers::pi / params_.period_s;
  const double c = std::cos(w * tau), s = std::sin(w * tau);
  const Vec3& a = params_.amplitude;
  const Vec3 shape(a.x() * (1.0 - c), a.y() * s, a.z() * s);
  const Vec3 shape_rate(a.x() * w * s, a.y() * w * c, a.z() * w * c);
  double rate = 0.0;
  const double k = effort(t, &rate);
  out.position = k * shape;
  out.velocity = rate * shape + k * shape_rate;
  return out;
}

}  // namespace fictel::sim
