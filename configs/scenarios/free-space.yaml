# `fictel run free-space`: closed-loop bilateral teleoperation in free space. A scripted operator
# makes the engage gesture (grasp closed, engage button pressed and released), half-opens the grasp
# (K_H ≈ 0.5) and moves the handle a few cm; the replica Panda follows through a delayed, jittery,
# lossy link. Sweep the link with --set link.delay_s=0.5 --set link.feedback_hz=10 ...
plant:
  model: models/panda.xml
  initial_q: [0.0, 0.0, 0.0, -1.5707963, 0.0, 1.5707963, 0.7853982]  # [rad] home
  gravity_compensation: true
  friction: true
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
teleop:
  duration: 16.0       # [s] simulated; ≥ last keyframe + 2·delay + 3 s for the energy ratio
  # [time s, x, y, z (intended handle position, device frame, m), grasp 0..1, buttons]
  # buttons: 2 = engage. The handle stays inside the 6 cm boundary onset of the device.
  keyframes:
    - [0.0,  0.0,   0.0,   0.0,   1.0, 0]
    - [0.3,  0.0,   0.0,   0.0,   1.0, 2]
    - [0.35, 0.0,   0.0,   0.0,   1.0, 0]
    - [0.8,  0.0,   0.0,   0.0,   0.5, 0]
    - [1.5,  0.0,   0.0,   0.0,   0.5, 0]
    - [3.5,  0.04,  0.0,   0.0,   0.5, 0]
    - [5.5,  0.03,  0.03,  0.0,   0.5, 0]
    - [7.5,  0.0,   0.03, -0.03,  0.5, 0]
    - [9.5, -0.03,  0.0,   0.02,  0.5, 0]
    - [11.0, 0.0,   0.0,   0.0,   0.5, 0]
