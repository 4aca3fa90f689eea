# Debian bookworm's mujocoTargets.cmake lists /usr/include/libqhull_r/ (a libqhull-dev path MuJoCo's
# public headers never include); CMake refuses imported targets with missing include directories.
# Drop the directories that do not exist so the build does not need libqhull-dev.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_existing_includes "")
foreach(dir IN LISTS _mujoco_includes)
  if(EXISTS "${dir}")
    list(APPEND _mujoco_existing_includes "${dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
                                                "${_mujoco_existing_includes}")

fictel_add_module(robot SOURCES mujoco_arm_joints.cpp mujoco_arm_model.cpp
                  DEPS fictel_math mujoco::mujoco Eigen3::Eigen)
