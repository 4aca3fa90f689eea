fictel_add_module(config SOURCES config.cpp gains.cpp data_dir.cpp param_loader.cpp scenario_layers.cpp
                  declared_params.cpp DEPS Eigen3::Eigen yaml-cpp)
# The source tree is fictel's data only for a binary inside this build tree (data_dir.cpp).
target_compile_definitions(fictel_config PRIVATE "FICTEL_BUILD_DIR=\"${CMAKE_BINARY_DIR}\"")
