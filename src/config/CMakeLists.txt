fictel_add_module(config SOURCES config.cpp DEPS Eigen3::Eigen yaml-cpp)
