// `fictel master` and `fictel replica`: one side of a teleoperation scenario each, as its own
// process, on the wall clock, joined over DDS (net/dds_channel.h). The same nodes as the
// in-process rig (master_node.h, replica_node.h); the scenario's config is the same file on both
// hosts, with section `dds` (configs/network.yaml) saying how they meet and `node` when they stop.
//
//   master:  waits for the replica's feedback (its measured pose is where the master starts),
//            runs the operator script for teleop.duration, then leaves.
//   replica: runs from its start, holds until commands come, follows them through the watchdog,
//            and stops by itself node.replica_stop_after_s after the master has gone.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>
#include <fictel/net/dds_config.h>
#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {

enum class NodeRole { kMaster, kReplica };


/// Section `node`.
struct NodeParams {
  double wait_for_peer_s = 30.0;      ///< a node gives up when the other side never appears
  double replica_stop_after_s = 1.0;  ///< the replica stops once the master is gone this long
  double max_session_s = 3600.0;      ///< the replica stops after this long whatever happens
  int realtime_priority = 0;          ///< SCHED_FIFO priority of the node's threads (0: normal)
  bool lock_memory = false;           ///< mlockall before the loop
};

/// Section `dds` (net::DdsConfig) for `role` (with dds.secure: its files in dds.security.dir)
/// and section `node`; throws config::ConfigError naming the key.
net::DdsConfig readDdsConfig(const config::Config& c, NodeRole role);
NodeParams readNodeParams(const config::Config& c);

/// The scenarios a node can run (one arm, the TeleopRig's): free-space, contact, contact-hold.
bool nodeScenarioSupported(const std::string& base);

/// `fictel master|replica NAME`: loads scenario `name` (a name or a user's file) with
/// configs/network.yaml layered under `config_files` and `overrides`, runs the node, writes
/// summary.json and config.yaml into ctx.out_dir like runScenario. Throws config::ConfigError
/// for a scenario that has no node form.
nlohmann::json runNode(NodeRole role, const std::string& name,
                       const std::vector<std::string>& overrides, const ScenarioContext& ctx,
                       const std::vector<std::string>& config_files);

/// Runs one side of scenario config `c` (loaded with configs/network.yaml layered in) and returns
/// its summary; writes log.csv into ctx.out_dir. `name`: the scenario's name, for messages.
nlohmann::json runMasterNode(const config::Config& c, const ScenarioContext& ctx,
                             const std::string& name);
nlohmann::json runReplicaNode(const config::Config& c, const ScenarioContext& ctx,
                              const std::string& name);

}  // namespace fictel::scenarios
