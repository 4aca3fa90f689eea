# `fictel run contact`: closed-loop bilateral teleoperation in contact (models/scenes/contact.xml).
# A scripted operator makes the engage gesture, half-opens the grasp (K_H ≈ 0.5), presses the tool
# onto a stiff table top, lifts, moves over and presses into a soft block; the contact force comes
# back to the handle through the delayed feedback link. Same link section as free-space.yaml.
plant:
  model: models/scenes/contact.xml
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
  duration: 18.0       # [s] simulated; ≥ last keyframe + 2·delay + 3 s for the energy ratio
  # [time s, x, y, z (intended handle position, device frame, m), grasp 0..1, buttons]
  # buttons: 2 = engage. Stiff table top 2 cm under the tool at y < 0, soft block top 1 cm under
  # it at y > 0 (translation scale 1): the operator presses 3 cm into each, then lets go up.
  keyframes:
    - [0.0,  0.0,    0.0,    0.0,   1.0, 0]
    - [0.3,  0.0,    0.0,    0.0,   1.0, 2]
    - [0.35, 0.0,    0.0,    0.0,   1.0, 0]
    - [0.8,  0.0,    0.0,    0.0,   0.5, 0]
    - [1.5,  0.0,    0.0,    0.0,   0.5, 0]
    - [2.5,  0.0,   -0.035,  0.0,   0.5, 0]
    - [4.0,  0.0,   -0.035, -0.05,  0.5, 0]
    - [6.0,  0.0,   -0.035, -0.05,  0.5, 0]
    - [7.0,  0.0,   -0.035,  0.0,   0.5, 0]
    - [8.0,  0.0,    0.035,  0.0,   0.5, 0]
    - [9.5,  0.0,    0.035, -0.04,  0.5, 0]
    - [11.5, 0.0,    0.035, -0.04,  0.5, 0]
    - [12.5, 0.0,    0.0,    0.0,   0.5, 0]
