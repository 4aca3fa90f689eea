#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fictel/fic/nlpd.h>
#include <fictel/math/param_check.h>

namespace fictel::fic {
namespace {

FicSpringOptions springOptions(const NlpdParams& p, double deadband) {
  FicSpringOptions o;
  o.form = p.form;
  o.sample_period = p.sample_period;
  o.rate_deadband = deadband;
  return o;
}

std::string join(std::string_view prefix, const char* child) {
  std::string s(prefix);
  s += '.';
  s += child;
  return s;
}

// Adds the damping force to the spring force, scaled by the largest β ∈ [0, 1] keeping
// |spring + β·damping| ≤ limit. |spring| ≤ limit holds already, so β = 0 is always feasible.
Vec3 addBoundedDamping(const Vec3& spring, const Vec3& damping, double limit) {
  const Vec3 sum = spring + damping;
  if (sum.squaredNorm() <= limit * limit) return sum;
  const double dd = damping.squaredNorm();
  const double sd = spring.dot(damping);
  const double c = std::min(0.0, spring.squaredNorm() - limit * limit);
  // β² dd + 2β sd + c = 0, positive root (c ≤ 0), written to avoid cancellation when sd < 0.
  if (dd <= 0.0) return spring;
  const double disc = std::sqrt(sd * sd - dd * c);
  const double den = sd + disc;
  const double beta = sd >= 0.0 ? (den > 0.0 ? -c / den : 0.0) : (disc - sd) / dd;
  return spring + std::clamp(beta, 0.0, 1.0) * damping;
}

}  // namespace

std::string NlpdParams::validate(std::string_view prefix) const {
  // The profiles' relations first (their own validate), then every declared field.
  if (std::string err = linear.validate(join(prefix, "linear")); !err.empty()) return err;
  if (std::string err = angular.validate(join(prefix, "angular")); !err.empty()) return err;
  if (std::string err = params::checkDeclared(*this, prefix); !err.empty()) return err;
  if (!std::isfinite(sample_period) || !(sample_period > 0.0)) {
    return params::fieldMessage(prefix, "sample_period", sample_period, "must be positive");
  }
  if (form != ConvergenceForm::kEnergy && form != ConvergenceForm::kPaper) {
    return join(prefix, "form") + " is not a known convergence form";
  }
  return {};
}

Status Nlpd::configure(const NlpdParams& params, std::string_view prefix) {
  if (std::string err = params.validate(prefix); !err.empty()) return Status::invalid(err);
  // Both validated: neither configure can fail now, so the two springs change together.
  Status s = linear_.configure(params.linear, springOptions(params, params.deadband_linear),
                               join(prefix, "linear"));
  if (s.ok()) {
    s = angular_.configure(params.angular, springOptions(params, params.deadband_angular),
                           join(prefix, "angular"));
  }
  if (!s.ok()) return s;
  params_ = params;
  configured_ = true;
  return {};
}

void Nlpd::reset() {
  linear_.reset();
  angular_.reset();
}

Vec6 Nlpd::update(const Vec6& pose_error, const Vec6& error_rate, const Vec6& twist) {
  if (!configured_ || !pose_error.allFinite() || !error_rate.allFinite() || !twist.allFinite()) {
    ++faults_;
    return Vec6::Zero();
  }
  const Vec3 f_spring = linear_.update(pose_error.head<3>(), error_rate.head<3>());
  const Vec3 t_spring = angular_.update(pose_error.tail<3>(), error_rate.tail<3>());
  Vec6 wrench;
  wrench.head<3>() = addBoundedDamping(f_spring, -params_.damping_linear * twist.head<3>(),
                                       params_.linear.max_force);
  wrench.tail<3>() = addBoundedDamping(t_spring, -params_.damping_angular * twist.tail<3>(),
                                       params_.angular.max_force);
  return wrench;
}

}  // namespace fictel::fic
