fictel_add_module(replica SOURCES fic_profile.cpp fic_spring.cpp nlpd.cpp DEPS Eigen3::Eigen)
