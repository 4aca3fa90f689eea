fictel_add_module(scenarios
                  SOURCES plot.cpp trajectory.cpp run_metrics.cpp replica_rig.cpp scenario.cpp
                          reach_scenario.cpp teleop_rig.cpp teleop_scenario.cpp
                          teleop_log_row.cpp teleop_metrics.cpp delay_sweep.cpp hold_metrics.cpp
                          feedback_peers.cpp
                  DEPS fictel_math fictel_config fictel_sim fictel_master fictel_link fictel_replica Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
