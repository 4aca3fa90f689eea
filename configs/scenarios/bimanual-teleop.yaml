# `fictel run bimanual-teleop`: one haptic device drives two Pandas through a delayed, lossy link.
# The operator engages, the console switches coordination and the relative term on, the hands
# squeeze the 0.2 kg box of bimanual-lift (the replica's own planned squeeze), and the operator
# lifts it 5 cm, carries it round and sets it down, feeling its weight (the sum of the two arms'
# h_e, in which the squeeze cancels). docs/bimanual.md. Gains: configs/gains.yaml.
plant:
  model: ../../models/scenes/bimanual_box.xml  # the two-arm world with the box (relative to here)
  arm_model: ../../models/panda.xml  # the one-arm model each arm's controller uses
  gravity_compensation: true
  friction: true
  model_mismatch:           # each arm's controller model misidentified (per-arm seeds)
    mass: 0.05
    com: 0.05
    seed: 3
  sensors:                  # the Panda's joint sensors: h_e (and what the operator feels) comes
    qd_std: 0.002           # from the joint torques (the momentum observer, tared at the start)
    tau_std: 0.05           # [Nm]
    tau_offset: [0.3, -0.5, 0.2, 0.4, -0.15, 0.1, -0.08]  # [Nm] τ_J zero error per joint
    ft_force_std: 0.0
    ft_torque_std: 0.0
    ft_force_bias: [0.0, 0.0, 0.0]
    ft_torque_bias: [0.0, 0.0, 0.0]
    seed: 11
grasp:                      # where the hands start: facing each other across the box
  center: [0.5, 0.0, 0.4]   # [m] the box's centre
  half_width: 0.05          # [m] each tool centre point this far from it (finger tips at 4.34 cm)
  contact:                  # the fingers on the box: what the coordinated MA assumes
    squeeze_force: 3.0      # [N] each hand aims for
    friction: 0.4           # μ the MA plans with (the scene's is 1: a margin of 2.5)
    torsion_friction: 0.01  # [m]
    cop_x: 0.02             # [m] the fingers' pads
    cop_y: 0.02
    min_normal_force: 0.0
    max_normal_force: 10.0  # [N] never squeeze harder
link:
  delay_s: 0.05        # [s] one way, each direction
  jitter_s: 0.002      # [s] uniform bound (capped at delay_s)
  loss: 0.0            # probability per datagram, each direction
  feedback_hz: 10.0    # [Hz] replica → master (commands go at 1 kHz)
  seed: 1
  command_timeout_s: 0.1  # [s] replica watchdog: hold after this much silence
master:                # the master side (other fields: MasterParams defaults)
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
      contact_onset_n: 0.5   # [N] below this |h_e| the replica is not in contact: the box's forces
      contact_full_n: 1.0    # [N] are 2–3 N, so the plane must form at 1 N (with the one-arm 1.5
                             # and 3 N it never forms, the feedback is direct and the set-down
                             # rings: 8.6 mm, 5 N at 1.6 Hz; docs/bimanual.md). Σh_e's noise: 0.1 N
      update_filter_s: 0.05  # [s] low-pass of the model's updates
      forget_distance_m: 0.02  # [m] the plane is dropped this far from its last contact
      normal_filter_s: 0.5   # [s] low-pass of the normal (friction tilts the force)
      model_radius_m: 0.04   # [m] the plane is dropped once the command is this far across it
      friction_limit: 1.0    # tangential feedback ≤ this × normal feedback
      bound_margin_n: 3.0    # [N] force beyond the replica's linear spring taken as sensor bias
teleop:
  duration: 16.0            # [s] simulated: ≥ the last keyframe + a round trip + 1 s + settle_s
  coordinate_s: 1.0         # [s] the console switches coordination and the relative term on
  object_mass: 0.2          # [kg] declared to the two-arm MA (the box's)
  object_body: box          # the scene's body that is carried (for the log and the verdict)
  lift_m: 0.05              # [m] how far the script lifts the handle (for the verdict)
  slip_limit: 0.003         # [m] `held` is false beyond this slip in the hand
  settle_s: 2.0             # [s] the operator is still over the run's last 2 s ...
  ripple_limit_m: 0.002     # [m] ... and so must the object's target be: `stable` is false beyond
  # [time s, x, y, z (intended handle position, device frame, m), grasp 0..1, buttons]
  # buttons: 2 = engage. Up 5 cm, held still 3 s (what is felt is measured there), round in x–y,
  # down, held.
  keyframes:
    - [0.0,  0.0,   0.0,   0.0,   1.0, 0]
    - [0.3,  0.0,   0.0,   0.0,   1.0, 2]
    - [0.35, 0.0,   0.0,   0.0,   1.0, 0]
    - [0.8,  0.0,   0.0,   0.0,   0.5, 0]
    - [2.5,  0.0,   0.0,   0.0,   0.5, 0]
    - [4.0,  0.0,   0.0,   0.05,  0.5, 0]
    - [7.0,  0.0,   0.0,   0.05,  0.5, 0]
    - [8.0,  0.02,  0.0,   0.05,  0.5, 0]
    - [9.0,  0.02,  0.02,  0.05,  0.5, 0]
    - [10.0, 0.0,   0.02,  0.05,  0.5, 0]
    - [11.0, 0.0,   0.0,   0.05,  0.5, 0]
    - [12.5, 0.0,   0.0,   0.0,   0.5, 0]
snapshots:
  times_s: [0.5, 6.0, 9.5]
  width_px: 640
  height_px: 480
  camera:
    lookat: [0.5, 0.0, 0.42]
    distance_m: 1.0
    azimuth_deg: 180.0
    elevation_deg: -15.0
