#include <Eigen/Cholesky>

#include <fictel/math/param_check.h>
#include <fictel/replica/tool_wrench_estimator.h>

namespace fictel::replica {

std::string ToolWrenchParams::validate(std::string_view prefix) const {
  if (auto e = params::checkDeclared(*this, prefix); !e.empty()) return e;
  if (site.empty()) return params::join(prefix, "site must name a site");
  return {};
}

Status ToolWrenchEstimator::configure(const ToolWrenchParams& params, const robot::ArmModel& model,
                                      double dt, std::string_view prefix) {
  if (auto e = params.validate(prefix); !e.empty()) return Status::fromMessage(e);
  const int site = model.siteId(params.site);
  if (site < 0) {
    return Status::invalid(params::join(prefix, "site") + ": the model has no site '" +
                           params.site + "'");
  }
  MomentumObserver observer;
  if (Status s = observer.configure(params.observer, dt, prefix); !s.ok()) return s;
  params_ = params;
  observer_ = observer;
  site_ = site;
  wrench_.setZero();
  return {};
}

Status ToolWrenchEstimator::reset(const robot::ArmData& data, const robot::ArmState& state) {
  if (Status s = observer_.reset(data, state); !s.ok()) return s;
  mapToSite(data);
  return {};
}

const Vec6& ToolWrenchEstimator::update(const robot::ArmData& data,
                                        const robot::ArmState& state) noexcept {
  if (!observer_.active()) return wrench_;
  observer_.update(data, state);
  mapToSite(data);
  return wrench_;
}

void ToolWrenchEstimator::startTare() noexcept {
  observer_.startTare();
  if (observer_.active()) wrench_.setZero();
}

void ToolWrenchEstimator::mapToSite(const robot::ArmData& data) noexcept {
  data.siteJacobian(site_, jac_);
  const double l2 = params_.jacobian_damping * params_.jacobian_damping;
  const Mat6 a = jac_ * jac_.transpose() + l2 * Mat6::Identity();
  // J Jᵀ + λ²I is symmetric positive definite (J has full row rank away from singularities,
  // λ > 0 covers them): a fixed-size LDLT, no allocation.
  wrench_ = a.ldlt().solve(jac_ * observer_.externalTorque());
}

}  // namespace fictel::replica
