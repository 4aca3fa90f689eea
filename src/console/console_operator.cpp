#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fictel/console/console_operator.h>
#include <fictel/master/haptic_device.h>

namespace fictel::console {
namespace {

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

std::size_t source(const ConsoleInput& in) {
  return in.source < kInputSources ? in.source : kSourcePage;
}

Vec3 toVec(const std::array<double, 3>& a) {
  return Vec3(std::clamp(a[0], -1.0, 1.0), std::clamp(a[1], -1.0, 1.0),
              std::clamp(a[2], -1.0, 1.0));
}

}  // namespace

std::string ConsoleOperatorParams::validate(const std::string& prefix) const {
  const auto field = [&](const char* name) { return prefix + "." + name + " must be > 0"; };
  if (!positive(speed_linear_m_s)) return field("speed_linear_m_s");
  if (!positive(speed_angular_rad_s)) return field("speed_angular_rad_s");
  if (!positive(workspace_radius_m)) return field("workspace_radius_m");
  if (!positive(engage_close_s)) return field("engage_close_s");
  if (!positive(engage_press_s)) return field("engage_press_s");
  if (!(initial_grasp >= 0.0 && initial_grasp <= 1.0)) {
    return prefix + ".initial_grasp must be in [0, 1]";
  }
  return {};
}

ConsoleOperator::ConsoleOperator(const ConsoleOperatorParams& params) : params_(params) {
  if (const std::string e = params.validate(); !e.empty()) throw std::invalid_argument(e);
  grasp_ = params.initial_grasp;
}

void ConsoleOperator::apply(const ConsoleInput& in, double now_s) {
  switch (in.kind) {
    case InputKind::kDrive:
      v_[source(in)] = toVec(in.v);
      w_[source(in)] = toVec(in.w);
      break;
    case InputKind::kGrasp:
      grasp_ = std::clamp(in.value, 0.0, 1.0);
      break;
    case InputKind::kButton:
      if (in.button == ConsoleButton::kClutch) clutch_[source(in)] = in.on;
      // A press starts the gesture; a press during one is the same gesture.
      if (in.button == ConsoleButton::kEngage && in.on && !engaging(now_s)) {
        engage_start_s_ = now_s;
        engage_end_s_ = now_s + params_.engage_close_s + params_.engage_press_s;
      }
      break;
    case InputKind::kSwitch:
    case InputKind::kForceTarget:
    case InputKind::kLink:
    case InputKind::kArms:
      break;
  }
}

bool ConsoleOperator::clutchHeld() const {
  return std::any_of(clutch_.begin(), clutch_.end(), [](bool held) { return held; });
}

sim::OperatorIntent ConsoleOperator::intent(double now_s, double dt) {
  sim::OperatorIntent out;
  Vec3 v = Vec3::Zero(), w = Vec3::Zero();
  for (std::size_t i = 0; i < kInputSources; ++i) {
    v += v_[i];
    w += w_[i];
  }
  v = v.cwiseMax(-1.0).cwiseMin(1.0);
  w = w.cwiseMax(-1.0).cwiseMin(1.0);
  // Translation: integrate, then keep inside the workspace sphere; the reference rate is what the
  // intent really did (zero against the boundary), so the hand's damper does not pull outward.
  const Vec3 before = pose_.p;
  Vec3 p = pose_.p + params_.speed_linear_m_s * dt * v;
  const double r = p.norm();
  if (r > params_.workspace_radius_m) p *= params_.workspace_radius_m / r;
  pose_.p = p;
  const Vec3 omega = params_.speed_angular_rad_s * w;
  if (omega.squaredNorm() > 0.0) pose_.q = (math::quatExp(omega * dt) * pose_.q).normalized();
  out.pose_D = pose_;
  out.twist_D.head<3>() = dt > 0.0 ? Vec3((p - before) / dt) : Vec3::Zero();
  out.twist_D.tail<3>() = omega;

  out.grasp = grasp_;
  if (engaging(now_s)) {
    out.grasp = 1.0;
    if (now_s >= engage_start_s_ + params_.engage_close_s) out.buttons |= master::kButtonEngage;
  }
  if (clutchHeld()) out.buttons |= master::kButtonClutch;
  return out;
}

}  // namespace fictel::console
