// Nlpd: the 6-D NonLinear PD of the FIC teleoperation architecture (Wen 2022; its full text was
// not available, see REFERENCE.md §1). For a pose error x̃ = [p̃; θ̃] ([m]; rotation vector [rad]):
//   h = [ f ]  =  [ FicSpring3_lin(p̃, dp̃/dt) − β_lin·D_lin·v ]
//       [ τ ]     [ FicSpring3_ang(θ̃, dθ̃/dt) − β_ang·D_ang·ω ]
// with the measured twist [v; ω]. β ∈ [0, 1] is 1 unless the damping would push |f| above Fmax
// (|τ| above τmax); then β is the largest value that keeps the bound. The spring part is never
// scaled — its energy bookkeeping assumes it is applied as computed — and any β ≥ 0 still only
// dissipates, so the NLPD stays passive: with a still target, kinetic energy + stored energy
// never increases. The same class serves the replica's interaction controller and the master's
// virtual feedback C_M.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fictel/fic/fic_profile.h>
#include <fictel/fic/fic_spring.h>
#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::fic {

struct NlpdParams {
  FicProfile linear;             ///< translation: [N/m], [m], [m], [N]
  FicProfile angular;            ///< rotation: [Nm/rad], [rad], [rad], [Nm]
  double damping_linear = 0.0;   ///< D_lin [Ns/m], on the measured linear velocity
  double damping_angular = 0.0;  ///< D_ang [Nms/rad], on the measured angular velocity
  ConvergenceForm form = ConvergenceForm::kEnergy;
  double sample_period = 1e-3;     ///< T [s], see FicSpringOptions
  double deadband_linear = 1e-3;   ///< ε [m/s], see FicSpringOptions
  double deadband_angular = 1e-3;  ///< ε [rad/s], see FicSpringOptions

  /// Empty when usable; otherwise a message naming the field by its YAML key (e.g.
  /// "nlpd.linear.stiffness", "nlpd.angular_damping").
  std::string validate(std::string_view prefix) const;
};

/// The NLPD's parameters (math/param_table.h); the sample period and the convergence form are
/// set by code, not by users.
template <class P, class V>
requires params::Describes<P, NlpdParams>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  using params::kPositive;
  {
    params::Section s(v, "linear");
    describeParams(p.linear, v, kLinearProfileUnits);
  }
  {
    params::Section s(v, "angular");
    describeParams(p.angular, v, kAngularProfileUnits);
  }
  v(p.damping_linear,
    {"linear_damping", "Ns/m", kNonNegative, "D_lin: damping on the measured linear velocity"});
  v(p.damping_angular,
    {"angular_damping", "Nms/rad", kNonNegative, "D_ang: on the measured angular velocity"});
  v(p.deadband_linear, {"rate_deadband_linear", "m/s", kPositive,
                        "the FIC converges while the error shrinks faster than this"});
  v(p.deadband_angular,
    {"rate_deadband_angular", "rad/s", kPositive, "the same for the rotation error"});
}

class Nlpd {
 public:
  /// Validates and installs the parameters (unchanged on error; the message names the field).
  /// Changing them on a running controller keeps the springs' stored energy (see
  /// FicSpring3::configure).
  Status configure(const NlpdParams& params, std::string_view prefix = "nlpd");
  void reset();
  /// pose_error x̃ = [p_d − p; log(R_d·Rᵀ)], its rate, and the measured twist [v; ω] (world).
  /// Returns the wrench [f; τ] with |f| ≤ Fmax and |τ| ≤ τmax. Non-finite input (or no
  /// configuration): zero wrench, one fault counted, state kept.
  Vec6 update(const Vec6& pose_error, const Vec6& error_rate, const Vec6& twist);

  /// Energy held by both springs [J].
  double storedEnergy() const { return linear_.storedEnergy() + angular_.storedEnergy(); }
  const FicSpring3& linear() const { return linear_; }
  const FicSpring3& angular() const { return angular_; }
  const NlpdParams& params() const { return params_; }
  std::uint64_t faultCount() const { return faults_; }

 private:
  NlpdParams params_{};
  FicSpring3 linear_;
  FicSpring3 angular_;
  bool configured_ = false;
  std::uint64_t faults_ = 0;
};

}  // namespace fictel::fic
