# fictel controller gains: ONE set for every scenario, as in the paper. Scenarios change tools,
# environments and modes, never these values. Units are SI: m, rad, N, Nm, s.
interaction:
  control_site: ee          # frame the Cartesian controller acts on (tool centre point)
  flange_site: flange       # frame payloads are declared in
  switch_ramp_s: 0.5        # [s] a term switched on/off online is ramped over this time
  nlpd:                     # FIC spring + linear damping, always on
    linear:
      stiffness: 500.0      # K0 [N/m]
      linear_limit: 0.02    # x̃0 [m]: linear region
      saturation: 0.06      # x̃b [m]: force saturates from here on
      max_force: 50.0       # Fmax [N]: above the 30-40 N the scenarios meet
    angular:
      stiffness: 30.0       # K0 [Nm/rad]
      linear_limit: 0.1     # θ0 [rad]
      saturation: 0.4       # θb [rad]
      max_force: 6.0        # τmax [Nm]: half the wrist motors' 12 Nm
    linear_damping: 40.0    # [Ns/m]
    angular_damping: 1.5    # [Nms/rad]
    # The FIC enters convergence when the error shrinks faster than this, and leaves it below half
    # of it. Above the velocity jitter a force change causes in one tick (ΔF·T/m), so the phase
    # does not chatter while the arm is held against a load.
    rate_deadband_linear: 0.03    # [m/s]
    rate_deadband_angular: 0.05   # [rad/s]
  load_compensation:        # feed-forward gravity of the declared payload/tool
    enabled: true
    include_arm: false      # the Panda firmware already compensates the arm's own weight
    payload_mass: 0.0       # [kg]
    payload_com: [0.0, 0.0, 0.05]  # [m] in the flange frame
  postural:                 # joint-space PD in the null space of the Cartesian task
    enabled: true
    stiffness: [20.0, 20.0, 20.0, 20.0, 5.0, 5.0, 2.0]   # [Nm/rad]
    damping: [2.0, 2.0, 2.0, 2.0, 0.5, 0.5, 0.2]         # [Nms/rad]
  dynamics_compensation:    # Coriolis/centrifugal feed-forward C(q, q̇)q̇
    enabled: true
  speed_guard:              # always on: joint damping that grows as |q̇| nears q̇_max (passive)
    onset_ratio: 0.4        # |q̇|/q̇_max where it starts
    full_ratio: 0.85        # |q̇|/q̇_max where it reaches the joint's torque limit
  limit_guard:              # always on: a stiff spring + damper in the last `zone` before a joint limit
    zone: 0.05              # [rad] (the MA keeps its targets this far inside)
    damping: [20.0, 20.0, 20.0, 20.0, 5.0, 5.0, 5.0]  # [Nms/rad] toward the limit, at the limit
  torque:
    max: [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0]  # [Nm] datasheet limits
    rate_max: 950.0         # [Nm/s]: 5 % under the robot's 1000 Nm/s reflex

wrench_observer:            # h_e from the joint torques (momentum observer, replica/momentum_observer.h)
  gain: 60.0                # K_O [1/s]: the observer's first-order pole
  filter_gain: 60.0         # K_F [1/s]: low-pass on its residual (q̇ noise); together −3 dB at 6.1 Hz
  tare_window_s: 0.2        # [s] a tare averages the estimate at rest over this window
  jacobian_damping: 0.005   # λ of h_e = (J Jᵀ + λ²I)⁻¹ J τ_ext at interaction.control_site

force_control:              # FC: admittance on the wrench error before the MA (replica/force_control.h)
  mass_kg: 1.0              # M [kg]: virtual mass
  damping_ns_m: 100.0       # D [N·s/m]: in contact the force settles in ≈ D/k (0.2 s on a stiff face)
  max_force_n: 40.0         # [N] per axis: h_d is clipped to this (the clinician's contact limit)
  max_speed_m_s: 0.1        # [m/s] the offset's rate
  release_time_s: 0.3       # [s] an axis leaving the FC returns its offset over this time
  release_speed_m_s: 0.02   # [m/s] and at most this fast: under the IC's rate deadband (0.03),
                            # so the FIC eases off along its profile (no contact lost)
  contact_bandwidth_rad_s: 5.0  # ω_c [rad/s]: D is raised to k̂_s/ω_c where the series stiffness
                            # exceeds D·ω_c (the IC profile steepens past 10 N): the force loop
                            # stays at ω_c, well under the wrench estimate's 40 rad/s
  yield_window_s: 0.2       # [s] memory of ρ̂, how far the tool yields as the target moves (soft
                            # surfaces: k̂_s = k̄·(1 − ρ̂), so the loop keeps ω_c on gel too)
  max_yield: 0.95           # ρ̂ ≤ this: k̂_s never below 5 % of the IC spring's

motion_adaptation:          # motion adaptation (MA): one SEIKO-style QP per 1 kHz tick
  enabled: true
  position_weight: 1000.0   # pose task, linear rows [1/m²]
  rotation_weight: 100.0    # pose task, angular rows [1/rad²]
  position_clamp: 0.01      # [m] largest position error handed to one QP
  rotation_clamp: 0.01      # [rad] largest rotation error handed to one QP
  posture_weight: 2.5       # Δq ≈ clamp(q_posture − q, ±posture_clamp)
  posture_clamp: 0.1        # [rad]
  step_weight: 10.0         # ‖Δq‖²: Levenberg–Marquardt damping of singular directions
  torque_weight: 1.0e-4     # ‖τ_static‖² [1/Nm²]
  null_space_damping: 0.1   # posture/torque terms act in the damped null space of the pose task
  reference_radius_position: 0.03  # [m] target re-projected into this sphere (anti-wind-up)
  reference_radius_rotation: 0.2   # [rad]
  joint_limit_fraction: 0.1 # a step covers at most this fraction of the distance to a limit
  joint_limit_margin: 0.05  # [rad] adapted joints stay this far inside the limits
  velocity_factor: 0.9      # |Δq| ≤ dt·q̇_max·factor
  torque_factor: 0.9        # |static torque| ≤ τ_max·factor

bimanual:                   # two arms (docs/bimanual.md): the coordinated MA and the relative term
  wrench_ramp_s: 0.5        # [s] the hands' planned wrenches fade in and out over this
  coordination:             # one QP over both arms and both hands' wrenches (the weights, rates)
    squeeze_weight: 10.0    # ‖w_h − [f_sq·n_h; 0]‖² [1/N²]: the least wrench beyond the squeeze
    wrench_change_weight: 10.0  # ‖Δw‖²: the planned wrenches change smoothly
    wrench_rate_force: 100.0    # [N/s] |Δf| ≤ dt·this, per axis
    wrench_rate_moment: 10.0    # [Nm/s]
    closure_clamp_position: 0.002  # [m] largest grasp-closure error one QP corrects
    closure_clamp_rotation: 0.01   # [rad]
  relative:                 # NLPD on the right hand's pose in the left's frame (squeezes, never
    switch_ramp_s: 0.5      # carries); [s] its on/off ramp
    linear:
      stiffness: 1000.0     # K0 [N/m]: twice the arms' own
      linear_limit: 0.01    # [m]
      saturation: 0.03      # [m]
      max_force: 20.0       # [N]: soft enough not to crush what the hands hold on its own
    angular:
      stiffness: 20.0       # [Nm/rad]
      linear_limit: 0.05    # [rad]
      saturation: 0.2       # [rad]
      max_force: 2.0        # [Nm]
    linear_damping: 10.0    # [Ns/m]
    angular_damping: 0.5    # [Nms/rad]
    rate_deadband_linear: 0.03    # [m/s] as the IC's
    rate_deadband_angular: 0.05   # [rad/s]
squeeze_control:            # the grasp's squeeze closed on the hands' force sensors (replica/squeeze_control.h)
  damping_ns_m: 100.0       # D [N·s/m]: D·ḋ = f_d − f̂; on soft domes (≈ 300 N/m) a 3 rad/s loop
  max_force_n: 10.0         # [N] the desired squeeze is clipped to this
  max_rate_m_s: 0.005       # [m/s] the hands close at most this fast
  max_closing_m: 0.01       # [m] and at most this far from where the grasp was taken
  release_time_s: 0.5       # [s] off: back to the grasp as taken
