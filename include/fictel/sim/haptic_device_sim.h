// A simulated Sigma.7-like haptic device: a light handle with 3 translations, 3 rotations and a
// grasp DoF, integrated with plain Eigen (no MuJoCo: it stands in for hardware, not for the
// world). Per tick of period dt, with the rendered command held over the tick:
//
//   m·v̇ = f_cmd + f_hand − c·v + f_stop          p ← p + h·v           (semi-implicit Euler,
//   I·ω̇ = τ_cmd + τ_hand − c_r·ω + τ_stop         R ← exp(h·ω)·R        h = dt/substeps; SO(3),
//                                                                        spatial ω)
//   m_g·L·s̈ = F_grasp,hand − F_gripper,cmd − c_g·L·ṡ,  s ∈ [0, 1] (grasp), L the finger travel
//
// The viscous terms are integrated implicitly (unconditionally stable); the mechanical stops are
// spring-dampers that only push:
//   workspace: |p| > r_ws       → f_stop = −max(0, k_s·(|p| − r_ws) + c_s·(p̂·v))·p̂
//   rotation:  |log R| > θ_lim  → the same on the rotation vector (a cone of half-angle θ_lim)
// The rotational inertia is isotropic, so there is no gyroscopic term. Gravity is assumed
// compensated by the device (as the real one does).
//
// The command written through HapticDevice::write is saturated to the device limits (force and
// torque by norm, gripper force by value) and each clipped write is counted; a non-finite command
// renders zero and counts a fault. Deterministic: the same inputs give the same trajectory bit for
// bit. step() never allocates and never throws.
#pragma once

#include <cstdint>
#include <string>

#include <fictel/master/haptic_device.h>
#include <fictel/math/se3.h>
#include <fictel/math/status.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {

/// What the operator's hand does to the device during one tick (see operator_hand.h).
struct HandAction {
  Vec6 wrench_D = Vec6::Zero();  ///< wrench the hand applies on the handle [N; N·m] in D
  double grasp_force_N = 0.0;    ///< closing force on the grasp DoF [N] (> 0 closes)
  std::uint32_t buttons = 0;     ///< master::DeviceButton bits the hand holds down
};

struct HapticDeviceSimParams {
  master::HapticDeviceLimits limits = master::kSigma7Limits;
  double dt = 1e-3;                       ///< tick [s] > 0
  int substeps = 1;                       ///< integration steps per tick (≥ 1), inputs held
  double mass_kg = 0.2;                   ///< translational inertia of the handle [kg]
  double inertia_kgm2 = 1e-4;             ///< rotational inertia of the handle [kg·m²]
  double damping_linear = 1.0;            ///< intrinsic viscous damping [N·s/m] ≥ 0
  double damping_angular = 2e-3;          ///< intrinsic viscous damping [N·m·s/rad] ≥ 0
  double stop_stiffness = 5e4;            ///< workspace stop [N/m] > 0
  double stop_damping = 150.0;            ///< workspace stop [N·s/m] ≥ 0
  double rotation_limit_rad = 1.22;       ///< wrist cone half-angle [rad] (≈ 70°), in (0, π)
  double rotation_stop_stiffness = 20.0;  ///< [N·m/rad] > 0
  double rotation_stop_damping = 0.05;    ///< [N·m·s/rad] ≥ 0
  double gripper_travel_m = 0.03;         ///< finger travel from open to closed [m] > 0
  double gripper_mass_kg = 0.02;          ///< [kg] > 0
  double gripper_damping = 0.5;           ///< [N·s/m] ≥ 0
  math::Pose initial_pose_D;              ///< handle pose at reset (inside the workspace)
  double initial_grasp = 0.0;             ///< [0, 1]

  /// Empty when valid, else a message naming "<prefix>.<field>" and its value.
  std::string validate(const std::string& prefix = "haptic_device") const;
};

/// Counters since reset.
struct HapticDeviceSimCounters {
  std::uint64_t ticks = 0;
  std::uint64_t writes = 0;
  std::uint64_t force_saturations = 0;     ///< writes whose |f| exceeded max_force_N
  std::uint64_t torque_saturations = 0;    ///< writes whose |τ| exceeded max_torque_Nm
  std::uint64_t gripper_saturations = 0;   ///< writes whose |gripper force| exceeded its limit
  std::uint64_t command_faults = 0;        ///< non-finite writes (rendered as zero)
  std::uint64_t hand_faults = 0;           ///< non-finite hand actions (treated as no action)
  std::uint64_t workspace_stop_ticks = 0;  ///< ticks that ended in contact with the sphere stop
  std::uint64_t rotation_stop_ticks = 0;   ///< ticks that ended in contact with the wrist stop
};

class HapticDeviceSim final : public master::HapticDevice {
 public:
  /// Sigma.7-like defaults.
  HapticDeviceSim();
  /// Throws SimError naming the bad field.
  explicit HapticDeviceSim(const HapticDeviceSimParams& params);

  /// Validates ("" or the message; unchanged on error) and resets.
  Status configure(const HapticDeviceSimParams& params);
  /// Handle at params.initial_pose_D at rest, time 0, command zero, counters zero.
  void reset();

  bool read(master::HapticDeviceState& state) override;
  void write(const master::HapticDeviceCommand& command) override;
  master::HapticDeviceLimits limits() const override { return params_.limits; }

  /// Advances one tick (dt) with the last written command and the hand's action.
  void step(const HandAction& hand);

  /// Test and fault-injection hooks: the next read() reports these instead of the true state.
  void injectNonFiniteRead(bool on) { inject_nan_ = on; }
  /// Puts the handle at a pose and twist (e.g. a scenario's start). No validation beyond
  /// finiteness (a non-finite value is ignored and returns false).
  bool setState(const math::Pose& pose_D, const Vec6& twist_D);

  double time() const { return static_cast<double>(counters_.ticks) * params_.dt; }
  const math::Pose& pose() const { return pose_; }
  const Vec6& twist() const { return twist_; }
  double grasp() const { return grasp_; }
  /// The command being rendered after saturation [N; N·m] in D.
  const Vec6& renderedWrench() const { return rendered_wrench_; }
  double renderedGripperForce() const { return rendered_gripper_N_; }
  /// Wrench the stops applied during the last substep of the last tick [N; N·m] in D.
  const Vec6& stopWrench() const { return stop_wrench_; }
  /// Kinetic energy of handle and gripper [J].
  double kineticEnergy() const;
  /// Energy held by the two stops (their springs) [J].
  double stopEnergy() const;
  const HapticDeviceSimCounters& counters() const { return counters_; }
  const HapticDeviceSimParams& params() const { return params_; }

 private:
  HapticDeviceSimParams params_;
  math::Pose pose_;
  Vec6 twist_ = Vec6::Zero();
  double grasp_ = 0.0;
  double grasp_rate_ = 0.0;  // ds/dt [1/s]
  std::uint32_t buttons_ = 0;
  Vec6 rendered_wrench_ = Vec6::Zero();
  double rendered_gripper_N_ = 0.0;
  Vec6 stop_wrench_ = Vec6::Zero();
  bool inject_nan_ = false;
  HapticDeviceSimCounters counters_;
};

}  // namespace fictel::sim
