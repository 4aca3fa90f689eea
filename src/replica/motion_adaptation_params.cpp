#include <cmath>

#include <fictel/replica/motion_adaptation_params.h>

namespace fictel::replica {

namespace {

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}
bool nonNegativeFinite(double v) {
  return std::isfinite(v) && v >= 0.0;
}
bool inUnitInterval(double v) {
  return std::isfinite(v) && v > 0.0 && v <= 1.0;
}

std::string at(const std::string& field, int i) {
  return field + "[" + std::to_string(i) + "]";
}

}  // namespace

std::string MotionAdaptationParams::validate(const std::string& prefix) const {
  const std::string p = prefix + ".";
  if (!positiveFinite(dt)) return p + "dt must be finite and > 0";
  if (control_site.empty()) return p + "control_site must name a site";
  if (flange_site.empty()) return p + "flange_site must name a site";
  const struct {
    const char* name;
    double value;
  } positive[] = {{"position_weight", position_weight},
                  {"rotation_weight", rotation_weight},
                  {"position_clamp", position_clamp},
                  {"rotation_clamp", rotation_clamp},
                  {"posture_clamp", posture_clamp},
                  {"step_weight", step_weight},
                  {"reference_radius_position", reference_radius_position},
                  {"reference_radius_rotation", reference_radius_rotation}};
  for (const auto& f : positive) {
    if (!positiveFinite(f.value)) return p + f.name + " must be finite and > 0";
  }
  if (!nonNegativeFinite(posture_weight)) return p + "posture_weight must be finite and >= 0";
  if (!nonNegativeFinite(torque_weight)) return p + "torque_weight must be finite and >= 0";
  if (!nonNegativeFinite(null_space_damping)) {
    return p + "null_space_damping must be finite and >= 0";
  }
  if (!nonNegativeFinite(joint_limit_margin)) {
    return p + "joint_limit_margin must be finite and >= 0";
  }
  const struct {
    const char* name;
    double value;
  } fractions[] = {{"joint_limit_fraction", joint_limit_fraction},
                   {"velocity_factor", velocity_factor},
                   {"torque_factor", torque_factor}};
  for (const auto& f : fractions) {
    if (!inUnitInterval(f.value)) return p + f.name + " must be in (0, 1]";
  }
  if (auto err = envelope.validate(prefix + ".envelope"); !err.empty()) return err;
  if (!posture_from_reset && !q_posture.allFinite()) return p + "q_posture must be finite";
  return {};
}

std::string validateMotionAdaptationLimits(const robot::JointLimits& limits, double margin,
                                           const std::string& prefix) {
  const std::string p = prefix + ".";
  for (int i = 0; i < kArmDof; ++i) {
    if (!std::isfinite(limits.q_min[i])) return at(p + "q_min", i) + " must be finite";
    if (!std::isfinite(limits.q_max[i])) return at(p + "q_max", i) + " must be finite";
    if (!(limits.q_max[i] - limits.q_min[i] > 2.0 * margin)) {
      return at(p + "q_max", i) + " must exceed q_min by more than twice the joint limit margin";
    }
    if (!positiveFinite(limits.qd_max[i])) return at(p + "qd_max", i) + " must be finite and > 0";
    if (!positiveFinite(limits.tau_max[i])) {
      return at(p + "tau_max", i) + " must be finite and > 0";
    }
  }
  return {};
}

}  // namespace fictel::replica
