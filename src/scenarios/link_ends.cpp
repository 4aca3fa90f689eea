#include <algorithm>

#include <fictel/scenarios/link_ends.h>

namespace fictel::scenarios {

MasterLinkEnd::MasterLinkEnd(link::ByteChannel& command_out, link::ByteChannel& feedback_in,
                             const LinkConfig& l)
    : command_tx_(command_out), feedback_rx_(feedback_in) {
  // Three feedback periods of silence (at least 0.3 s) before the master calls its feedback old.
  const double feedback_silence_s = std::max(0.3, 3.0 / l.feedback_hz);
  if (Status s = feedback_in_.configure({.silence_timeout_s = feedback_silence_s}); !s.ok()) {
    throw config::ConfigError("link.feedback_hz: " + s.message());
  }
}

namespace {

// A sender the transport reported gone: forget what it sent (its successor starts from 0).
template <class Msg>
void forgetOnLoss(bool alive, bool& was_alive, std::uint64_t& losses,
                  link::LatestReceiver<Msg>& in) {
  if (was_alive && !alive) {
    in.reset();
    ++losses;
  }
  was_alive = alive;
}

}  // namespace

const link::Feedback* MasterLinkEnd::receive(double t, double& age) {
  forgetOnLoss(feedback_rx_.peerAlive(), was_alive_, losses_, feedback_in_);
  feedback_in_.update(t);
  const link::Feedback* fb = feedback_in_.hasMessage() ? &feedback_in_.latest() : nullptr;
  age = fb != nullptr ? t - feedback_in_.monitor().lastArrivalTime() : 0.0;
  return fb;
}

ReplicaLinkEnd::ReplicaLinkEnd(link::ByteChannel& command_in, link::ByteChannel& feedback_out,
                               const LinkConfig& l)
    : command_rx_(command_in), feedback_tx_(feedback_out) {
  if (Status s = command_in_.configure({.silence_timeout_s = l.command_timeout_s}); !s.ok()) {
    throw config::ConfigError("link.command_timeout_s: " + s.message());
  }
}

const link::Command* ReplicaLinkEnd::receive(double t, bool& fresh) {
  const bool alive = command_rx_.peerAlive();
  forgetOnLoss(alive, was_alive_, losses_, command_in_);
  command_in_.update(t);
  // Stale by its own silence timeout, or by the transport's: the master gone (liveliness), or
  // overdue (the DDS deadline, the same time as the timeout, missed).
  fresh = !command_in_.stale(t) && alive && !command_rx_.overdue();
  return command_in_.hasMessage() ? &command_in_.latest() : nullptr;
}

}  // namespace fictel::scenarios
