#include <cmath>
#include <limits>

#include <fictel/link/message_conversions.h>
#include <fictel/master/teleop_mapping.h>
#include <fictel/math/param_check.h>
#include <fictel/math/tolerances.h>

namespace fictel::master {
namespace {

// v̂·max(0, |v| − δ): zero inside the deadband, continuous at its edge.
Vec3 deadband(const Vec3& v, double width) {
  const double n = v.norm();
  if (n <= width) return Vec3::Zero();
  return v * ((n - width) / n);
}

}  // namespace

Quat alignedHandleOffset(const Quat& q_W_D, const Quat& q_W_ee, const Quat& q_D_handle) {
  return ((q_W_D * q_D_handle).conjugate() * q_W_ee).normalized();
}

std::string TeleopMappingParams::validate(std::string_view prefix) const {
  if (auto e = params::checkUnitQuaternion(prefix, "q_W_D", q_W_D); !e.empty()) return e;
  if (auto e = params::checkUnitQuaternion(prefix, "q_handle_ee", q_handle_ee); !e.empty()) {
    return e;
  }
  if (auto e = params::checkDeclared(*this, prefix); !e.empty()) return e;
  if (auto e = params::checkNonNegative(prefix, "dt", dt, true); !e.empty()) return e;
  return {};
}

Status TeleopMapping::configure(const TeleopMappingParams& params, std::string_view prefix) {
  if (std::string err = params.validate(prefix); !err.empty()) return Status::fromMessage(err);
  params_ = params;
  params_.q_W_D.normalize();
  params_.q_handle_ee.normalize();
  R_WD_ = params_.q_W_D.toRotationMatrix();
  return {};
}

Status TeleopMapping::reset(const std::array<math::Pose, link::kMaxArms>& x_d_W,
                            link::ArmMask driven_arms) {
  // The references are seeded from the replica's poses: a bad one is refused, not replaced.
  for (std::size_t i = 0; i < x_d_W.size(); ++i) {
    if (!math::isFinite(x_d_W[i]) || !(x_d_W[i].q.norm() > math::kDegenerateQuaternionNorm)) {
      return Status::invalid(
          "master.mapping: reset() with a non-finite or zero-quaternion pose "
          "for arm " +
          std::to_string(i));
    }
  }
  for (std::size_t i = 0; i < x_d_W.size(); ++i) {
    x_d_[i] = math::Pose{x_d_W[i].p, x_d_W[i].q.normalized()};
  }
  x_d_anchor_ = x_d_;
  driven_ = driven_arms & link::kAllArms;
  moving_ = driven_;
  following_ = false;
  twist_d_.setZero();
  return {};
}

void TeleopMapping::reindex(const math::Pose& handle_D) {
  handle_anchor_ = handle_D;
  x_d_anchor_ = x_d_;
}

void TeleopMapping::engage(const math::Pose& handle_D) {
  reindex(handle_D);
  following_ = true;
  twist_d_.setZero();
}

void TeleopMapping::setMode(link::TeleopMode mode, const math::Pose& handle_D) {
  if (mode == mode_) return;
  mode_ = mode;
  reindex(handle_D);
}

bool TeleopMapping::setMovingArms(link::ArmMask arms, const math::Pose& handle_D) {
  if (arms == 0 || (arms & ~driven_) != 0) return false;
  if (arms == moving_) return true;
  moving_ = arms;
  reindex(handle_D);
  return true;
}

Vec6 TeleopMapping::velocityRate(const math::Pose& handle_D) const {
  Vec6 rate = Vec6::Zero();
  rate.head<3>() = math::clampNorm(
      params_.velocity_gain_linear * (R_WD_ * deadband(handle_D.p, params_.deadband_linear_m)),
      params_.max_speed_linear);
  if (params_.rotation_enabled) {
    const Vec3 phi = math::quatLog(handle_D.q);
    rate.tail<3>() = math::clampNorm(
        params_.velocity_gain_angular * (R_WD_ * deadband(phi, params_.deadband_angular_rad)),
        params_.max_speed_angular);
  }
  return rate;
}

bool TeleopMapping::update(const math::Pose& handle_D, const Vec6& twist_D) {
  if (!math::isFinite(handle_D) || !twist_D.allFinite()) {
    twist_d_.setZero();
    return false;
  }
  if (!following_) {
    twist_d_.setZero();
    return true;
  }
  if (mode_ == link::TeleopMode::kPosition) {
    const Vec3 dp_W = params_.translation_scale * (R_WD_ * (handle_D.p - handle_anchor_.p));
    Quat dq_W = Quat::Identity();
    if (params_.rotation_enabled) {
      dq_W = Quat(R_WD_ * (handle_D.q * handle_anchor_.q.conjugate()).toRotationMatrix() *
                  R_WD_.transpose());
    }
    for (int i = 0; i < link::kMaxArms; ++i) {
      if (!link::armSelected(moving_, i)) continue;
      const auto k = static_cast<std::size_t>(i);
      x_d_[k].p = x_d_anchor_[k].p + dp_W;
      x_d_[k].q = (dq_W * x_d_anchor_[k].q).normalized();
    }
    twist_d_.head<3>() = params_.translation_scale * (R_WD_ * twist_D.head<3>());
    twist_d_.tail<3>() =
        params_.rotation_enabled ? Vec3(R_WD_ * twist_D.tail<3>()) : Vec3(Vec3::Zero());
    return true;
  }
  twist_d_ = velocityRate(handle_D);
  const Quat step = math::quatExp(params_.dt * twist_d_.tail<3>());
  for (int i = 0; i < link::kMaxArms; ++i) {
    if (!link::armSelected(moving_, i)) continue;
    const auto k = static_cast<std::size_t>(i);
    x_d_[k].p += params_.dt * twist_d_.head<3>();
    x_d_[k].q = (step * x_d_[k].q).normalized();
  }
  return true;
}

double TeleopMapping::alignmentError(const math::Pose& handle_D, int arm) const {
  if (!math::isFinite(handle_D) || arm < 0 || arm >= link::kMaxArms) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const Quat q_W_ee_from_handle = params_.q_W_D * handle_D.q * params_.q_handle_ee;
  return math::quatLog(desired(arm).q * q_W_ee_from_handle.conjugate()).norm();
}

}  // namespace fictel::master
