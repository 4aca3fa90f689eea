fictel_add_module(math SOURCES se3.cpp DEPS Eigen3::Eigen)
