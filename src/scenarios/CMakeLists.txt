fictel_add_module(scenarios SOURCES plot.cpp trajectory.cpp DEPS Eigen3::Eigen)
