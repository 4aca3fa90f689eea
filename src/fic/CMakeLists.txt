# The FIC law (profile, spring, NLPD) and the ramped term switch: used by the replica's IC and by
# the master's C_M alike.
fictel_add_module(fic SOURCES fic_profile.cpp fic_spring.cpp nlpd.cpp DEPS fictel_math Eigen3::Eigen)
