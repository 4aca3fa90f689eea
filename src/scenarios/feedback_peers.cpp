#include <fictel/config/config.h>
#include <fictel/scenarios/feedback_peers.h>

namespace fictel::scenarios {

const std::vector<FeedbackPeer>& feedbackPeers() {
  static const std::vector<FeedbackPeer> peers = {
      {"local-model", "local contact model rendered at 1 kHz (ours, the default)"},
      {"nlpd", "local model of the replica's own NLPD on the master-replica error"},
      {"direct", "K_H h_e as received, FIC replica"},
      {"linear", "linear impedance replica (K0, D of the FIC) + direct force feedback"},
      {"tdpa", "direct through a one-port TDPA on the handle"},
      {"tank", "direct through an energy tank on the handle"},
      {"tdpa-2port", "two-port TDPA, energy exchanged across the channel"},
      {"wave", "wave variables (b = master.feedback.wave_impedance)"},
  };
  return peers;
}

std::vector<std::string> feedbackPeerOverrides(std::string_view name) {
  if (name == "nlpd") return {"master.feedback.method=local-model", "master.feedback.source=nlpd"};
  if (name == "linear") {
    // The same K0 and damping, no saturation within reach: 1 m of linear range, Fmax 1000 N (the
    // joint torque limits still clip, as on the robot).
    return {"master.feedback.method=direct", "interaction.nlpd.linear.linear_limit=1.0",
            "interaction.nlpd.linear.saturation=2.0", "interaction.nlpd.linear.max_force=1000.0"};
  }
  std::string known;
  for (const FeedbackPeer& p : feedbackPeers()) {
    if (name == p.name) return {"master.feedback.method=" + std::string(name)};
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  }
  throw config::ConfigError("feedback method '" + std::string(name) + "' is not one of " + known);
}

}  // namespace fictel::scenarios
