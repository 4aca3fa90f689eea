fictel_add_module(replica
                  SOURCES fic_profile.cpp fic_spring.cpp nlpd.cpp torque_shaper.cpp postural_pd.cpp
                          load_compensation.cpp joint_speed_guard.cpp interaction_controller.cpp
                  DEPS fictel_math Eigen3::Eigen)
