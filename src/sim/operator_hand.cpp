#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <fictel/math/param_check.h>
#include <fictel/math/tolerances.h>
#include <fictel/sim/operator_hand.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {
namespace {

bool finiteIntent(const OperatorIntent& in) {
  return math::isFinite(in.pose_D) && in.twist_D.allFinite() && std::isfinite(in.grasp) &&
         std::isfinite(in.grip) && in.grip >= 1.0;
}

bool finiteState(const master::HapticDeviceState& s) {
  return math::isFinite(s.pose_D_handle) && s.twist_D_handle.allFinite() && std::isfinite(s.grasp);
}

}  // namespace

std::string OperatorHandParams::validate(const std::string& prefix) const {
  if (auto err = params::checkFields(prefix, {{"stiffness_linear", stiffness_linear, true},
                                              {"damping_linear", damping_linear, false},
                                              {"stiffness_angular", stiffness_angular, true},
                                              {"damping_angular", damping_angular, false},
                                              {"grasp_stiffness", grasp_stiffness, true},
                                              {"gripper_travel_m", gripper_travel_m, true},
                                              {"max_force_N", max_force_N, true},
                                              {"max_torque_Nm", max_torque_Nm, true},
                                              {"max_grasp_force_N", max_grasp_force_N, true}});
      !err.empty()) {
    return err;
  }
  return {};
}

OperatorHand::OperatorHand(const OperatorHandParams& params) {
  if (Status s = configure(params); !s.ok()) throw SimError(s.message());
}

Status OperatorHand::configure(const OperatorHandParams& params) {
  if (std::string err = params.validate(); !err.empty()) return Status::invalid(std::move(err));
  params_ = params;
  last_ = {};
  spring_energy_ = 0.0;
  return {};
}

HandAction OperatorHand::update(const OperatorIntent& intent,
                                const master::HapticDeviceState& device) {
  if (!finiteIntent(intent) || !finiteState(device)) {
    ++faults_;
    last_ = {};
    spring_energy_ = 0.0;
    return last_;
  }
  const OperatorHandParams& p = params_;
  const double k = intent.grip, d = std::sqrt(intent.grip);
  const Vec3 dp = intent.pose_D.p - device.pose_D_handle.p;
  const Vec3 dr = math::quatLog(intent.pose_D.q * device.pose_D_handle.q.conjugate());
  const Vec3 f =
      k * p.stiffness_linear * dp +
      d * p.damping_linear * (intent.twist_D.head<3>() - device.twist_D_handle.head<3>());
  const Vec3 tau =
      k * p.stiffness_angular * dr +
      d * p.damping_angular * (intent.twist_D.tail<3>() - device.twist_D_handle.tail<3>());
  HandAction a;
  a.wrench_D.head<3>() = math::clampNorm(f, p.max_force_N);
  a.wrench_D.tail<3>() = math::clampNorm(tau, p.max_torque_Nm);
  const double ds = std::clamp(intent.grasp, 0.0, 1.0) - device.grasp;
  a.grasp_force_N = std::clamp(p.grasp_stiffness * p.gripper_travel_m * ds, -p.max_grasp_force_N,
                               p.max_grasp_force_N);
  a.buttons = intent.buttons;
  spring_energy_ = 0.5 * k * p.stiffness_linear * dp.squaredNorm() +
                   0.5 * k * p.stiffness_angular * dr.squaredNorm() +
                   0.5 * p.grasp_stiffness * (p.gripper_travel_m * ds) * (p.gripper_travel_m * ds);
  last_ = a;
  return a;
}

KeyframeScript::KeyframeScript(std::vector<IntentKeyframe> keyframes) {
  if (Status s = configure(std::move(keyframes)); !s.ok()) throw SimError(s.message());
}

namespace {

// "" when the keyframes make a script, else the first bad one named.
std::string keyframeError(const std::vector<IntentKeyframe>& keyframes) {
  if (keyframes.empty()) return "keyframes must not be empty";
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    const IntentKeyframe& k = keyframes[i];
    char name[64];
    std::snprintf(name, sizeof name, "keyframes[%zu]", i);
    if (!std::isfinite(k.time_s)) return std::string(name) + ".time_s must be finite";
    if (i > 0 && !(k.time_s > keyframes[i - 1].time_s)) {
      return std::string(name) + ".time_s must be greater than the previous keyframe's";
    }
    if (!math::isFinite(k.pose_D) ||
        std::abs(k.pose_D.q.norm() - 1.0) > math::kUnitQuaternionTolerance) {
      return std::string(name) + ".pose_D must be finite with a unit quaternion";
    }
    if (!(k.grasp >= 0.0 && k.grasp <= 1.0)) return std::string(name) + ".grasp must be in [0, 1]";
  }
  return {};
}

}  // namespace

Status KeyframeScript::configure(std::vector<IntentKeyframe> keyframes) {
  if (std::string err = keyframeError(keyframes); !err.empty()) {
    return Status::invalid(std::move(err));
  }
  frames_ = std::move(keyframes);
  return {};
}

OperatorIntent KeyframeScript::at(double t) const {
  OperatorIntent out;
  if (frames_.empty()) return out;
  if (!(t > frames_.front().time_s)) {  // also catches NaN: hold the first keyframe
    const IntentKeyframe& k = frames_.front();
    out.pose_D = k.pose_D;
    out.grasp = k.grasp;
    out.buttons = k.buttons;
    return out;
  }
  if (t >= frames_.back().time_s) {
    const IntentKeyframe& k = frames_.back();
    out.pose_D = k.pose_D;
    out.grasp = k.grasp;
    out.buttons = k.buttons;
    return out;
  }
  // First keyframe strictly after t.
  const auto next =
      std::upper_bound(frames_.begin(), frames_.end(), t,
                       [](double v, const IntentKeyframe& k) { return v < k.time_s; });
  const IntentKeyframe& b = *next;
  const IntentKeyframe& a = *(next - 1);
  const double span = b.time_s - a.time_s;
  const double u = (t - a.time_s) / span;
  out.pose_D.p = a.pose_D.p + u * (b.pose_D.p - a.pose_D.p);
  out.pose_D.q = a.pose_D.q.slerp(u, b.pose_D.q).normalized();
  out.grasp = a.grasp + u * (b.grasp - a.grasp);
  out.buttons = a.buttons;
  out.twist_D.head<3>() = (b.pose_D.p - a.pose_D.p) / span;
  out.twist_D.tail<3>() = math::quatLog(b.pose_D.q * a.pose_D.q.conjugate()) / span;
  return out;
}

}  // namespace fictel::sim
