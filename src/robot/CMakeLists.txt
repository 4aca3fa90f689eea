fictel_add_module(robot SOURCES mujoco_arm_joints.cpp mujoco_arm_model.cpp mujoco_arm_workspace.cpp
                  mujoco_model_mismatch.cpp mujoco_arm_mount.cpp
                  DEPS fictel_math mujoco::mujoco Eigen3::Eigen)
