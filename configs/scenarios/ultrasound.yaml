# `fictel run ultrasound`: a remote ultrasound scan (the paper's third experiment). A probe in a
# vice on the right arm's tool (0.25 kg) over a gelatin phantom of three layers, stiffer as the
# water is halved and cut to a third, with two stiffer inclusions (models/scenes/ultrasound.xml,
# sim/gel_phantom.h). The sonographer, 0.1 s away with 10 Hz feedback, leans the probe onto the gel
# until they feel 5 N (K_H 0.5: ≈ 10 N on the gel), holds, scans a 10 cm line across both
# inclusions and back, and lifts. summary.json: contact_fraction, force_rms_error_n, max_force_n
# over the scan; bmode_*.png: the synthetic B-mode image under the probe at chosen instants
# (docs/ultrasound.md). The gains are configs/gains.yaml, unchanged.
plant:
  model: ../../models/scenes/ultrasound.xml  # relative to this file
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
  times_s: [7.0, 15.0, 31.0]
  width_px: 640
  height_px: 480
  camera:
    lookat: [0.5, 0.0, 0.45]  # [m] world
    distance_m: 1.3
    azimuth_deg: 150.0
    elevation_deg: -20.0
link:
  delay_s: 0.1         # [s] one way, each direction (the issue's default)
  jitter_s: 0.002      # [s] uniform bound (capped at delay_s)
  loss: 0.0            # probability per datagram, each direction
  feedback_hz: 10.0    # [Hz] replica → master (commands go at 1 kHz)
  seed: 1
  command_timeout_s: 0.1  # [s] replica watchdog: hold after this much silence
master:                # the master side (other fields: MasterParams defaults)
  operator:
    require_deadman: false   # true: teleoperate only while button 8 (the deadman) is held
  mapping:
    translation_scale: 1.5   # handle displacement → replica displacement: the probe's reach
                             # down and along the scan exceeds the Sigma.7's 7.5 cm radius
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
tool:                  # the probe and its vice, declared to the IC's load compensation
  payload_mass: 0.25   # [kg] = phantom.probe.mass_kg
  payload_com: [0.0, 0.0, 0.0534]  # [m] flange frame: 5 cm above the probe face (ee at 0.1034)
safety:
  max_contact_force_n: 35.0  # [N] the clinical ceiling of abdominal scans (REFERENCE §6): the
                             # IC's force ceiling and the FC's limit
phantom:
  top_center: [0.554, 0.0, 0.49]  # [m] world: the block's top face, 2.4 cm under the probe
  half_x_m: 0.1
  half_y_m: 0.12
  # Rows [thickness m, Young's modulus Pa, viscosity Pa·s], top to bottom. Gelatin, E = 3G
  # (REFERENCE §6): 3 % (1x water) G 2.0 kPa; 6 % (1/2 water) G 8.1 kPa; 9 % (1/3 water) G ≈ 18 kPa,
  # extrapolated as G ∝ c² from the 3–7 % figures. Voigt viscosity 0.8 Pa·s.
  layers:
    - [0.02, 6.0e3, 0.8]
    - [0.02, 24.3e3, 0.8]
    - [0.02, 54.0e3, 0.8]
  # Rows [x, y, z (world, m), radius m, Young's modulus Pa]: fruit-like inclusions.
  inclusions:
    - [0.554, 0.035, 0.46, 0.008, 1.5e5]
    - [0.554, -0.04, 0.48, 0.006, 1.0e5]
  probe:
    length_m: 0.04      # the linear array, along world x (the image's width)
    width_m: 0.01       # along the scan (world y)
    mass_kg: 0.25       # probe and vice
    com_height_m: 0.05  # above the face
  spread_m: 0.02        # the gel spreads the probe's load over its footprint + this
  friction: 0.1         # ultrasound gel
  slip_speed_m_s: 0.005
ultrasound:
  target_force_n: 10.0  # what the sonographer means to press with (5 N felt at K_H 0.5)
  contact_threshold_n: 1.0  # a probe force above this counts as contact
  bmode:
    times_s: [2.0, 7.0, 15.0, 24.0, 31.0]  # before contact, holding, over each inclusion
    width_px: 256
    height_px: 320
    depth_m: 0.07
    frequency_mhz: 7.5
    attenuation_db_cm_mhz: 0.5
    tgc: 0.8
    dynamic_range_db: 45.0
    couple_force_n: 0.5
    seed: 7
teleop:
  duration: 50.0
  phases:
    names: [approach, scan]
    spans: [[2.5, 8.0], [8.0, 40.0]]
  force_control: []
  operator:            # the sonographer reacts (sim/reactive_operator.h)
    enabled: true
    reaction_time_s: 0.2
    bandwidth_hz: 1.5
    force_gain: 0.01
    max_offset_m: 0.08
    max_lean_speed_m_s: 0.02  # [m/s] onto tissue a hand goes slowly
    release_s: 0.5
    max_grip: 4.0
    grip_onset_speed: 0.05
    grip_rise_s: 0.1
    grip_relax_s: 1.0
  # Rows [t s, on, n_x, n_y, n_z (device frame), felt force N]: lean down until 5 N is felt.
  force_goals:
    - [2.5, 1, 0.0, 0.0, -1.0, 5.0]
    - [41.0, 0, 0.0, 0.0, 1.0, 0.0]
  # [time s, x, y, z (handle, device frame, m), grasp 0..1, buttons]: engage, half-open the grasp
  # (K_H 0.5), come down 2 cm (replica: ×1.5), then scan y 0 → +5 cm → −5 cm → 0 on the replica
  # (≈ 6 mm/s), lift.
  keyframes:
    - [0.0,  0.0,  0.0,    0.0,   1.0, 0]
    - [0.3,  0.0,  0.0,    0.0,   1.0, 2]
    - [0.35, 0.0,  0.0,    0.0,   1.0, 0]
    - [0.8,  0.0,  0.0,    0.0,   0.5, 0]
    - [1.0,  0.0,  0.0,    0.0,   0.5, 0]
    - [2.5,  0.0,  0.0,   -0.013, 0.5, 0]
    - [8.0,  0.0,  0.0,   -0.013, 0.5, 0]
    - [16.0, 0.0,  0.033, -0.013, 0.5, 0]
    - [32.0, 0.0, -0.033, -0.013, 0.5, 0]
    - [40.0, 0.0,  0.0,   -0.013, 0.5, 0]
    - [42.0, 0.0,  0.0,   -0.013, 0.5, 0]
    - [43.5, 0.0,  0.0,    0.013, 0.5, 0]
