# The safety envelope of a run (docs/safety_envelope.md): set per patient and scenario by the
# clinician, not a gain. Loaded after gains.yaml in every scenario; a scenario file may write its
# own `safety:` values over these, a user with --config or --set.
safety:
  workspace:                # the box the tool (control site) stays inside; the MA's hard rows
    enabled: false
    min: [0.25, -0.45, 0.25]  # [m] world
    max: [0.85, 0.45, 0.95]   # [m] world
  forbidden_spheres: []     # rows [cx, cy, cz, r] [m] world: the tool never enters them (≤ 8)
  max_tool_speed_m_s: 0.0   # [m/s] the adapted tool's speed; 0: none (the joints' own bounds
                            # allow > 3 m/s; ISO/TS 15066's reduced speed is 0.25)
  max_tool_angular_speed_rad_s: 0.0  # [rad/s] its turning rate; 0: none (the scalpel's operator
                            # turns the blade at 4 rad/s between cuts)
  force_control_reach_m: 0.05  # [m] how far the FC may hold the target from the operator's
                            # command on a force axis (beyond, the command drags it: pull away to
                            # lift). What the patient may move the robot away from the therapist.
  max_contact_force_n: 0.0  # [N] 0: none. Else the FC never asks more, and the IC's force
                            # ceiling is min(Fmax, this), which must lie above K0·x̃0 (10 N)
