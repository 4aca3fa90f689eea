# build_info.cpp (version, git revision) is generated at every build: see cmake/BuildInfo.cmake.
set(FICTEL_BUILD_INFO_CPP ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
set(_build_info_args -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${FICTEL_BUILD_INFO_CPP}
    -DVERSION=${PROJECT_VERSION} -DTEMPLATE=${CMAKE_SOURCE_DIR}/cmake/build_info.cpp.in
    -P ${CMAKE_SOURCE_DIR}/cmake/BuildInfo.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_build_info_args})
add_custom_target(fictel_build_info COMMAND ${CMAKE_COMMAND} ${_build_info_args}
                  BYPRODUCTS ${FICTEL_BUILD_INFO_CPP} COMMENT "fictel version and git revision")

fictel_add_module(scenarios
                  SOURCES plot.cpp trajectory.cpp run_metrics.cpp replica_rig.cpp scenario.cpp
                          reach_scenario.cpp two_arm_rig.cpp two_arm_log.cpp two_arm_run.cpp simulated_link.cpp link_ends.cpp master_node.cpp replica_node.cpp realtime_loop.cpp node_runs.cpp two_arm_teleop_rig.cpp bimanual_lift_scenario.cpp chip_scenario.cpp bimanual_teleop_scenario.cpp scalpel_scenario.cpp teleop_rig.cpp teleop_scenario.cpp
                          teleop_log_row.cpp teleop_metrics.cpp teleop_script.cpp delay_sweep.cpp
                          hold_metrics.cpp feedback_peers.cpp provenance.cpp scenario_source.cpp
                          environment_config.cpp teleop_operator.cpp operator_controls.cpp phase_metrics.cpp
                          png_writer.cpp ultrasound_scenario.cpp snapshots.cpp scenario_params.cpp
                          ${FICTEL_BUILD_INFO_CPP}
                  DEPS fictel_math fictel_config fictel_sim fictel_master fictel_link fictel_replica fictel_net Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
add_dependencies(fictel_scenarios fictel_build_info)
