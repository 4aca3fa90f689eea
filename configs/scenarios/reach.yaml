# `fictel run reach`: one simulated Panda follows a scripted Cartesian trajectory (minimum-jerk moves
# between waypoints), is pushed by an external force, and returns. Gains come from configs/gains.yaml.
plant:
  model: ../../models/panda.xml  # relative to this file
  initial_q: [0.0, 0.0, 0.0, -1.5707963, 0.0, 1.5707963, 0.7853982]  # [rad] home
  gravity_compensation: true   # the Panda firmware compensates the arm's weight
  friction: true               # Gaz et al. sigmoid joint friction
  # Ideal velocity and F/T sensing (the controller does not read τ_J, so the noise and offsets of
  # the joint torque sensors change only the logged h_e, the observer's estimate of the push).
  sensors:
    qd_std: 0.0
    tau_std: 0.05      # [Nm] joint torque sensor noise σ
    tau_offset: [0.3, -0.5, 0.2, 0.4, -0.15, 0.1, -0.08]  # [Nm] τ_J zero error per joint
    ft_force_std: 0.0
    ft_torque_std: 0.0
    ft_force_bias: [0.0, 0.0, 0.0]
    ft_torque_bias: [0.0, 0.0, 0.0]
    ft_force_drift: [0.0, 0.0, 0.0]
    ft_torque_drift: [0.0, 0.0, 0.0]
    seed: 11
    wrench_source: observer  # h_e (logged): observer (momentum observer on τ_J) | ft, as the
                             # teleoperation scenarios
snapshots:              # MuJoCo offscreen (EGL, headless) at these instants: snapshot_<t>s.png
  times_s: [2.0, 6.0]
  width_px: 640
  height_px: 480
  camera:
    lookat: [0.5, 0.0, 0.45]  # [m] world
    distance_m: 1.3
    azimuth_deg: 150.0
    elevation_deg: -20.0
reach:
  duration: 16.0               # [s] simulated
  # Each waypoint: [time s, dx, dy, dz m, rx, ry, rz rad (rotation vector)], relative to the start
  # pose of the control site, world frame.
  waypoints:
    - [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    - [3.0, 0.10, 0.0, 0.0, 0.0, 0.0, 0.0]
    - [5.0, 0.10, 0.10, -0.05, 0.0, 0.0, 0.3]
    - [7.0, 0.0, 0.10, 0.05, 0.2, 0.0, 0.0]
    - [9.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  push:
    site: ee
    start: 11.0                # [s]
    duration: 1.0              # [s]
    force: [0.0, 30.0, 0.0]    # [N] world frame, through the site
