#include <algorithm>
#include <cmath>

#include <fictel/master/local_model_feedback.h>
#include <fictel/math/param_check.h>

namespace fictel::master {

std::string LocalModelParams::validate(std::string_view prefix) const {
  if (auto e = params::checkDeclared(*this, prefix); !e.empty()) return e;
  if (!(contact_full_n > contact_onset_n)) {
    return params::fieldMessage(prefix, "contact_full_n", contact_full_n,
                                "must exceed contact_onset_n");
  }
  return {};
}

Status LocalModelFeedback::configure(const LocalModelParams& params, double dt,
                                     std::string_view prefix) {
  if (auto e = params.validate(prefix); !e.empty()) return Status::fromMessage(e);
  if (auto e = params::checkNonNegative(prefix, "dt", dt, true); !e.empty())
    return Status::fromMessage(e);
  params_ = params;
  alpha_ = params.update_filter_s > 0.0 ? dt / (params.update_filter_s + dt) : 1.0;
  alpha_normal_ = params.normal_filter_s > 0.0 ? dt / (params.normal_filter_s + dt) : 1.0;
  reset();
  return {};
}

double LocalModelFeedback::surfaceDepth(double force, double command_depth) const {
  // f/k̂ ahead of the command while the force is what the replica's spring gives for a tool
  // stopped at x (up to the sensor's margin m: bias and noise); a force above that by more is the
  // replica past its linear range against a stiff face, which is then at x itself (see the
  // header). Between the two (a margin wide) the depth goes over continuously: a margin used as
  // extra depth would put the face of a stiff surface m/k̂ beyond x after every saturated impact.
  const double k = params_.stiffness, m = params_.bound_margin_n;
  const double at_x = std::max(0.0, command_depth);
  const double excess = force - k * at_x;  // beyond the spring stopped at x
  if (excess <= m) return force / k;
  return at_x + std::max(0.0, 2.0 * m - excess) / k;
}

void LocalModelFeedback::reset() {
  has_plane_ = false;
  normal_.setZero();
  point_.setZero();
  offset_.setZero();
  contact_point_.setZero();
  state_ = {};
}

const LocalModelState& LocalModelFeedback::update(const Vec3& h_0, const Vec3& x_meas,
                                                  bool anchor_valid, const Vec3& x_0,
                                                  const Vec3& x_d) {
  state_ = {};
  if (!h_0.allFinite() || !x_meas.allFinite() || !x_0.allFinite() || !x_d.allFinite()) {
    reset();
    return state_;
  }
  // The plane is kept as a point near the contact and a normal, so that a turning normal turns
  // the plane about the contact, not about the world origin.
  const double f = h_0.norm();
  if (anchor_valid) {
    if (!has_plane_ && f >= params_.contact_full_n) {  // first firm contact: the plane is born
      has_plane_ = true;
      normal_ = h_0 / f;
      point_ = x_0 + normal_ * surfaceDepth(f, normal_.dot(x_meas - x_0));
      offset_ = h_0 + params_.stiffness * x_0;
      contact_point_ = x_0;
    } else if (has_plane_) {
      if (f >= params_.contact_onset_n) {
        // In contact: the normal follows the force (slowly: friction tilts the force), the depth
        // follows what the force says along it, the tangential anchor what it says across.
        normal_ = (normal_ + alpha_normal_ * (h_0 / f - normal_)).normalized();
        offset_ += alpha_ * (h_0 + params_.stiffness * x_0 - offset_);
        const Vec3 measured = x_0 + normal_ * surfaceDepth(std::max(0.0, normal_.dot(h_0)),
                                                           normal_.dot(x_meas - x_0));
        point_ += alpha_ * (measured - point_);
        contact_point_ = x_0;
      } else {
        // No force at x_0: the surface is at or beyond it, so the plane may only recede to it.
        // Lifted clearly off, or moved away along it: the plane is forgotten.
        const double depth_0 = normal_.dot(point_ - x_0);
        if (depth_0 > 0.0) point_ -= alpha_ * depth_0 * normal_;
        const Vec3 away = x_0 - contact_point_;
        const double along = normal_.dot(away);
        if (-depth_0 > params_.forget_distance_m ||
            (away - along * normal_).norm() > params_.forget_distance_m) {
          has_plane_ = false;
        }
      }
    }
  }
  // The plane is local: a command that has moved on across it (a round trip ahead of x_0) is
  // beyond what the model knows.
  if (has_plane_) {
    const Vec3 across = x_d - contact_point_;
    if ((across - normal_.dot(across) * normal_).norm() > params_.model_radius_m)
      has_plane_ = false;
  }
  if (!has_plane_) {
    state_.force_W = h_0;
    return state_;
  }
  const double depth = normal_.dot(point_ - x_d);
  const double f_n = params_.stiffness * std::max(0.0, depth);
  // Across the normal: the anchored spring h_0 + k̂·(x_0 − x_d), inside the friction cone.
  Vec3 f_t = offset_ - params_.stiffness * x_d;
  f_t -= normal_.dot(f_t) * normal_;
  const double t_max = params_.friction_limit * f_n, t = f_t.norm();
  if (t > t_max) f_t *= t_max / t;
  state_.force_W = f_n * normal_ + f_t;
  state_.has_plane = true;
  state_.normal_W = normal_;
  state_.plane_point_W = point_;
  state_.penetration_m = depth;
  return state_;
}

}  // namespace fictel::master
