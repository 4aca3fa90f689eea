#include <algorithm>
#include <cmath>

#include <fictel/sim/incision_pad.h>

namespace fictel::sim {

std::string IncisionPadParams::validate(const std::string& prefix) const {
  if (auto e = params::checkDeclared(*this, prefix); !e.empty()) return e;
  const double cells =
      std::ceil(size_x_m / incision_width_m) * std::ceil(size_y_m / incision_width_m);
  if (cells > 1e7) {
    return prefix + ".incision_width_m is too fine for the pad: more than 10 million cells";
  }
  if (max_cuts > 255) return prefix + ".max_cuts must not exceed 255";
  return {};
}

IncisionPad::IncisionPad(const IncisionPadParams& params, const Vec3& gravity)
    : p_(params), g_(gravity) {
  nx_ = static_cast<int>(std::ceil(p_.size_x_m / p_.incision_width_m));
  ny_ = static_cast<int>(std::ceil(p_.size_y_m / p_.incision_width_m));
  grid_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
  cuts_.resize(p_.max_cuts);
  points_.reserve(p_.max_points);
}

bool IncisionPad::onPad(const Vec2& r, double margin) const {
  return std::abs(r.x()) <= 0.5 * p_.size_x_m + margin &&
         std::abs(r.y()) <= 0.5 * p_.size_y_m + margin;
}

int IncisionPad::cell(const Vec2& r) const {
  if (!onPad(r)) return -1;
  const int i =
      std::clamp(static_cast<int>((r.x() + 0.5 * p_.size_x_m) / p_.incision_width_m), 0, nx_ - 1);
  const int j =
      std::clamp(static_cast<int>((r.y() + 0.5 * p_.size_y_m) / p_.incision_width_m), 0, ny_ - 1);
  return j * nx_ + i;
}

int IncisionPad::cutAt(const Vec2& r) const {
  const int k = cell(r);
  return k < 0 ? 0 : grid_[static_cast<std::size_t>(k)];
}

void IncisionPad::mark(const Vec2& a, const Vec2& b, int id) {
  // Every cell the segment passes through, sampled at half a cell; an earlier cut keeps its cell.
  const double len = (b - a).norm();
  const int n = 1 + static_cast<int>(len / (0.5 * p_.incision_width_m));
  for (int s = 0; s <= n; ++s) {
    const int k = cell(a + (b - a) * (static_cast<double>(s) / n));
    if (k >= 0 && grid_[static_cast<std::size_t>(k)] == 0) {
      grid_[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(id);
    }
  }
}

void IncisionPad::record(const Vec2& r) {
  Incision& cut = cuts_[cuts_used_ - 1];
  if (cut.count > 0 && (r - points_.back()).norm() < 0.25 * p_.incision_width_m) return;
  if (points_.size() >= p_.max_points) {
    full_ = true;
    return;
  }
  const Vec2 from = cut.count > 0 ? points_.back() : r;
  points_.push_back(r);  // within the reserved capacity: no allocation
  ++cut.count;
  mark(from, r, static_cast<int>(cuts_used_));
}

Vec3 IncisionPad::bladeForce(const Vec3& r, const Vec3& v, const Vec2& c, double t) {
  Vec3 F = Vec3::Zero();
  const Vec2 rxy = r.head<2>();
  const double depth = -r.z();
  const bool on = onPad(rxy);
  const bool have_heading = c.squaredNorm() > 0.5;
  const int self = in_ ? static_cast<int>(cuts_used_) : 0;
  const int id = on && depth > 0.0 ? cutAt(rxy) : 0;  // in (or on) the pad, over a cut cell
  crossing_ = id != 0 && id != self;
  const double strength = crossing_ ? p_.crossed_strength : 1.0;
  engaged_ = 0.0;

  if (!in_) {
    if (!on || depth <= 0.0) return F;
    F.z() = std::max(0.0, p_.indent_stiffness_n_m * depth - p_.indent_damping_ns_m * v.z());
    const bool room = cuts_used_ < cuts_.size();
    if (have_heading && room && p_.indent_stiffness_n_m * depth >= strength * p_.puncture_force_n) {
      in_ = true;
      cuts_[cuts_used_] = Incision{points_.size(), 0, t, t, 0.0, true};
      ++cuts_used_;
      slit_end_ = rxy;
      record(rxy);
    } else if (!room) {
      full_ = true;
    }
    return F;
  }
  Incision& cut = cuts_[cuts_used_ - 1];
  if (depth <= 0.0 || !on) {  // withdrawn, or off the pad's edge
    in_ = false;
    cut.open = false;
    cut.end_s = t;
    return F;
  }
  const double L = std::min(depth, p_.thickness_m) / std::sin(p_.blade_angle_rad);
  engaged_ = L;
  if (have_heading) {
    const Vec3 c3(c.x(), c.y(), 0.0);
    const Vec2 n(-c.y(), c.x());
    const Vec3 n3(n.x(), n.y(), 0.0);
    // The edge advancing into uncut material (forward or down) cuts it.
    const Vec3 e = std::sin(p_.blade_angle_rad) * c3 - std::cos(p_.blade_angle_rad) * Vec3::UnitZ();
    const double advance = v.dot(e);
    if (advance > 0.0) {
      F -= p_.cut_force_n_m * L * strength * std::tanh(advance / p_.speed_scale_m_s) * e;
    }
    // The slit's end follows the tip forward and bends towards it over the steering length.
    const Vec2 dr = rxy - slit_end_;
    const double along = dr.dot(c);
    if (along > 0.0) {
      slit_end_ += along * c + std::min(1.0, along / p_.steer_length_m) * dr.dot(n) * n;
    }
    const double y = (rxy - slit_end_).dot(n);
    const double y_rate = v.head<2>().dot(n);
    F -= (p_.modulus_pa * L * strength * y + p_.lateral_damping_ns_m2 * L * y_rate) * n3;
  }
  if (depth > p_.thickness_m) F.z() += p_.floor_stiffness_n_m * (depth - p_.thickness_m);
  record(rxy);
  cut.end_s = t;
  cut.peak_force_n = std::max(cut.peak_force_n, F.norm());
  return F;
}

void IncisionPad::step(const ToolPoint& blade, const Vec3& heading, const ToolPoint& palm, double t,
                       double dt) {
  const Vec3 o = center();
  const Vec3 v_pad(slip_velocity_.x(), slip_velocity_.y(), 0.0);
  Vec2 c(heading.x(), heading.y());
  c = c.norm() > 1e-9 ? Vec2(c.normalized()) : Vec2::Zero();
  blade_force_ = bladeForce(blade.position - o, blade.velocity - v_pad, c, t);

  // The palm on the pad's top: the pad compressed under the part of the palm over it.
  palm_force_.setZero();
  double f_palm = 0.0;
  const Vec3 rp = palm.position - o;
  const double a = p_.palm_half_size_m;
  const double ox = std::clamp(0.5 * p_.size_x_m + a - std::abs(rp.x()), 0.0, 2.0 * a);
  const double oy = std::clamp(0.5 * p_.size_y_m + a - std::abs(rp.y()), 0.0, 2.0 * a);
  if (-rp.z() > 0.0 && ox > 0.0 && oy > 0.0) {
    const double k = p_.modulus_pa * ox * oy / p_.thickness_m;
    const double b = p_.palm_damping_ns_m * ox * oy / (4.0 * a * a);
    f_palm = std::max(0.0, k * -rp.z() - b * (palm.velocity.z() - v_pad.z()));
    palm_force_.z() = f_palm;
  }

  // The blade pulls the pad; the tray's friction holds it first, then the palm's.
  const Vec2 pull = -blade_force_.head<2>();
  const double P = pull.norm();
  const double down = std::max(0.0, blade_force_.z());  // the blade pushed up presses the pad down
  const double cap_tray = p_.tray_friction * (p_.mass_kg * g_.norm() + f_palm + down);
  const double cap_palm = p_.palm_friction * f_palm;
  sliding_ = false;
  slip_velocity_.setZero();
  if (P > cap_tray && P <= cap_tray + cap_palm) {
    palm_force_.head<2>() += (P - cap_tray) / P * pull;
  } else if (P > cap_tray + cap_palm) {
    // It slides with the blade, which then meets only the friction's resistance.
    const Vec2 dir = pull / P;
    const double speed = std::max(0.0, Vec2(blade.velocity.head<2>()).dot(dir));
    slip_velocity_ = speed * dir;
    slip_ += slip_velocity_ * dt;
    blade_force_.head<2>() *= (cap_tray + cap_palm) / P;
    palm_force_.head<2>() += cap_palm * dir;
    sliding_ = true;
  }
  max_slip_ = std::max(max_slip_, slip_.norm());
}

}  // namespace fictel::sim
