# `fictel run scalpel`: the paper's first experiment, teleoperated. Two Pandas: the left arm's hand
# holds a silicone skin pad (E 0.15 MPa, 1 cm thick) down on its tray, the right arm's scalpel cuts
# it (sim/incision_pad.h: 0.17 N per mm of engaged edge, the slit holds the blade sideways, a
# crossed incision weakens the pad; the pad slides on the tray unless held). One haptic device:
# the operator presses the hand onto the pad, opens the grasp, and the console switches the device
# to the scalpel; the hand keeps pressing where it was left. Then 16 cuts: 14 side by side, the
# last two across them. h_e: each arm's joint torques (no F/T sensor, as in the paper). Gains come
# from configs/gains.yaml; this file holds the world, the pad, the link and the plan.
# docs/bimanual.md.
plant:
  model: ../../models/scenes/scalpel.xml  # the two-arm world, the pad, the palm and the blade drawn
  arm_model: ../../models/panda.xml  # the one-arm model each arm's controller uses
  gravity_compensation: true
  friction: true
  model_mismatch:           # each arm's controller model misidentified (per-arm seeds)
    mass: 0.05
    com: 0.05
    seed: 7
  sensors:                  # the Panda's joint sensors: h_e comes from the joint torques
    qd_std: 0.002           # [rad/s]
    tau_std: 0.05           # [Nm]
    tau_offset: [0.3, -0.5, 0.2, 0.4, -0.15, 0.1, -0.08]  # [Nm] τ_J zero error per joint
    ft_force_std: 0.0
    ft_torque_std: 0.0
    ft_force_bias: [0.0, 0.0, 0.0]
    ft_torque_bias: [0.0, 0.0, 0.0]
    seed: 13
start:                      # where the tools start, pointing down (models/scenes/scalpel.xml)
  left: [0.62, 0.05, 0.105] # [m] the hand 5 mm above the pad's far corner
  right: [0.50, -0.03, 0.115]  # [m] the scalpel 15 mm above where the cuts are made
  left_yaw: 0.0             # [rad] about the vertical, from the Panda's home orientation
  right_yaw: 0.0
pad:                        # sim/incision_pad.h
  center: [0.54, 0.0, 0.10] # [m] its top surface's centre (world)
  size_x_m: 0.2
  size_y_m: 0.16
  thickness_m: 0.01
  mass_kg: 0.34             # 20 × 16 × 1 cm of silicone (≈ 1.07 g/cm³)
  modulus_pa: 150000.0      # REFERENCE §6: Ecoflex 00-30 ≈ 0.1 MPa, Dragon Skin 10 ≈ 0.2 MPa
  cut_force_n_m: 170.0      # REFERENCE §6: 0.16–0.19 N per mm of blade
  puncture_force_n: 2.0     # ours: what the tip needs to break the silicone's skin
  blade_angle_rad: 0.785    # the edge at 45° to the surface
  indent_stiffness_n_m: 1000.0
  indent_damping_ns_m: 2.0
  lateral_damping_ns_m2: 2000.0
  steer_length_m: 0.004
  speed_scale_m_s: 0.002
  crossed_strength: 0.3     # an incision leaves 30 % of the pad's resistance where it is crossed
  incision_width_m: 0.001
  floor_stiffness_n_m: 50000.0
  tray_friction: 0.15       # silicone on a smooth, wet tray (ours): it slides unless held
  palm_friction: 1.0        # a rubber palm on silicone
  palm_half_size_m: 0.02    # the hand's palm: 4 × 4 cm
  palm_damping_ns_m: 40.0
  max_cuts: 64
  max_points: 40000
task:
  blade_tip_m: 0.0          # the blade's tip at the tool centre point
  engage_s: 0.3             # [s] the operator engages (driving the hand)
  press_s: 0.8              # [s] presses the hand down ...
  press_duration_s: 1.5     # [s] ... over this long ...
  press_depth_m: 0.024      # [m] ... the handle this far down (the hand ≈ 2 cm into the pad)
  relax_s: 2.6              # [s] opens the grasp (K_H → 0) ...
  switch_s: 3.0             # [s] ... and the console switches the device to the scalpel
  first_cut_s: 3.4          # [s] the first cut's approach starts
  grasp_pressing: 0.5       # the operator's grasp: K_H 0.5 while pressing,
  grasp_cutting: 0.4        # 0.375 while cutting
  approach_height_m: 0.012  # [m] the blade above the pad between cuts
  puncture_depth_m: 0.01    # [m] the operator pushes the blade this deep (command) to get in,
  puncture_hold_s: 0.3      # [s] holds it there,
  cut_depth_m: 0.005        # [m] then cuts at this commanded depth
  cut_speed_m_s: 0.015      # [m/s] drawing the blade
  travel_speed_m_s: 0.05    # [m/s] between cuts
  end_hold_s: 1.0           # [s] the run goes on after the last cut
  # The cuts, pad frame (its top centre at the start): [x0, y0 (m), heading (rad, world: 0 = +x),
  # length (m)]. 14 side by side at −45°, 5 mm apart; the last two at +45°, across them.
  cuts:
    - [-0.0736, -0.0424, -0.7854, 0.030]
    - [-0.0736, -0.0353, -0.7854, 0.040]
    - [-0.0736, -0.0282, -0.7854, 0.050]
    - [-0.0665, -0.0282, -0.7854, 0.040]
    - [-0.0594, -0.0282, -0.7854, 0.030]
    - [-0.0630, -0.0176, -0.7854, 0.050]
    - [-0.0559, -0.0176, -0.7854, 0.040]
    - [-0.0488, -0.0176, -0.7854, 0.030]
    - [-0.0524, -0.0070, -0.7854, 0.050]
    - [-0.0453, -0.0070, -0.7854, 0.040]
    - [-0.0382, -0.0070, -0.7854, 0.030]
    - [-0.0382, 0.0001, -0.7854, 0.040]
    - [-0.0382, 0.0071, -0.7854, 0.050]
    - [-0.0312, 0.0071, -0.7854, 0.040]
    - [-0.0669, -0.0456, 0.7854, 0.060]
    - [-0.0556, -0.0569, 0.7854, 0.060]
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
    method: local-model      # local-model (default, docs/held_contact.md) | direct | tdpa | tank |
                             # tdpa-2port | wave
    source: sensor           # sensor (the replica's measured wrench) | nlpd
    wave_impedance: 40.0     # b [N·s/m], method wave (both sides)
    passivity:               # tdpa / tank: the layer on the handle port (master/passivity_layer.h)
      tank_initial_j: 0.05
      tank_max_j: 0.2
      tank_floor_j: 0.0
      max_damping: 30.0
    local_model:             # contact model anchored at the command the replica followed
      stiffness: 500.0       # k̂ [N/m]: the replica's command stiffness bound (its FIC K0)
      contact_onset_n: 1.5   # [N] below this |h_e| the replica is not in contact
      contact_full_n: 3.0    # [N] a contact this firm creates the surface plane
      update_filter_s: 0.05
      forget_distance_m: 0.02
      normal_filter_s: 0.5
      model_radius_m: 0.04
      friction_limit: 1.0
      bound_margin_n: 3.0
snapshots:                  # from in front of the pad (from above the arms hide it): the cut marks
  times_s: [2.5, 40.0, 88.5]
  width_px: 640
  height_px: 480
  camera:
    lookat: [0.50, -0.03, 0.1]
    distance_m: 0.35
    azimuth_deg: 0.0
    elevation_deg: -35.0
