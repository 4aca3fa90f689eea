fictel_add_module(sim SOURCES arm_plant.cpp joint_friction.cpp recorder.cpp
                  DEPS fictel_robot mujoco::mujoco Eigen3::Eigen)
