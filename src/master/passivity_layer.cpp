#include <algorithm>
#include <cmath>

#include <fictel/master/passivity_layer.h>
#include <fictel/math/param_check.h>

namespace fictel::master {

std::string PassivityLayerParams::validate(std::string_view prefix) const {
  if (auto e = params::checkDeclared(*this, prefix); !e.empty()) return e;
  if (!(tank_max_j > tank_floor_j)) {
    return params::fieldMessage(prefix, "tank_max_j", tank_max_j, "must exceed tank_floor_j");
  }
  if (tank_initial_j < tank_floor_j || tank_initial_j > tank_max_j) {
    return params::fieldMessage(prefix, "tank_initial_j", tank_initial_j,
                                "must be within [tank_floor_j, tank_max_j]");
  }
  return {};
}

Status PassivityLayer::configure(PassivityLayerKind kind, const PassivityLayerParams& params,
                                 double dt, std::string_view prefix) {
  if (auto e = params.validate(prefix); !e.empty()) return Status::fromMessage(e);
  if (auto e = params::checkNonNegative(prefix, "dt", dt, true); !e.empty())
    return Status::fromMessage(e);
  if (kind != PassivityLayerKind::kTdpa && kind != PassivityLayerKind::kTank) {
    return Status::fromMessage(params::join(prefix, "kind is not a known passivity layer"));
  }
  kind_ = kind;
  params_ = params;
  dt_ = dt;
  reset();
  return {};
}

void PassivityLayer::reset() {
  energy_ = kind_ == PassivityLayerKind::kTank ? params_.tank_initial_j : 0.0;
  lowest_ = energy_;
  clipped_ = 0;
}

Vec3 PassivityLayer::update(const Vec3& f, const Vec3& v) {
  if (!f.allFinite() || !v.allFinite()) return Vec3::Zero();
  const double floor = kind_ == PassivityLayerKind::kTank ? params_.tank_floor_j : 0.0;
  // Energy the feedback element absorbs over this tick if f is rendered as is.
  double next = energy_ - f.dot(v) * dt_;
  Vec3 out = f;
  const double v2 = v.squaredNorm();
  if (next < floor && v2 > 0.0) {
    // A damper along v that dissipates exactly the shortfall: −α v, α|v|²Δt = floor − next.
    double alpha = (floor - next) / (v2 * dt_);
    if (alpha > params_.max_damping) {
      alpha = params_.max_damping;
      ++clipped_;
    }
    out = f - alpha * v;
    next += alpha * v2 * dt_;
  }
  if (kind_ == PassivityLayerKind::kTank) next = std::min(next, params_.tank_max_j);
  energy_ = next;
  lowest_ = std::min(lowest_, energy_);
  return out;
}

}  // namespace fictel::master
