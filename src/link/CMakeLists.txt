fictel_add_module(link
  SOURCES
    crc32.cpp
    codec.cpp
    validation.cpp
    wave_receiver.cpp
    simulated_channel.cpp
    simulated_channel_params.cpp
    freshness_monitor.cpp
  DEPS Eigen3::Eigen fictel_math)
