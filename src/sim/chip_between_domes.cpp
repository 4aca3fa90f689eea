#include <algorithm>
#include <cmath>

#include <fictel/sim/chip_between_domes.h>

namespace fictel::sim {

std::string ChipParams::validate(const std::string& prefix) const {
  if (auto e = params::checkDeclared(*this, prefix); !e.empty()) return e;
  if (!(normal.norm() > 1e-9)) return prefix + ".normal must not be zero";
  return {};
}

ChipBetweenDomes::ChipBetweenDomes(const ChipParams& chip, const TactileDomeParams& dome,
                                   const Vec3& start, const std::array<Vec3, 2>& domes,
                                   const Vec3& gravity)
    : chip_(chip),
      dome_(dome),
      n_(chip.normal.normalized()),
      start_(start),
      gravity_(gravity),
      p_(start) {
  for (int h = 0; h < 2; ++h) {
    const double s = (domes[h] - start).dot(n_);
    side_[h] = s < 0.0 ? -1.0 : 1.0;
    contact_[h].normal = side_[h] * n_;
  }
}

void ChipBetweenDomes::step(const std::array<DomeMotion, 2>& domes, double dt) noexcept {
  for (DomeContact& c : contact_) c.force_on_dome.setZero();
  if (broken_) {
    for (DomeContact& c : contact_) c = DomeContact{.normal = c.normal};
    squeeze_ = 0.0;
    return;
  }
  const int n_sub = static_cast<int>(chip_.substeps);
  const double h = dt / n_sub;
  const double reach = dome_.radius_m + chip_.half_thickness_m;
  for (int k = 0; k < n_sub; ++k) {
    const double tau = k * h;
    Vec3 force = chip_.mass_kg * gravity_ + push_;
    if (held_) {
      Vec3 f = chip_.holder_stiffness_n_m * (start_ - p_) - chip_.holder_damping_ns_m * v_;
      const double norm = f.norm();
      if (norm > chip_.holder_max_force_n) f *= chip_.holder_max_force_n / norm;
      force += f;
    }
    std::array<double, 2> normal_force{0.0, 0.0};
    for (int d = 0; d < 2; ++d) {
      DomeContact& c = contact_[d];
      const double side = side_[d];
      const Vec3 centre = domes[d].center + tau * domes[d].velocity;
      const Vec3 rel = centre - p_;
      const double s = rel.dot(n_);
      const Vec3 in_plane = rel - s * n_;
      c.depth = reach - side * s;
      const double rate = -side * (domes[d].velocity - v_).dot(n_);
      const double fn =
          in_plane.norm() <= chip_.radius_m ? domeNormalForce(dome_, c.depth, rate) : 0.0;
      c.touching = fn > 0.0;
      c.normal_force = fn;
      Vec3 f_chip = Vec3::Zero();
      if (c.touching) {
        c.point = p_ + in_plane + side * chip_.half_thickness_m * n_;
        const Vec3 v_dome = domes[d].velocity + domes[d].angular_velocity.cross(c.point - centre);
        Vec3 slip = v_ - v_dome;
        slip -= slip.dot(n_) * n_;
        c.shear += h * slip;
        c.shear -= c.shear.dot(n_) * n_;
        Vec3 f_t = -dome_.shear_stiffness_n_m * c.shear - dome_.shear_damping_ns_m * slip;
        const double cap = dome_.friction * fn;
        if (const double ft = f_t.norm(); ft > cap) {
          // Sliding: the skin holds exactly the friction force, along the slip it had.
          f_t *= ft > 0.0 ? cap / ft : 0.0;
          c.shear = -f_t / dome_.shear_stiffness_n_m;
        }
        f_chip = -side * fn * n_ + f_t;
      } else {
        c.shear.setZero();
      }
      normal_force[d] = fn;
      force += f_chip;
      c.force_on_dome -= f_chip / n_sub;
    }
    v_ += h * force / chip_.mass_kg;
    p_ += h * v_;
    squeeze_ = std::min(normal_force[0], normal_force[1]);
    max_squeeze_ = std::max(max_squeeze_, squeeze_);
    if (squeeze_ > chip_.break_force_n) {
      broken_ = true;
      v_.setZero();
      return;
    }
  }
}

double ChipBetweenDomes::energy() const {
  double e = 0.5 * chip_.mass_kg * v_.squaredNorm();
  const double k = dome_.stiffness();
  for (const DomeContact& c : contact_) {
    if (c.touching) e += 0.4 * k * std::pow(c.depth, 2.5);  // ∫ k·δ^{3/2} dδ
    e += 0.5 * dome_.shear_stiffness_n_m * c.shear.squaredNorm();
  }
  return e;
}

}  // namespace fictel::sim
