// Shared helpers of the master tests: random poses, a seeded rotation, default parameters.
#pragma once

#include <random>

#include <fictel/math/se3.h>

namespace fictel::master::test {

inline Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3(n(rng), n(rng), n(rng)).normalized();
}

inline Vec3 randomVector(std::mt19937_64& rng, double max_norm) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return max_norm * u(rng) * randomUnit(rng);
}

inline Quat randomRotation(std::mt19937_64& rng, double max_angle = 3.14159) {
  return math::quatExp(randomVector(rng, max_angle));
}

inline math::Pose randomPose(std::mt19937_64& rng, double max_p, double max_angle) {
  return {randomVector(rng, max_p), randomRotation(rng, max_angle)};
}

inline double angleBetween(const Quat& a, const Quat& b) {
  return math::quatLog(a * b.conjugate()).norm();
}

}  // namespace fictel::master::test
