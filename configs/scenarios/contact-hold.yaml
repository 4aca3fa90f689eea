# `fictel run contact-hold`: bilateral teleoperation with the tool *held* on a surface, as a surgeon
# or a sonographer rests a tool on tissue. Same scene, plant, link and master as contact.yaml. The
# scripted operator engages, half-opens the grasp (K_H ≈ 0.5), presses the tool onto the stiff table
# and holds it there for 10 s, lifts, moves over, presses into the soft block and holds 10 s, lifts.
# Write your own operator script in a file and pass it with --config (rows of any number).
plant:
  model: ../../models/scenes/contact.xml  # relative to this file
  initial_q: [0.0, 0.0, 0.0, -1.5707963, 0.0, 1.5707963, 0.7853982]  # [rad] home
  gravity_compensation: true
  friction: true
  # Realistic conditions: the controller's model is not the plant, sensors are noisy and biased,
  # and the Panda's collision reflex stops the arm on a hard impact.
  model_mismatch:      # the controller's arm model: masses/inertias and CoMs off by up to ±10 %
    mass: 0.1
    com: 0.1
    seed: 3
  sensors:
    qd_std: 0.002      # [rad/s] joint velocity noise σ
    tau_std: 0.05      # [Nm] joint torque sensor noise σ
    tau_offset: [0.3, -0.5, 0.2, 0.4, -0.15, 0.1, -0.08]  # [Nm] τ_J zero error per joint
    ft_force_std: 0.2  # [N] F/T force noise σ, per axis
    ft_torque_std: 0.01  # [Nm] F/T moment noise σ
    ft_force_bias: [0.4, -0.3, 0.6]      # [N] F/T force bias (world axes)
    ft_torque_bias: [0.02, -0.01, 0.015] # [Nm]
    ft_force_drift: [0.0, 0.0, 0.0]      # [N/s] F/T bias drift (world axes)
    ft_torque_drift: [0.0, 0.0, 0.0]     # [Nm/s]
    wrench_source: observer  # h_e: observer (momentum observer on τ_J, as the paper's Panda, which
                             # had no F/T; tared at the start) | ft (the flange F/T sensor above,
                             # untared); docs/wrench_sensing.md
    seed: 11
  collision:           # Cartesian collision reflex (fault, brakes) like the Panda's
    force_limit_n: 100.0  # [N] on the filtered true contact force
    filter_s: 0.005       # [s]
snapshots:              # MuJoCo offscreen (EGL, headless) at these instants: snapshot_<t>s.png
  times_s: [8.0, 22.0]
  width_px: 640
  height_px: 480
  camera:
    lookat: [0.5, 0.0, 0.45]  # [m] world
    distance_m: 1.3
    azimuth_deg: 150.0
    elevation_deg: -20.0
link:
  delay_s: 0.25        # [s] one way, each direction
  jitter_s: 0.002      # [s] uniform bound (capped at delay_s)
  loss: 0.0            # probability per datagram, each direction
  feedback_hz: 10.0    # [Hz] replica → master (commands go at 1 kHz)
  seed: 1
  command_timeout_s: 0.1  # [s] replica watchdog: hold after this much silence
master:                # the master side (other fields: MasterParams defaults)
  operator:
    require_deadman: false   # true: teleoperate only while button 8 (the deadman) is held
  mapping:
    translation_scale: 1.0   # handle displacement → replica displacement
  feedback:
    damping_linear: 0.0      # [N·s/m] always-on handle damping D_h
    force_scale: 1.0         # S, force part, on K_H·h_e
    k_h:                     # K_H: from the grasp DoF (the paper), or fixed
      from_grasp: true
      fixed: 0.5
    method: local-model      # local-model (default, docs/held_contact.md) | direct (K_H·h_e as
                             # received) | tdpa | tank (direct through a passivity layer on the
                             # handle) | tdpa-2port (TDPA across the channel) | wave (wave variables)
    source: sensor           # sensor (the replica's measured wrench) | nlpd (the replica's own
                             # NLPD on the master–replica error: limits and unknown loads felt too)
    wave_impedance: 40.0     # b [N·s/m], method wave (both sides)
    passivity:               # tdpa / tank: the layer on the handle port (master/passivity_layer.h)
      tank_initial_j: 0.05   # [J] tank at start
      tank_max_j: 0.2        # [J] tank capacity: no energy banked beyond it
      tank_floor_j: 0.0      # [J] the tank never drops below
      max_damping: 30.0      # [N·s/m] largest damper the layer adds (Sigma.7: 30)
    local_model:             # contact model anchored at the command the replica followed
      stiffness: 500.0       # k̂ [N/m]: the replica's command stiffness bound (its FIC K0)
      contact_onset_n: 1.5   # [N] below this |h_e| the replica is not in contact
      contact_full_n: 3.0    # [N] a contact this firm creates the surface plane
      update_filter_s: 0.05  # [s] low-pass of the model's updates
      forget_distance_m: 0.02  # [m] the plane is dropped this far from its last contact
      normal_filter_s: 0.5   # [s] low-pass of the normal (friction tilts the force)
      model_radius_m: 0.04   # [m] the plane is dropped once the command is this far across it
      friction_limit: 1.0    # tangential feedback ≤ this × normal feedback
      bound_margin_n: 3.0    # [N] force beyond the replica's linear spring taken as sensor bias
teleop:
  duration: 37.0       # [s] simulated: last keyframe + 2·(2 s delay) + the 3 s end window
  # The operator's FC switches (a pedal): rows [t s, on 0/1, axes (x 1, y 2, z 4), f_x, f_y, f_z N:
  # the force the tool is to exert, world]. None: the FC stays off (the therapist leads).
  force_control: []
  # An operator who regulates what they feel (sim/reactive_operator.h): off, the hand is the
  # passive spring of the keyframes (the worst case). On, it leans along each force goal's
  # direction until the handle pushes back with the felt force asked, with a human's reaction
  # time and bandwidth, and stiffens its grip when the handle moves on its own.
  operator:
    enabled: false
    reaction_time_s: 0.2     # [s] humans 0.15–0.25
    bandwidth_hz: 1.5        # [Hz] voluntary force control ≈ 1–2
    force_gain: 0.01         # [m/(N·s)] lean rate per newton short of the goal
    max_offset_m: 0.06       # [m] the lean's reach
    max_lean_speed_m_s: 0.05  # [m/s] how fast it leans at most
    release_s: 0.5           # [s] the lean eases off over this without a goal
    max_grip: 4.0            # co-contraction: hand stiffness 300 → 1200 N/m at most
    grip_onset_speed: 0.05   # [m/s] the handle moving on its own this fast
    grip_rise_s: 0.1         # [s]
    grip_relax_s: 1.0        # [s]
  # Rows [t s, on 0/1, n_x, n_y, n_z (device frame), felt force N], each held until the next.
  force_goals: []
  # [time s, x, y, z (intended handle position, device frame, m), grasp 0..1, buttons]
  # buttons: 2 = engage. Stiff table top 2 cm under the tool at y < 0, soft block top 1 cm under
  # it at y > 0 (translation scale 1): the operator intends 3 cm into each and keeps that intent.
  keyframes:
    - [0.0,  0.0,    0.0,    0.0,   1.0, 0]
    - [0.3,  0.0,    0.0,    0.0,   1.0, 2]
    - [0.35, 0.0,    0.0,    0.0,   1.0, 0]
    - [0.8,  0.0,    0.0,    0.0,   0.5, 0]
    - [1.5,  0.0,    0.0,    0.0,   0.5, 0]
    - [2.5,  0.0,   -0.035,  0.0,   0.5, 0]
    - [4.0,  0.0,   -0.035, -0.05,  0.5, 0]
    - [14.0, 0.0,   -0.035, -0.05,  0.5, 0]
    - [15.0, 0.0,   -0.035,  0.0,   0.5, 0]
    - [16.0, 0.0,    0.035,  0.0,   0.5, 0]
    - [17.5, 0.0,    0.035, -0.04,  0.5, 0]
    - [27.5, 0.0,    0.035, -0.04,  0.5, 0]
    - [28.5, 0.0,    0.0,    0.0,   0.5, 0]
    - [29.5, 0.0,    0.0,    0.0,   0.5, 0]
