fictel_add_module(sim
                  SOURCES arm_plant.cpp joint_friction.cpp recorder.cpp haptic_device_sim.cpp
                          operator_hand.cpp reactive_operator.cpp exercise_motion.cpp
                          braced_forearm.cpp gel_phantom.cpp bmode_image.cpp tactile_dome.cpp
                          chip_between_domes.cpp held_chip.cpp incision_pad.cpp cut_pad_scene.cpp
                          offscreen_renderer.cpp
                  DEPS fictel_robot mujoco::mujoco OpenGL::EGL Eigen3::Eigen)
