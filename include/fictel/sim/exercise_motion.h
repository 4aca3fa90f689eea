// A planar occupational-therapy exercise (wiping a table): an ellipse traced from its start
// point, tangentially along the second axis first,
//   p(t) = s(t)·[a₁(1 − cos ωτ), a₂ sin ωτ, a₃ sin ωτ],  τ = t − start (p = 0 before start)
// with an effort scale s(t) ≥ 0, piecewise linear in time (how much of the motion the person
// performs: 1 full, 0.5 half the range, 0 still). The patient's intended motion and the
// therapist's scripted guidance are both one of these. at() never allocates.
#pragma once

#include <string>
#include <vector>

#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::sim {

struct ExerciseParams {
  Vec3 amplitude = Vec3::Zero();  ///< a [m] per axis (world or device frame, the user's choice)
  double period_s = 6.0;          ///< 2π/ω [s] > 0
  double start_s = 0.0;           ///< [s] ≥ 0
  /// Rows [t s, s ≥ 0] in time order; empty: s = 1 throughout.
  std::vector<std::pair<double, double>> effort;

  /// Empty when valid, else a message naming "<prefix>.<field>".
  std::string validate(const std::string& prefix) const;
};

struct ExerciseSample {
  Vec3 position = Vec3::Zero();  ///< p(t) [m] from the start point
  Vec3 velocity = Vec3::Zero();  ///< ṗ(t) [m/s]
};

class ExerciseMotion {
 public:
  ExerciseMotion() = default;
  Status configure(ExerciseParams params, const std::string& prefix);
  ExerciseSample at(double t) const;
  const ExerciseParams& params() const { return params_; }

 private:
  double effort(double t, double* rate) const;
  ExerciseParams params_{};
};

}  // namespace fictel::sim
