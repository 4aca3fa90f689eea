# `fictel run bimanual-lift`: two Pandas squeeze a 0.2 kg box between their hands, lift it 5 cm off
# its pedestal, carry it round a 3 cm circle turning it ±0.1 rad, set it down and let go
# (docs/bimanual.md). Gains come from configs/gains.yaml (sections interaction, motion_adaptation,
# bimanual); this file holds the world, the object and the script.
plant:
  model: ../../models/scenes/bimanual_box.xml  # the two-arm world with the box (relative to here)
  arm_model: ../../models/panda.xml  # the one-arm model each arm's controller uses (same tool)
  gravity_compensation: true
  friction: true
  model_mismatch:           # each arm's controller model misidentified (per-arm seeds)
    mass: 0.05
    com: 0.05
    seed: 3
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
lift:
  object_body: box          # the scene's body that is carried (for the log and the verdict)
  mass: 0.2                 # [kg] declared to the MA
  engage_s: 0.3             # [s] coordination and the relative term switch on
  lift_s: 1.5               # [s] the lift starts (the squeeze has faded in)
  height: 0.05              # [m]
  move_s: 1.0               # [s] each lift and set-down
  circle_radius: 0.03       # [m]
  circle_hz: 0.25
  turn: 0.1                 # [rad] about z while circling (±0.2: the box turns in the line
                            # contacts of the fingers and slips 6 mm, docs/bimanual.md)
  carry_s: 4.0              # [s]
  release_hold_s: 1.0       # [s] set down, still held, before letting go
  duration: 11.0            # [s] simulated
  slip_limit: 0.003         # [m] `held` is false beyond this slip in the hand
snapshots:
  times_s: [0.2, 3.0, 5.0]
  width_px: 640
  height_px: 480
  camera:
    lookat: [0.5, 0.0, 0.42]
    distance_m: 1.0
    azimuth_deg: 180.0
    elevation_deg: -15.0
