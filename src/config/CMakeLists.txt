fictel_add_module(config SOURCES config.cpp gains.cpp DEPS Eigen3::Eigen yaml-cpp)
