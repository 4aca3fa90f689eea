// The feedback methods `fictel sweep peers` compares (issue 7, docs/held_contact.md): a name, what
// it stands for, and the settings a run of it needs on top of the scenario. Most are a value of
// master.feedback.method; "linear" also swaps the replica's FIC for a linear spring of the same
// K0 (the classical impedance + direct force feedback baseline), "nlpd" renders the replica's
// own NLPD on the master–replica error through the local model (master.feedback.source).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fictel::scenarios {

struct FeedbackPeer {
  const char* name;
  const char* description;
};

/// Every peer, the default method first.
const std::vector<FeedbackPeer>& feedbackPeers();
/// The `--set` overrides that make a run of this peer; throws config::ConfigError naming the
/// method and the known ones when it is not a peer.
std::vector<std::string> feedbackPeerOverrides(std::string_view name);

}  // namespace fictel::scenarios
