// Shared fixtures of the FIC tests: representative profiles, random profiles and the unit-mass
// simulation that measures the energy a spring absorbs.
#pragma once

#include <cmath>
#include <random>

#include <fictel/math/types.h>
#include <fictel/fic/fic_profile.h>
#include <fictel/fic/fic_spring.h>

namespace fictel::fic::test {

/// Three draws in a fixed order (the order of evaluation of constructor arguments is unspecified).
template <typename Dist>
Vec3 draw3(Dist& dist, std::mt19937& rng) {
  const double a = dist(rng);
  const double b = dist(rng);
  const double c = dist(rng);
  return {a, b, c};
}

/// Replica-like translation profile: K0 100 N/m, Fmax 17.5 N (published gains); the published
/// code gives a 0.05 m box, we take x̃0 = 0.05 m and x̃b = 0.06 m: a steep exponential (b = 0.5 mm).
inline FicProfile replicaLinear() {
  return {100.0, 0.05, 0.06, 17.5};
}
/// KUKA-like profile of the superimposition paper: K0 800 N/m, x̃0 0.02 m, x̃b 0.06 m, 100 N.
inline FicProfile kukaLinear() {
  return {800.0, 0.02, 0.06, 100.0};
}
/// Replica-like rotation profile: K0 5 Nm/rad, 45° saturation, τmax 20 Nm.
inline FicProfile replicaAngular() {
  return {5.0, 0.6, 0.785, 20.0};
}
/// A slow saturating profile: 2U(x)/x exceeds F(x) below Fmax (the energy form's weak spot).
inline FicProfile slowSaturating() {
  return {100.0, 0.01, 1.0, 3.0};
}

/// A random valid profile: K0 log-uniform in [10, 5000], x̃0 in [5 mm, 0.1 m],
/// x̃b − x̃0 in [0.1, 3]·x̃0 (so b ≥ x̃0/200), Fmax in (1.05, 10]·K0·x̃0.
inline FicProfile randomProfile(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  FicProfile p;
  p.k0 = 10.0 * std::pow(500.0, u(rng));
  p.linear_limit = 0.005 + 0.095 * u(rng);
  p.saturation = p.linear_limit * (1.1 + 2.9 * u(rng));
  p.max_force = p.k0 * p.linear_limit * (1.05 + 8.95 * u(rng));
  return p;
}

/// A unit mass at x driven only by the spring toward x_d, semi-implicit Euler with step T.
/// absorbed accumulates E = Σ h_k·(x̃_{k+1} − x̃_k): the exact work of the held force h_k on the
/// spring's port over each step (the discrete ∫ h·dx̃/dt dt).
struct UnitMass3 {
  Vec3 x = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  double absorbed = 0.0;

  /// One step toward the target x_d(t_k) (velocity xd_dot), the target then moves to xd_next.
  Vec3 step(FicSpring3& spring, const Vec3& xd, const Vec3& xd_dot, const Vec3& xd_next,
            double dt) {
    const Vec3 e = xd - x;
    const Vec3 h = spring.update(e, xd_dot - v);
    v += h * dt;
    x += v * dt;
    absorbed += h.dot((xd_next - x) - e);
    return h;
  }
  double kinetic() const { return 0.5 * v.squaredNorm(); }
};

}  // namespace fictel::fic::test
