# The link over DDS (Cyclone DDS): the frame type generated from idl/ by idlc at build time.
idlc_generate(TARGET fictel_frame_idl FILES ${CMAKE_SOURCE_DIR}/idl/fictel_frame.idl)
get_target_property(_frame_sources fictel_frame_idl INTERFACE_SOURCES)
fictel_add_module(net
  SOURCES dds_config.cpp dds_channel.cpp ${_frame_sources}
  DEPS fictel_math fictel_link CycloneDDS::ddsc Threads::Threads)
target_include_directories(fictel_net PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(fictel_net fictel_frame_idl_generate)
