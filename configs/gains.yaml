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
  torque:
    max: [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0]  # [Nm] datasheet limits
    rate_max: 950.0         # [Nm/s]: 5 % under the robot's 1000 Nm/s reflex
