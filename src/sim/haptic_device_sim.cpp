#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fictel/math/param_check.h>
#include <fictel/math/tolerances.h>
#include <fictel/sim/haptic_device_sim.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {
namespace {

// Inward push of a one-sided spring-damper stop along the outward unit normal n, for a
// penetration depth pen ≥ 0 and outward normal speed vn: never pulls.
double stopPush(double stiffness, double damping, double pen, double vn) {
  return std::max(0.0, stiffness * pen + damping * vn);
}

}  // namespace

std::string HapticDeviceSimParams::validate(const std::string& prefix) const {
  if (auto err = params::checkFields(
          prefix, {{"limits.workspace_radius_m", limits.workspace_radius_m, true},
                   {"limits.max_force_N", limits.max_force_N, true},
                   {"limits.max_torque_Nm", limits.max_torque_Nm, true},
                   {"limits.max_gripper_force_N", limits.max_gripper_force_N, false},
                   {"dt", dt, true},
                   {"mass_kg", mass_kg, true},
                   {"inertia_kgm2", inertia_kgm2, true},
                   {"damping_linear", damping_linear, false},
                   {"damping_angular", damping_angular, false},
                   {"stop_stiffness", stop_stiffness, true},
                   {"stop_damping", stop_damping, false},
                   {"rotation_limit_rad", rotation_limit_rad, true},
                   {"rotation_stop_stiffness", rotation_stop_stiffness, true},
                   {"rotation_stop_damping", rotation_stop_damping, false},
                   {"gripper_travel_m", gripper_travel_m, true},
                   {"gripper_mass_kg", gripper_mass_kg, true},
                   {"gripper_damping", gripper_damping, false}});
      !err.empty()) {
    return err;
  }
  if (substeps < 1) {
    return params::fieldMessage(prefix, "substeps", static_cast<double>(substeps), "must be >= 1");
  }
  if (!(rotation_limit_rad < std::numbers::pi)) {
    return params::fieldMessage(prefix, "rotation_limit_rad", rotation_limit_rad,
                                "must be below pi");
  }
  if (!math::isFinite(initial_pose_D) ||
      std::abs(initial_pose_D.q.norm() - 1.0) > math::kUnitQuaternionTolerance) {
    return prefix + ".initial_pose_D must be finite with a unit quaternion";
  }
  if (initial_pose_D.p.norm() > limits.workspace_radius_m) {
    return params::fieldMessage(prefix, "initial_pose_D.p (norm)", initial_pose_D.p.norm(),
                                "must lie inside limits.workspace_radius_m");
  }
  if (math::quatLog(initial_pose_D.q).norm() > rotation_limit_rad) {
    return params::fieldMessage(prefix, "initial_pose_D.q (angle)",
                                math::quatLog(initial_pose_D.q).norm(),
                                "must lie inside rotation_limit_rad");
  }
  if (!(initial_grasp >= 0.0 && initial_grasp <= 1.0)) {
    return params::fieldMessage(prefix, "initial_grasp", initial_grasp, "must be in [0, 1]");
  }
  return {};
}

HapticDeviceSim::HapticDeviceSim() {
  const Status defaults = configure(HapticDeviceSimParams{});
  (void)defaults;  // the defaults are valid (tested)
}

HapticDeviceSim::HapticDeviceSim(const HapticDeviceSimParams& params) {
  if (Status s = configure(params); !s.ok()) throw SimError(s.message());
}

Status HapticDeviceSim::configure(const HapticDeviceSimParams& params) {
  if (std::string err = params.validate(); !err.empty()) return Status::invalid(std::move(err));
  params_ = params;
  reset();
  return {};
}

void HapticDeviceSim::reset() {
  pose_ = params_.initial_pose_D;
  twist_.setZero();
  grasp_ = params_.initial_grasp;
  grasp_rate_ = 0.0;
  buttons_ = 0;
  rendered_wrench_.setZero();
  rendered_gripper_N_ = 0.0;
  stop_wrench_.setZero();
  counters_ = {};
}

bool HapticDeviceSim::read(master::HapticDeviceState& state) {
  state.time_s = time();
  state.pose_D_handle = pose_;
  state.twist_D_handle = twist_;
  state.grasp = grasp_;
  state.buttons = buttons_;
  if (inject_nan_) state.pose_D_handle.p.x() = std::numeric_limits<double>::quiet_NaN();
  return true;
}

void HapticDeviceSim::write(const master::HapticDeviceCommand& command) {
  ++counters_.writes;
  if (!command.wrench_D.allFinite() || !std::isfinite(command.gripper_force_N)) {
    ++counters_.command_faults;
    rendered_wrench_.setZero();
    rendered_gripper_N_ = 0.0;
    return;
  }
  const master::HapticDeviceLimits& lim = params_.limits;
  const Vec3 f = command.wrench_D.head<3>();
  const Vec3 tau = command.wrench_D.tail<3>();
  if (f.norm() > lim.max_force_N) ++counters_.force_saturations;
  if (tau.norm() > lim.max_torque_Nm) ++counters_.torque_saturations;
  if (std::abs(command.gripper_force_N) > lim.max_gripper_force_N) {
    ++counters_.gripper_saturations;
  }
  rendered_wrench_.head<3>() = math::clampNorm(f, lim.max_force_N);
  rendered_wrench_.tail<3>() = math::clampNorm(tau, lim.max_torque_Nm);
  rendered_gripper_N_ =
      std::clamp(command.gripper_force_N, -lim.max_gripper_force_N, lim.max_gripper_force_N);
}

bool HapticDeviceSim::setState(const math::Pose& pose_D, const Vec6& twist_D) {
  if (!math::isFinite(pose_D) || !twist_D.allFinite() ||
      pose_D.q.norm() < math::kDegenerateQuaternionNorm)
    return false;
  pose_ = {pose_D.p, pose_D.q.normalized()};
  twist_ = twist_D;
  return true;
}

void HapticDeviceSim::step(const HandAction& hand_in) {
  HandAction hand = hand_in;
  if (!hand.wrench_D.allFinite() || !std::isfinite(hand.grasp_force_N)) {
    ++counters_.hand_faults;
    hand.wrench_D.setZero();
    hand.grasp_force_N = 0.0;
  }
  buttons_ = hand.buttons;
  const HapticDeviceSimParams& p = params_;
  const double h = p.dt / p.substeps;
  const Vec6 applied = rendered_wrench_ + hand.wrench_D;
  bool in_ws_stop = false, in_rot_stop = false;
  for (int s = 0; s < p.substeps; ++s) {
    // Translation.
    Vec3 v = twist_.head<3>();
    Vec3 f = applied.head<3>();
    Vec3 f_stop = Vec3::Zero();
    const double r = pose_.p.norm();
    if (r > p.limits.workspace_radius_m) {
      const Vec3 n = pose_.p / r;
      f_stop =
          -stopPush(p.stop_stiffness, p.stop_damping, r - p.limits.workspace_radius_m, n.dot(v)) *
          n;
    }
    f += f_stop;
    v = (v + (h / p.mass_kg) * f) / (1.0 + h * p.damping_linear / p.mass_kg);
    pose_.p += h * v;
    twist_.head<3>() = v;

    // Rotation (spatial angular velocity, R ← exp(h·ω)·R).
    Vec3 w = twist_.tail<3>();
    Vec3 tau = applied.tail<3>();
    Vec3 tau_stop = Vec3::Zero();
    const Vec3 phi = math::quatLog(pose_.q);
    const double angle = phi.norm();
    if (angle > p.rotation_limit_rad) {
      const Vec3 n = phi / angle;
      tau_stop = -stopPush(p.rotation_stop_stiffness, p.rotation_stop_damping,
                           angle - p.rotation_limit_rad, n.dot(w)) *
                 n;
    }
    tau += tau_stop;
    w = (w + (h / p.inertia_kgm2) * tau) / (1.0 + h * p.damping_angular / p.inertia_kgm2);
    pose_.q = (math::quatExp(h * w) * pose_.q).normalized();
    twist_.tail<3>() = w;
    stop_wrench_ << f_stop, tau_stop;

    // Grasp DoF, in travel coordinates y = L·s [m]; inelastic end stops.
    const double L = p.gripper_travel_m;
    double ydot = L * grasp_rate_;
    const double fg = hand.grasp_force_N - rendered_gripper_N_;
    ydot =
        (ydot + (h / p.gripper_mass_kg) * fg) / (1.0 + h * p.gripper_damping / p.gripper_mass_kg);
    double s_next = grasp_ + h * ydot / L;
    if (s_next <= 0.0) {
      s_next = 0.0;
      ydot = std::max(0.0, ydot);
    } else if (s_next >= 1.0) {
      s_next = 1.0;
      ydot = std::min(0.0, ydot);
    }
    grasp_ = s_next;
    grasp_rate_ = ydot / L;
  }
  in_ws_stop = pose_.p.norm() > p.limits.workspace_radius_m;
  in_rot_stop = math::quatLog(pose_.q).norm() > p.rotation_limit_rad;
  if (in_ws_stop) ++counters_.workspace_stop_ticks;
  if (in_rot_stop) ++counters_.rotation_stop_ticks;
  ++counters_.ticks;
}

double HapticDeviceSim::kineticEnergy() const {
  const double L = params_.gripper_travel_m;
  return 0.5 * params_.mass_kg * twist_.head<3>().squaredNorm() +
         0.5 * params_.inertia_kgm2 * twist_.tail<3>().squaredNorm() +
         0.5 * params_.gripper_mass_kg * (L * grasp_rate_) * (L * grasp_rate_);
}

double HapticDeviceSim::stopEnergy() const {
  const double pen = std::max(0.0, pose_.p.norm() - params_.limits.workspace_radius_m);
  const double ang = std::max(0.0, math::quatLog(pose_.q).norm() - params_.rotation_limit_rad);
  return 0.5 * params_.stop_stiffness * pen * pen +
         0.5 * params_.rotation_stop_stiffness * ang * ang;
}

}  // namespace fictel::sim
