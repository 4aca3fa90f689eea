// FicSpring3: the Fractal Impedance Control law on a 3-vector error (translation error [m] → force
// [N], or rotation vector [rad] → torque [Nm]), acting along the error direction x̂ = x̃/|x̃|.
//
// Divergence (|x̃| not decreasing, or at rest):   h = F(|x̃|)·x̂,  x̃_M ← |x̃|.
// Convergence (|x̃| shrinking):                   h = clamp(K_c·(|x̃| − x̃_M/2), ±Fmax)·x̂, with
//   energy form (default): K_c = S/(x̃_M/2)²             → returns S/2 down to x̃_M/2, absorbs it
//                                                         back by the target;
//   paper form:            K_c = 2·F(x̃_M)/x̃_M  (i.e. h = F(x̃_M)/x̃_M·(2|x̃| − x̃_M)), capped at
//                          2·S/(x̃_M/2)² so it never returns more than S. Uncapped it returns
//                          F(x̃_M)·x̃_M/4 by the midpoint, which exceeds U(x̃_M) just past a
//                          steep exponential (replica gains, x̃_M = 52 mm: 1.46·U).
// S is the energy the spring holds when convergence starts; for a divergence that began at rest at
// the target S = U(x̃_M) = ∫0^x̃_M F, and the laws above are exactly the published ones.
//
// Passivity (energy absorbed E(t) = ∫ h·(dx̃/dt) dt never below −(initial storage)). Both laws are
// radial and depend on |x̃| only, so each is a conservative potential while its phase lasts
// (tangential motion at constant |x̃| exchanges no energy). The storage is
//   divergence:  V = U(|x̃|) − d                          (d ≥ 0: a deficit, see below)
//   convergence: V = S − [P(x̃_M) − P(|x̃|)]              (P: potential of the clamped line)
// and dV = h·dx̃ inside each phase. Hence passivity only needs V ≥ 0 and V never rising at a
// switch — whatever decides *when* to switch (the rate deadband below is a behavioural choice):
// - divergence → convergence at |x̃| = r: S := V, continuous. Both K_c are chosen so that the line
//   returns at most S down to its zero (energy form: S/2; paper form: ≤ S by the cap), so V ≥ 0.
// - convergence → divergence at r: the remaining budget is B = V. The naïve rule re-seeds
//   x̃_M ← r and restarts from V = U(r). That can exceed B, because the convergence line may have
//   returned more than U(x̃_M) − U(r): the paper form whenever F(x̃_M)·x̃_M > 4·U(x̃_M) (a steep
//   exponential right before x̃_M — the published replica gains qualify), the energy form when
//   K_c·(ρ − x̃_M/2) > F(ρ) near x̃_M (slow saturating profiles). Cycling the error in such a band
//   pumps energy out at every cycle. We re-seed x̃_M ← r with the deficit d = max(0, U(r) − B):
//   the divergence force stays the profile F, but the next convergence starts from S = U − d ≤ B.
//   When B ≥ U(r) (the usual case) d = 0 and the excess B − U(r) is dissipated: the published law.
// - a divergence with d > 0 whose storage would run out while |x̃| shrinks slowly (inside the
//   deadband) enters convergence with whatever is left; with nothing left the force is zero until
//   the error grows again (a passive spring with no energy cannot pull). The capped paper form
//   reaches this after a reversal right at x̃_M/2; the energy form keeps ≥ S/2 at any reversal.
// - the Fmax clamp of the energy form is symmetric about x̃_M/2, so it lowers the energy returned
//   before the midpoint and re-absorbed after it alike; P includes it exactly.
// - configure() on a running spring (profile changed online) takes effect at the next update, which
//   re-seeds a divergence keeping the storage the old law had at that sample (or less): changing
//   the profile never creates energy.
//
// Sampling: a force computed at t_k is held for T. Evaluating the law at the sample (plain
// zero-order hold) gives a Riemann sum that is not the potential's increment: the energy error
// drifts like −½·F·|x̃|·ω²·T per second on a tangential circle, and a step across the steep
// exponential books up to ½·ΔF·|Δx̃| more storage than the work absorbed. We predict the error at
// the end of the hold, x̃₁ = x̃ + T·dx̃/dt, and hold the discrete gradient of the active
// potential Φ (U in divergence, the clamped line in convergence) over [x̃, x̃₁]:
//   h = (Φ(|x̃₁|) − Φ(|x̃|))/(|x̃₁| − |x̃|) · (x̃ + x̃₁)/(|x̃| + |x̃₁|),
// so h·(x̃₁ − x̃) = Φ(|x̃₁|) − Φ(|x̃|) exactly; what remains is the error of the prediction
// (O(T²) for smooth motion). |h| ≤ Fmax still: the quotient is a mean of the law's force and the
// direction factor has norm ≤ 1. Phase and storage are kept at the samples.
// sample_period = 0 restores the plain hold.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fictel/fic/fic_profile.h>
#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::fic {

enum class ConvergenceForm {
  kEnergy,  ///< K_c = S/(x̃_M/2)², clamped to ±Fmax (public code of the superimposition paper)
  kPaper,  ///< h = F(x̃_M)/x̃_M·(2|x̃| − x̃_M): continuous at the switch ("virtual antagonist")
};

struct FicSpringOptions {
  ConvergenceForm form = ConvergenceForm::kEnergy;
  /// Control period T [s]: the law is held as its discrete gradient over [x̃, x̃ + T·dx̃/dt].
  /// 0 = plain zero-order hold (the law at the sample).
  double sample_period = 1e-3;
  /// ε [m/s] or [rad/s]: convergence starts when d|x̃|/dt < −ε and ends when d|x̃|/dt ≥ −ε/2.
  /// It keeps a robot at rest (velocity noise ~1e-3) in divergence, i.e. holding with the stiff
  /// profile, and the hysteresis stops the phase from chattering. It does not affect passivity.
  /// Cost: an oscillation whose radial speed stays below ε meets only the (conservative)
  /// divergence law — amplitude ≤ ε/ω — and is left to the NLPD's damping.
  double rate_deadband = 1e-3;

  /// Empty when usable; otherwise a message naming "<prefix>.<field>".
  std::string validate(std::string_view prefix) const;
};

class FicSpring3 {
 public:
  /// Validates and installs the profile (docs/contract.md): on failure the spring is unchanged
  /// and the message names "<prefix>.<field>". The first call resets the state; later calls take
  /// effect at the next update and re-seed it passively (see above).
  Status configure(const FicProfile& profile, const FicSpringOptions& options = {},
                   std::string_view prefix = "fic");
  /// Divergence, x̃_M = 0, no deficit. The first update then holds U(|x̃|) (initial storage).
  void reset();
  /// One 1 kHz step: error x̃ = x_d − x and its rate dx̃/dt; returns h [N] (or [Nm]), |h| ≤ Fmax.
  /// A non-finite input (or no configuration) returns zero, counts a fault and keeps the state.
  Vec3 update(const Vec3& error, const Vec3& error_rate);

  /// x̃_M [m]: the error norm reached by the current divergence (the convergence anchor).
  double maxError() const { return x_max_; }
  bool converging() const { return converging_; }
  /// V [J]: the energy the spring holds now and may still return (see the storage above).
  double storedEnergy() const;
  /// K_c [N/m] while converging; the profile's secant stiffness F(|x̃|)/|x̃| while diverging.
  double effectiveStiffness() const;
  /// An upper bound of every entry of ∂h/∂x̃ at the last sample [N/m]: how stiffly the force
  /// answers a move of the target (an outer loop that moves it, such as the FC, sizes its gain on
  /// this). Diverging: max(F'(|x̃|), F(|x̃|)/|x̃|); converging: K_c.
  double stiffnessBound() const;
  /// d [J]: the divergence deficit (0 in the published case).
  double deficit() const { return converging_ ? 0.0 : deficit_; }
  std::uint64_t faultCount() const { return faults_; }
  bool configured() const { return configured_; }
  /// The configured profile and options (the latest, even before the next update applies them).
  const FicProfile& profile() const { return change_pending_ ? next_profile_ : profile_; }
  const FicSpringOptions& options() const { return change_pending_ ? next_options_ : options_; }

 private:
  void handOver(double r);
  void enterConvergence(double r);
  void resumeDivergence(double r);
  /// (Φ(r1) − Φ(r0))/(r1 − r0) of the active law; its force at the midpoint when r1 ≈ r0.
  double meanForce(double r0, double r1) const;
  double lineForce(double r) const;
  /// ∫0^u clamp(K_c·ρ, ±Fmax) dρ, the clamped line's potential measured from its zero.
  double lineEnergy(double u) const;

  FicProfile profile_{};
  FicSpringOptions options_{};
  FicProfile next_profile_{};  // set by configure() on a running spring, applied by update()
  FicSpringOptions next_options_{};
  bool change_pending_ = false;
  bool configured_ = false;
  bool converging_ = false;
  double r_ = 0.0;            // |x̃| at the last accepted sample [m]
  double x_max_ = 0.0;        // x̃_M [m]
  double deficit_ = 0.0;      // d [J], divergence only
  double conv_energy_ = 0.0;  // S [J], convergence only
  double k_conv_ = 0.0;       // K_c [N/m], convergence only
  std::uint64_t faults_ = 0;
};

}  // namespace fictel::fic
