# `fictel run rehab`: occupational therapy through the robot (the paper's rehabilitation
# experiment). A patient's forearm (1.6 kg) is strapped into a brace on the right arm's tool
# (models/scenes/rehab.xml, sim/braced_forearm.h) and traces a wiping exercise in the horizontal
# plane; a therapist at the master, 0.1 s away, takes part in three phases (docs/rehab.md):
#   patient_leads      the FC is on in the plane with h_d = 0: the robot is an admittance and the
#                      patient drives it, the therapist's handle still
#   therapist_assists  the FC is off (impedance): the patient only manages 40 % of the range and
#                      the therapist guides the full exercise through the teleoperated FIC
#   therapist_perturbs the patient moves on their own again and the therapist pushes across the
#                      motion, leaning until the handle pushes back with the felt force they aim at
# The gains are configs/gains.yaml, unchanged; only the operator, the patient and the envelope
# are this scenario's.
plant:
  model: ../../models/scenes/rehab.xml  # relative to this file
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
  times_s: [12.0, 40.0, 58.0]
  width_px: 640
  height_px: 480
  camera:
    lookat: [0.5, 0.0, 0.45]  # [m] world
    distance_m: 1.3
    azimuth_deg: 150.0
    elevation_deg: -20.0
link:
  delay_s: 0.1         # [s] one way, each direction
  jitter_s: 0.002      # [s] uniform bound (capped at delay_s)
  loss: 0.0            # probability per datagram, each direction
  feedback_hz: 10.0    # [Hz] replica → master (commands go at 1 kHz)
  seed: 1
  command_timeout_s: 0.1  # [s] replica watchdog: hold after this much silence
master:                # the master side (other fields: MasterParams defaults)
  operator:
    require_deadman: false   # true: teleoperate only while button 8 (the deadman) is held
  mapping:
    translation_scale: 1.5   # handle displacement → replica displacement: the exercise (and a
                             # push across it) spans more than the Sigma.7's 7.5 cm radius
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
safety:
  force_control_reach_m: 0.15  # [m] the patient may take the tool this far from the therapist's
                               # command while the FC is on (the exercise spans 12 cm)
patient:
  forearm:
    body: forearm       # models/scenes/rehab.xml: three slides, 1.6 kg
    brace_site: brace
    support: 0.9        # the patient carries 90 % of the forearm's weight (1.6 N hang on the brace)
    stiffness: 500.0    # [N/m] the patient's arm endpoint stiffness toward their intended motion
                        # (300 relaxed … 1500 co-contracted, Burdet et al. 2001)
    damping: 15.0       # [N·s/m]
    max_force_n: 60.0   # [N] the patient's strength
  brace:
    stiffness: 2000.0   # [N/m] straps and soft tissue
    damping: 20.0       # [N·s/m]
  exercise:             # the patient's intended motion, world frame (exercise_motion.h)
    amplitude: [0.02, 0.06, 0.0]  # [m] an ellipse 4 cm deep (x) and 12 cm wide (y)
    period_s: 4.5       # [s] peak speed ≈ 8.5 cm/s
    start_s: 4.0
    effort:             # [t s, share of the range the patient performs]
      - [0.0, 0.0]
      - [4.0, 0.0]
      - [6.0, 1.0]
      - [28.0, 1.0]
      - [30.0, 0.3]
      - [52.0, 0.3]
      - [54.0, 1.0]
      - [76.0, 1.0]
      - [78.0, 0.0]
teleop:
  duration: 84.0       # [s] the patient rests from 78 s: the end window is at rest
  phases:
    names: [patient_leads, therapist_assists, therapist_perturbs]
    spans: [[6.0, 28.0], [31.0, 52.0], [55.0, 76.0]]
  # The pedal: the FC on in x and y with h_d = 0 while the patient leads, then off.
  force_control:
    - [3.0,  1, 3, 0.0, 0.0, 0.0]
    - [28.0, 0, 0, 0.0, 0.0, 0.0]
  # The therapist guides the full exercise in the assist phase (device frame: the replica's range
  # over master.mapping.translation_scale), 0.7 s ahead of the patient: the therapist leads.
  guidance:
    amplitude: [0.0133, 0.04, 0.0]
    period_s: 4.5
    start_s: 3.3
    effort:
      - [0.0, 0.0]
      - [29.0, 0.0]
      - [31.0, 1.0]
      - [52.0, 1.0]
      - [53.0, 0.0]
  operator:            # the therapist reacts (sim/reactive_operator.h)
    enabled: true
    reaction_time_s: 0.2
    bandwidth_hz: 1.5
    force_gain: 0.01   # [m/(N·s)]
    max_offset_m: 0.12
    max_lean_speed_m_s: 0.1  # [m/s] a push can be quick
    release_s: 0.5
    max_grip: 4.0      # 300 → 1200 N/m when the handle moves on its own
    grip_onset_speed: 0.05
    grip_rise_s: 0.1
    grip_relax_s: 1.0
  # Perturbations: rows [t s, on, n_x, n_y, n_z (device frame), felt force N], each held until
  # the next: pushes across the exercise, alternating sides, aiming to feel 6 N (at K_H 0.25:
  # ≈ 24 N on the patient, under the Sigma.7's 12 N).
  force_goals:
    - [56.0, 1,  1.0, 0.0, 0.0, 6.0]
    - [59.0, 0,  0.0, 0.0, 1.0, 0.0]
    - [62.0, 1, -1.0, 0.0, 0.0, 6.0]
    - [65.0, 0,  0.0, 0.0, 1.0, 0.0]
    - [68.0, 1,  1.0, 0.0, 0.0, 6.0]
    - [71.0, 0,  0.0, 0.0, 1.0, 0.0]
    - [73.0, 1, -1.0, 0.0, 0.0, 6.0]
    - [76.0, 0,  0.0, 0.0, 1.0, 0.0]
  # [time s, x, y, z (handle position, device frame, m), grasp 0..1, buttons]: engage, half-open
  # the grasp (K_H 0.5), open it further before perturbing (K_H 0.25: push harder than one feels);
  # otherwise the therapist's hand holds still (the guidance and the leaning add to it).
  keyframes:
    - [0.0,  0.0, 0.0, 0.0, 1.0, 0]
    - [0.3,  0.0, 0.0, 0.0, 1.0, 2]
    - [0.35, 0.0, 0.0, 0.0, 1.0, 0]
    - [0.8,  0.0, 0.0, 0.0, 0.5, 0]
    - [53.0, 0.0, 0.0, 0.0, 0.5, 0]
    - [54.0, 0.0, 0.0, 0.0, 0.3, 0]
