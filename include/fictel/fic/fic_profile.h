// The saturating force profile of Fractal Impedance Control (FIC): the divergence force F(x̃) as a
// function of the error along one direction, its stored energy and its secant stiffness.
//
// For e ≥ 0 (F is odd):
//   F(e) = K0·e                                        e < x̃0           (linear range)
//   F(e) = K0·x̃0 + ΔF·(1 − exp(−(e − x̃0)/b)) / c       x̃0 ≤ e < x̃b      (exponential approach)
//   F(e) = Fmax                                        e ≥ x̃b           (saturation)
// with ΔF = Fmax − K0·x̃0, b = (x̃b − x̃0)/20 and c = 1 − exp(−20).
//
// Continuity at x̃b: the published profile (Tiseo et al., arXiv 2011.00390) has no c, so it reaches
// only Fmax − ΔF·exp(−20) at x̃b and then jumps by ΔF·exp(−20) ≈ 2·10⁻⁹·ΔF. We renormalise the
// exponential part by c so it lands exactly on Fmax at x̃b: F is continuous and monotone everywhere,
// Fmax is attained (not only approached), and the shape differs from the published one by a
// relative 2·10⁻⁹ — far below any measurement. (Saturating at the value reached at x̃b would
// have made Fmax a bound never attained, which is confusing when Fmax comes from a datasheet.)
#pragma once

#include <string>
#include <string_view>

#include <fictel/math/param_table.h>

namespace fictel::fic {

struct FicProfile {
  double k0 = 0.0;            ///< K0, stiffness of the linear range [N/m] or [Nm/rad]
  double linear_limit = 0.0;  ///< x̃0, end of the linear range [m] or [rad]
  double saturation = 0.0;    ///< x̃b, error from which the force is Fmax [m] or [rad]
  double max_force = 0.0;     ///< Fmax, the force ceiling [N] or [Nm]

  /// Empty when the profile is usable; otherwise a message naming the first bad field by its
  /// YAML key ("<prefix>.stiffness"). Requires finite values, K0 > 0, x̃0 > 0, x̃b > x̃0 and
  /// Fmax > K0·x̃0.
  std::string validate(std::string_view prefix) const;

  /// F(e) [N] for a signed error e [m]: odd, continuous, monotone, |F| ≤ Fmax.
  double force(double e) const;
  /// U(|e|) = ∫0^|e| F [J], closed form.
  double storedEnergy(double e_abs) const;
  /// Secant stiffness F(e)/e [N/m]; K0 in the linear range (and at e = 0).
  double stiffness(double e) const;
  /// dF/de at |e| [N/m]: K0 in the linear range, the exponential's slope from x̃0 on (the larger
  /// one-sided value at the knee), 0 once saturated.
  double slope(double e) const;
  /// The steepest slope of F [N/m]: max(K0, 20·ΔF/((x̃b − x̃0)·c)). A Lipschitz constant of F.
  double maxSlope() const;
};

/// The units of a profile's four parameters: a translation's or a rotation's.
struct ProfileUnits {
  const char* stiffness;
  const char* length;
  const char* force;
};
inline constexpr ProfileUnits kLinearProfileUnits{"N/m", "m", "N"};
inline constexpr ProfileUnits kAngularProfileUnits{"Nm/rad", "rad", "Nm"};

/// The profile's parameters (math/param_table.h). The relations between them (x̃b > x̃0,
/// Fmax > K0·x̃0) are checked by validate().
template <class P, class V>
requires params::Describes<P, FicProfile>
void describeParams(P& p, V& v, const ProfileUnits& u = kLinearProfileUnits) {
  using params::kPositive;
  v(p.k0, {"stiffness", u.stiffness, kPositive, "K0: the spring's stiffness in the linear range"});
  v(p.linear_limit, {"linear_limit", u.length, kPositive, "x̃0: the end of the linear range"});
  v(p.saturation,
    {"saturation", u.length, kPositive, "x̃b: the error from which the force is Fmax (> x̃0)"});
  v(p.max_force, {"max_force", u.force, kPositive, "Fmax: the force ceiling (> K0·x̃0)"});
}

}  // namespace fictel::fic
