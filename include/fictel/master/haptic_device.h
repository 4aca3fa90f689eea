// The haptic device as the master controller sees it: read the handle, write a wrench. A real
// backend (e.g. the Force Dimension SDK driving a Sigma.7) and the simulated device
// (sim/haptic_device_sim.h) both implement HapticDevice; nothing here knows which one it is.
//
// Frame D is the device base frame with its origin at the workspace centre: the handle sits at
// the origin, with identity orientation, when it is centred. Twists and wrenches are
// [linear; angular], expressed in D, with the reference point at the handle.
#pragma once

#include <cstdint>

#include <fictel/math/se3.h>
#include <fictel/math/types.h>

namespace fictel::master {

/// Button bits of HapticDeviceState::buttons. Which physical switch carries which bit is the
/// backend's business (a Sigma.7 has one user button; a foot pedal can provide the clutch).
enum DeviceButton : std::uint32_t {
  kButtonClutch = 1u << 0,  ///< held: the operator re-indexes the handle (the replica holds)
  kButtonEngage = 1u << 1,  ///< pressed with the grasp closed: start (or stop) teleoperation
  kButtonStop = 1u << 2,    ///< pressed: the latched emergency stop (the replica holds)
  /// Held by the operator while teleoperating, when the master requires a deadman: released, the
  /// replica holds as with the clutch.
  kButtonDeadman = 1u << 3,
};

/// What the device can render and where its handle can go.
struct HapticDeviceLimits {
  double workspace_radius_m = 0.0;   ///< translational workspace: a sphere about the centre [m]
  double max_force_N = 0.0;          ///< largest force the handle can render [N]
  double max_torque_Nm = 0.0;        ///< largest torque the handle can render [N·m]
  double max_gripper_force_N = 0.0;  ///< largest force on the grasp DoF [N]
};

/// Sigma.7 figures (CHAI3D device table, REFERENCE.md §2).
inline constexpr HapticDeviceLimits kSigma7Limits{.workspace_radius_m = 0.075,
                                                  .max_force_N = 12.0,
                                                  .max_torque_Nm = 0.2,
                                                  .max_gripper_force_N = 8.0};

/// One sample of the device.
struct HapticDeviceState {
  double time_s = 0.0;                 ///< when the sample was taken [s] (device or sim clock)
  math::Pose pose_D_handle;            ///< handle pose relative to the workspace centre [m]
  Vec6 twist_D_handle = Vec6::Zero();  ///< handle twist [v (m/s); ω (rad/s)] in D
  double grasp = 0.0;                  ///< grasp DoF, 0 = open … 1 = fully closed
  std::uint32_t buttons = 0;           ///< DeviceButton bits held down
};

/// What the master asks the device to render.
struct HapticDeviceCommand {
  Vec6 wrench_D = Vec6::Zero();  ///< wrench on the handle [f (N); τ (N·m)] in D
  double gripper_force_N = 0.0;  ///< force on the grasp DoF [N], > 0 pushes it open
};

class HapticDevice {
 public:
  virtual ~HapticDevice() = default;

  /// Latest sample. Returns false when the device cannot deliver one (fault, disconnected);
  /// `state` is then unspecified. Never allocates, never throws.
  virtual bool read(HapticDeviceState& state) = 0;
  /// Renders `command` until the next write. A backend saturates it to limits() and refuses a
  /// non-finite one (renders zero). Never allocates, never throws.
  virtual void write(const HapticDeviceCommand& command) = 0;
  virtual HapticDeviceLimits limits() const = 0;
};

}  // namespace fictel::master
