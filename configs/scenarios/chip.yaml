# `fictel run chip`: two Pandas with soft tactile domes hold a potato chip (1.5 g, breaks above
# 2 N of squeeze) between them, as in the paper's fourth experiment: the left dome touches it
# first, then the right; the hands hold it coordinated while someone's fingers let go of it; the
# user pushes the chip and the pair yields (admittance on the domes' readings); then the pair
# carries it (impedance). docs/bimanual.md. Gains come from configs/gains.yaml; this file holds the
# world, the chip, the domes and the script.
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
  half_width: 0.035         # [m] each dome's centre this far from it: 14 mm clear of the chip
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
  left_approach_s: 0.5      # [s] the left dome sets off first,
  right_approach_s: 2.0     # [s] then the right
  approach_move_s: 1.0      # [s] each approach takes this
  press_m: 0.003            # [m] each target this far past the chip's face
  engage_s: 3.5             # [s] coordination and the relative term on
  release_holder_s: 4.5     # [s] the fingers let go: the domes alone hold the chip
  push_s: 5.5               # [s] the user pushes the chip ...
  push_duration_s: 4.0      # [s] ... this long (a smooth bump)
  push_force: [0.3, 0.0, 0.15]  # [N] at its peak
  squeeze_control: true     # the squeeze closed on the domes' readings (off: planned wrench alone)
  squeeze_n: 1.0            # [N] the squeeze it holds (half the chip's strength)
  admittance: true          # the pair yields to the push (off: the impedance alone resists it)
  admittance_settle_s: 1.0  # [s] the admittance stays on this long after the push
  carry_s: 11.5             # [s] the pair carries the chip ...
  carry_period_s: 4.0       # [s] ... round a loop in x–z this long
  carry_amplitude: [0.03, 0.0, 0.02]  # [m]
  carry_loops: 2
  duration: 21.0            # [s] simulated
snapshots:
  times_s: [1.0, 3.0, 8.0, 14.0]
  width_px: 640
  height_px: 480
  camera:
    lookat: [0.5, 0.0, 0.4]
    distance_m: 0.35
    azimuth_deg: 125.0        # obliquely: the chip's face shows between the domes
    elevation_deg: -15.0
