#include <cmath>

#include <fictel/replica/motion_adaptation_params.h>

namespace fictel::replica {

namespace {

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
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
  if (std::string err = params::checkDeclared(*this, prefix); !err.empty()) return err;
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
