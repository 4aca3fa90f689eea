# `fictel run chip`: the paper's fourth experiment, teleoperated: one haptic device drives two
# Pandas with soft tactile domes through the link. The console switches the left arm's FC on (its
# dome closes onto a potato chip — 1.5 g, breaks above 2 N of squeeze — that someone's fingers
# hold), then the right's; then coordination, with the squeeze closed on the domes' readings; the
# fingers let go; the user pushes the chip and the pair yields (admittance on the domes' readings);
# the operator carries it round a loop (impedance), feeling the domes. docs/bimanual.md. Gains
# come from configs/gains.yaml; this file holds the world, the chip, the domes, the link and the
# script.
plant:
  model: ../../models/scenes/bimanual_chip.xml  # the two-arm world, the chip and the domes drawn
  arm_model: ../../models/panda.xml  # the one-arm model each arm's controller uses (same tool)
  gravity_compensation: true
  friction: true
  model_mismatch:           # each arm's controller model misidentified (per-arm seeds)
    mass: 0.05
    com: 0.05
    seed: 5
  sensors:                  # the Panda's joint sensors, as in the other scenarios
    qd_std: 0.002           # [rad/s]
    tau_std: 0.05           # [Nm]
    tau_offset: [0.3, -0.5, 0.2, 0.4, -0.15, 0.1, -0.08]  # [Nm] τ_J zero error per joint
    ft_force_std: 0.0       # no F/T sensor on these arms: the domes are the force sensors
    ft_torque_std: 0.0
    ft_force_bias: [0.0, 0.0, 0.0]
    ft_torque_bias: [0.0, 0.0, 0.0]
    seed: 11
grasp:                      # where the hands start: facing each other across the chip
  center: [0.5, 0.0, 0.4]   # [m] the chip's centre (models/scenes/bimanual_chip.xml)
  half_width: 0.025         # [m] each dome's centre this far from it: 4 mm clear of the chip
  contact:                  # the domes on the chip: what the coordinated MA assumes
    squeeze_force: 1.0      # [N] each dome aims for (the chip breaks at 2)
    friction: 0.5           # μ the MA plans with (the skin's is 1)
    torsion_friction: 0.002 # [m]
    cop_x: 0.003            # [m] a dome's contact patch
    cop_y: 0.003
    min_normal_force: 0.0
    max_normal_force: 1.5   # [N] never plan a harder squeeze
chip:                       # sim/chip_between_domes.h
  mass_kg: 0.0015           # REFERENCE §6: 1–2 g
  half_thickness_m: 0.001
  radius_m: 0.025
  break_force_n: 2.0        # REFERENCE §6: 1.6–2.4 N
  normal: [0.0, 1.0, 0.0]   # its faces look at the hands
  holder_stiffness_n_m: 300.0  # someone's fingers hold it until release_holder_s
  holder_damping_ns_m: 1.0
  holder_max_force_n: 1.0
  substeps: 10
tactile:                    # both domes (sim/tactile_dome.h): a TacTip-like sensor
  radius_m: 0.02
  modulus_pa: 40000.0       # ≈ 0.7 N at 2 mm, 2 N at 4 mm
  damping_s_m: 1.0
  friction: 1.0
  shear_stiffness_n_m: 800.0
  shear_damping_ns_m: 0.2
  offset_m: 0.0             # the dome's centre at the tool centre point
  frame_rate_hz: 60.0       # the camera's
  depth_noise_m: 2.0e-5     # [m] pin tracking
  shear_noise_m: 2.0e-5
  scale_error: 0.0          # replaced per dome by task.left_scale_error, right_scale_error
  seed: 21                  # the readings' noise (the right dome draws from seed + 1)
task:
  left_scale_error: 0.04    # each dome's calibration error: the left reads 4 % high,
  right_scale_error: -0.03  # the right 3 % low
  left_contact_s: 0.5       # [s] the console switches the left arm's FC on: its dome closes in,
  right_contact_s: 2.0      # [s] then the right's
  contact_force_n: 0.3      # [N] each FC presses its dome onto the chip this hard
  engage_s: 4.0             # [s] coordination and the relative term on (the FCs off)
  release_holder_s: 5.0     # [s] the fingers let go: the domes alone hold the chip
  push_s: 6.0               # [s] the user pushes the chip ...
  push_duration_s: 4.0      # [s] ... this long (a smooth bump)
  push_force: [0.3, 0.0, 0.15]  # [N] at its peak
  squeeze_control: true     # the squeeze closed on the domes' readings (off: planned wrench alone)
  squeeze_n: 1.0            # [N] the squeeze it holds (half the chip's strength)
  admittance: true          # the pair yields to the push (off: the impedance alone resists it)
  admittance_settle_s: 1.0  # [s] the admittance stays on this long after the push
  carry_s: 11.5             # [s] the operator carries the chip (teleop.keyframes) from here ...
  carry_end_s: 19.5         # [s] ... to here (the window of carry_tracking_rms_mm)
  duration: 21.0            # [s] simulated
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
      contact_onset_n: 1.5   # [N] below this |h_e| the replica is not in contact
      contact_full_n: 3.0    # [N] a contact this firm creates the surface plane
      update_filter_s: 0.05  # [s] low-pass of the model's updates
      forget_distance_m: 0.02  # [m] the plane is dropped this far from its last contact
      normal_filter_s: 0.5   # [s] low-pass of the normal (friction tilts the force)
      model_radius_m: 0.04   # [m] the plane is dropped once the command is this far across it
      friction_limit: 1.0    # tangential feedback ≤ this × normal feedback
      bound_margin_n: 3.0    # [N] force beyond the replica's linear spring taken as sensor bias
teleop:                    # the operator: engages, half-opens the grasp (K_H 0.5), holds still,
  # carries the chip twice round a loop (±3 cm in x, 2 cm up, 4 s), holds still.
  # [time s, x, y, z (intended handle position, device frame, m), grasp 0..1, buttons 2 = engage]
  keyframes:
    - [0.0,  0.0,   0.0,   0.0,   1.0, 0]
    - [0.3,  0.0,   0.0,   0.0,   1.0, 2]
    - [0.35, 0.0,   0.0,   0.0,   1.0, 0]
    - [0.8,  0.0,   0.0,   0.0,   0.5, 0]
    - [11.5, 0.0,   0.0,   0.0,   0.5, 0]
    - [12.0, 0.0212, 0.0, 0.0029, 0.5, 0]
    - [12.5, 0.0300, 0.0, 0.0100, 0.5, 0]
    - [13.0, 0.0212, 0.0, 0.0171, 0.5, 0]
    - [13.5, 0.0000, 0.0, 0.0200, 0.5, 0]
    - [14.0, -0.0212, 0.0, 0.0171, 0.5, 0]
    - [14.5, -0.0300, 0.0, 0.0100, 0.5, 0]
    - [15.0, -0.0212, 0.0, 0.0029, 0.5, 0]
    - [15.5, -0.0000, 0.0, 0.0000, 0.5, 0]
    - [16.0, 0.0212, 0.0, 0.0029, 0.5, 0]
    - [16.5, 0.0300, 0.0, 0.0100, 0.5, 0]
    - [17.0, 0.0212, 0.0, 0.0171, 0.5, 0]
    - [17.5, 0.0000, 0.0, 0.0200, 0.5, 0]
    - [18.0, -0.0212, 0.0, 0.0171, 0.5, 0]
    - [18.5, -0.0300, 0.0, 0.0100, 0.5, 0]
    - [19.0, -0.0212, 0.0, 0.0029, 0.5, 0]
    - [19.5, -0.0000, 0.0, 0.0000, 0.5, 0]
    - [21.0, 0.0,   0.0,   0.0,   0.5, 0]
snapshots:
  times_s: [1.0, 3.0, 8.0, 14.0]
  width_px: 640
  height_px: 480
  camera:
    lookat: [0.5, 0.0, 0.4]
    distance_m: 0.35
    azimuth_deg: 125.0        # obliquely: the chip's face shows between the domes
    elevation_deg: -15.0
